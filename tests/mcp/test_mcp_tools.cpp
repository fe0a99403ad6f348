// The tools of `fsg mcp` on the bundled kitchen: exact answers, the row limit,
// and every failure as an isError result carrying the CLI's message.
#include "storage/store.h"
#include "tests/mcp/mcp_fixture.h"

using fsg::test::McpTest;
using fsg::test::read_text;
using fsg::test::run_fsg;
using fsg::test::source_path;
using nlohmann::json;

namespace {

// The tool result's structured content, checked to equal its text block.
json structured(const json& result) {
  EXPECT_EQ(result["isError"], false) << result.dump();
  EXPECT_EQ(json::parse(McpTest::text_of(result)), result["structuredContent"]);
  return result["structuredContent"];
}

std::string error_text(const json& result) {
  EXPECT_EQ(result["isError"], true) << result.dump();
  EXPECT_FALSE(result.contains("structuredContent"));
  return McpTest::text_of(result);
}

}  // namespace

TEST_F(McpTest, ListScenes) {
  EXPECT_EQ(structured(call("list_scenes")),
            json::parse(R"j({"scenes":[{"active":38,"edges":30,"id":1,"name":"demo_kitchen","nodes":38,"retired":0,
                            "source":"hand-made example (examples/make_kitchen_graph.py)","tentative":0}]})j"));
  EXPECT_EQ(error_text(call("list_scenes", {{"scene", "x"}})),
            "list_scenes: unknown argument \"scene\"; this tool takes no arguments");
}

TEST_F(McpTest, DescribeSceneGivesLabelsLinksAndRelations) {
  const json d = structured(call("describe_scene"));
  EXPECT_EQ(d["scene"], "demo_kitchen");
  EXPECT_EQ(d["nodes"], json::parse(R"j({"active":38,"tentative":0,"retired":0,"object":8,"carrier":11,"unit":19})j"));
  ASSERT_EQ(d["labels"].size(), 17u);
  EXPECT_EQ(d["labels"][0], json::parse(R"j({"label":"bottle","role":"object","nodes":2})j"));
  EXPECT_EQ(d["labels"][15], json::parse(R"j({"label":"knob","role":"unit","nodes":6})j"));
  ASSERT_EQ(d["links"].size(), 13u);
  EXPECT_EQ(d["links"][8], json::parse(R"j({"query":"knob <- \"control panel\"","child":"knob","parent":"control panel",
      "kind":"part","edges":5,"relations":[{"text":"rotate to adjust the setting","edges":5}]})j"));
  EXPECT_EQ(d["links"][12]["query"], "\"light switch\" <-[remote] \"ceiling light\"");
  EXPECT_EQ(d["links"][12]["relations"], json::parse(R"j([{"text":"control, turn on or turn off","edges":1}])j"));
  EXPECT_EQ(d["edges_below_default_rule"], 0);
  // Every link is a query that answers as many nodes as it has edges here (one parent each).
  for (const json& l : d["links"]) {
    const json a = structured(call("query", {{"query", "count " + l["query"].get<std::string>()}}));
    EXPECT_EQ(a["count"], l["edges"]) << l["query"];
  }
  EXPECT_EQ(structured(call("describe_scene", {{"scene", "#1"}})), d);
  EXPECT_EQ(error_text(call("describe_scene", {{"scene", "garage"}})),
            "no scene 'garage' in the database (scenes: demo_kitchen)");
}

TEST_F(McpTest, QueryRowsCarryConfidenceRelationAndAReadablePath) {
  const json a = structured(call("query", {{"query", "handle <- drawer[2 from top][leftmost] <- =\"cabinet\" near kettle"}}));
  EXPECT_EQ(a, json::parse(R"j({"count":1,"frame":"scene","kind":"find","returned":1,"scene":"demo_kitchen","truncated":false,
    "rows":[{"approach":{"front":[0.0,-1.0,0.0],"source":"face of its parent drawer #4"},"box_max":[0.38,1.38,0.48],
    "box_min":[0.22,1.35,0.46],"centroid":[0.3,1.365,0.47],"confidence":0.7225,"existence":null,"external_id":"cab-1-h01",
    "id":5,"label":"handle","role":"unit","tentative":false,"relation":"pull to open or close",
    "path":"handle #5 <-0.85 \"pull to open or close\" drawer #4 <-0.85 \"pull to open or close a drawer\" cabinet #1",
    "path_ids":[5,4,1],"probability":0.7225,"reason":null,"alternatives":[]}],"near_misses":[]})j"));
  // A short answer's chains below the cut come along, each with its reason.
  const json nm = structured(call("query", {{"query", "drawer <-[p >= 0.9] cabinet"}}));
  ASSERT_EQ(nm["near_misses"].size(), 3u);
  EXPECT_EQ(nm["near_misses"][0]["reason"], "1 edge below p >= 0.9: drawer #4 <-0.85 cabinet #1");
  EXPECT_EQ(nm["near_misses"][0]["probability"], 0.85);
  // A remote edge says so; `find TERM of` answers with a term that is not the leftmost.
  const json s = structured(call("query", {{"query", "switch <- \"ceiling light\""}}));
  EXPECT_EQ(s["rows"][0]["path"], "light switch #38 <-[remote]0.90 \"control, turn on or turn off\" ceiling light #37");
  EXPECT_EQ(s["rows"][0]["confidence"], 0.81);
  const json f = structured(call("query", {{"query", "find drawer of handle <- drawer[2 from top][leftmost] <- =cabinet"}}));
  EXPECT_EQ(f["rows"][0]["id"], 4);
  EXPECT_EQ(f["rows"][0]["relation"], "pull to open or close a drawer");
  EXPECT_EQ(f["rows"][0]["path_ids"], json({5, 4, 1}));
  // path NODE: each row's relation is its own edge's.
  const json p = structured(call("query", {{"query", "path #5"}}));
  EXPECT_EQ(p["kind"], "path");
  EXPECT_EQ(p["rows"][1]["relation"], "pull to open or close a drawer");
  EXPECT_EQ(p["rows"][2]["relation"], "");
  EXPECT_EQ(p["text"],
            "handle #5 <-0.85 \"pull to open or close\" drawer #4 <-0.85 \"pull to open or close a drawer\" cabinet #1\n");
}

TEST_F(McpTest, QueryRowsAreLimitedAndTheAnswerSaysSo) {
  json a = structured(call("query", {{"query", "knob"}, {"limit", 2}}));
  EXPECT_EQ(a["count"], 6);
  EXPECT_EQ(a["returned"], 2);
  EXPECT_EQ(a["truncated"], true);
  EXPECT_EQ(a["note"], "showing 2 of 6 rows; pass a larger \"limit\" (at most 1000) for more");
  EXPECT_EQ(a["rows"][0]["id"], 16);
  EXPECT_EQ(a["rows"][1]["id"], 17);
  // The default is 20 rows: the 38 nodes of `*` are cut there.
  a = structured(call("query", {{"query", "*"}}));
  EXPECT_EQ(a["count"], 38);
  EXPECT_EQ(a["returned"], 20);
  EXPECT_EQ(a["truncated"], true);
  a = structured(call("query", {{"query", "*"}, {"limit", 1000}}));
  EXPECT_EQ(a["returned"], 38);
  EXPECT_EQ(a["truncated"], false);
  EXPECT_FALSE(a.contains("note"));
  // Exactly as many rows as the limit is not a cut.
  a = structured(call("query", {{"query", "knob"}, {"limit", 6}}));
  EXPECT_EQ(a["truncated"], false);
  a = structured(call("query", {{"query", "count knob"}}));
  EXPECT_EQ(a["kind"], "count");
  EXPECT_EQ(a["count"], 6);
  EXPECT_EQ(a["rows"], json::array());
  EXPECT_EQ(a["truncated"], false);
  a = structured(call("query", {{"query", "knob"}, {"limit", 0}}));
  EXPECT_EQ(a["returned"], 0);
  EXPECT_EQ(a["count"], 6);
  EXPECT_EQ(a["truncated"], true);
  // An empty answer is not an error: its note says what matched nothing.
  a = structured(call("query", {{"query", "fridge"}}));
  EXPECT_EQ(a["count"], 0);
  EXPECT_EQ(a["note"], "term 'fridge' matched no node in scene 'demo_kitchen'");
}

TEST_F(McpTest, QueryFailuresAreToolErrorsWithTheCliMessage) {
  EXPECT_EQ(error_text(call("query", {{"query", "knob nera lamp"}})),
            "line 1, column 6: unknown predicate 'nera' (did you mean 'near'?)\n  knob nera lamp\n       ^^^^");
  EXPECT_EQ(error_text(call("query", {{"query", "knob"}, {"scene", "garage"}})),
            "no scene 'garage' in the database (scenes: demo_kitchen)");
  EXPECT_EQ(error_text(call("query", {{"query", "knob in scene \"garage\""}})),
            "no scene 'garage' in the database (scenes: demo_kitchen)");
  EXPECT_EQ(error_text(call("query")), "query: argument \"query\" is required");
  EXPECT_EQ(error_text(call("query", {{"query", 5}})), "query: argument \"query\" must be a string, not an integer");
  EXPECT_EQ(error_text(call("query", {{"query", "knob"}, {"limit", "20"}})),
            "query: argument \"limit\" must be an integer from 0 to 1000, not a string");
  EXPECT_EQ(error_text(call("query", {{"query", "knob"}, {"limit", 1001}})),
            "query: argument \"limit\" must be an integer from 0 to 1000, not 1001");
  EXPECT_EQ(error_text(call("query", {{"query", "knob"}, {"limit", -1}})),
            "query: argument \"limit\" must be an integer from 0 to 1000, not -1");
  EXPECT_EQ(error_text(call("query", {{"query", "knob"}, {"limit", 18446744073709551615ull}})),
            "query: argument \"limit\" must be an integer from 0 to 1000, not 18446744073709551615");
  EXPECT_EQ(error_text(call("query", {{"query", "knob"}, {"tentative", "yes"}})),
            "query: argument \"tentative\" must be true or false, not a string");
  EXPECT_EQ(error_text(call("query", {{"query", "knob"}, {"frame", "camera"}})),
            "query: argument \"frame\" must be \"scene\" or \"world\", not \"camera\"");
  EXPECT_EQ(error_text(call("query", {{"query", "knob"}, {"lmit", 3}})),
            "query: unknown argument \"lmit\" (did you mean \"limit\"?); arguments: frame, limit, query, scene, tentative");
  const json r = request(json::parse(R"j({"jsonrpc":"2.0","id":50,"method":"tools/call","params":{"name":"query","arguments":[1]}})j"));
  EXPECT_EQ(error_text(r["result"]), "query: \"arguments\" must be an object, not an array");
  // A null optional argument counts as absent (some clients send them).
  EXPECT_EQ(structured(call("query", {{"query", "count knob"}, {"scene", nullptr}, {"limit", nullptr}}))["count"], 6);
}

TEST_F(McpTest, ExplainPrintsThePlanAndTheRows) {
  const std::string text = text_of(call("explain", {{"query", "knob <- \"control panel\""}, {"limit", 2}}));
  EXPECT_EQ(text,
            "plan for find knob <- \"control panel\" in scene 'demo_kitchen' (label matcher: wordnet-3.0 wu-palmer + head noun)\n"
            "  1. seed term 2 '\"control panel\"' via label index: 1 candidate(s), kept 1\n"
            "  2. walk <- from term 2 to term 1 'knob': 5 neighbours, kept 5\n"
            "  3. consistent chains: 5 answer node(s) for term 1 'knob'\n"
            "  result: 5 row(s)\n"
            "id  external_id  label  role  centroid           conf   path\n"
            "16  oven-1-k0    knob   unit  1.500,1.365,0.830  0.800  knob #16 <-0.80 \"rotate to adjust the setting\" control panel #15\n"
            "17  oven-1-k1    knob   unit  1.600,1.365,0.830  0.800  knob #17 <-0.80 \"rotate to adjust the setting\" control panel #15\n"
            "(5 rows)\n"
            "note: showing 2 of 5 rows\n");
  // An explain statement is taken as it is; a count is explained too.
  EXPECT_EQ(text_of(call("explain", {{"query", "EXPLAIN knob <- \"control panel\""}, {"limit", 2}})), text);
  EXPECT_EQ(text_of(call("explain", {{"query", "count knob"}})).rfind("plan for count knob in scene 'demo_kitchen'", 0), 0u);
  EXPECT_EQ(error_text(call("explain", {{"query", "knob nera lamp"}})),
            "line 1, column 14: unknown predicate 'nera' (did you mean 'near'?)\n  explain knob nera lamp\n               ^^^^");
}

TEST_F(McpTest, ShowNodeByIdOrExternalId) {
  const std::string shown = text_of(call("show_node", {{"node", 5}}));
  EXPECT_EQ(shown,
            "#5 (cab-1-h01) handle [unit] in scene 'demo_kitchen'\n"
            "  score 0.900  seen 0  points 0  status active  frames -1..-1\n"
            "  centroid 0.300 1.365 0.470\n"
            "  box      0.220 1.350 0.460 .. 0.380 1.380 0.480\n"
            "  parents:\n"
            "    <- #4 (cab-1-d01) drawer [carrier]  part, p=0.850, confirmed  \"pull to open or close\"\n"
            "  children: (none)\n"
            "  candidate objects (stage 3: which object it is part of; calibrated z, summing to at most 1): (none stored)\n"
            "  observations: 0\n");
  EXPECT_EQ(text_of(call("show_node", {{"node", "#5"}})), shown);
  EXPECT_EQ(text_of(call("show_node", {{"node", "5"}, {"scene", "demo_kitchen"}})), shown);
  EXPECT_EQ(text_of(call("show_node", {{"node", "cab-1-h01"}})), shown);
  EXPECT_EQ(text_of(call("show_node", {{"node", "#cab-1-h01"}})), shown);
  EXPECT_EQ(error_text(call("show_node", {{"node", 999}})), "no node '999' in the database");
  EXPECT_EQ(error_text(call("show_node", {{"node", "no\"such"}})), "no node 'no\"such' in the database");
  EXPECT_EQ(error_text(call("show_node", {{"node", "nope"}, {"scene", "demo_kitchen"}})),
            "node 'nope' is not in scene 'demo_kitchen'");
  EXPECT_EQ(error_text(call("show_node", {{"node", "#"}})),
            "show_node: argument \"node\" is empty (a store id such as 12, or an external id)");
  EXPECT_EQ(error_text(call("show_node", {{"node", true}})),
            "show_node: argument \"node\" must be a string or an integer, not a boolean");
}

TEST_F(McpTest, SeveralScenesAreChosenByArgument) {
  ASSERT_EQ(run_fsg("import " + fsg::test::quoted(db) + " " + fsg::test::quoted(source_path("examples/kitchen-graph.json")) + " --scene second")
                .exit_code,
            0);
  EXPECT_EQ(structured(call("list_scenes"))["scenes"].size(), 2u);  // the server sees what was committed since it started
  EXPECT_EQ(error_text(call("query", {{"query", "count knob"}})),
            "the database holds 2 scenes (demo_kitchen, second); choose one with `in scene \"NAME\"` or the \"scene\" argument");
  EXPECT_EQ(structured(call("query", {{"query", "count knob"}, {"scene", "second"}}))["scene"], "second");
  EXPECT_EQ(structured(call("query", {{"query", "count knob in scene second"}}))["count"], 6);
  EXPECT_EQ(error_text(call("describe_scene")),
            "the database holds 2 scenes (demo_kitchen, second); choose one with the \"scene\" argument");
  EXPECT_EQ(structured(call("describe_scene", {{"scene", "second"}}))["id"], 2);
  // A store id names one node in the whole database; an external id may be in both.
  EXPECT_EQ(text_of(call("show_node", {{"node", 5}})).rfind("#5 (cab-1-h01) handle [unit] in scene 'demo_kitchen'\n", 0), 0u);
  EXPECT_EQ(error_text(call("show_node", {{"node", "cab-1-h01"}})),
            "node 'cab-1-h01' is in 2 scenes (demo_kitchen, second); choose one with the \"scene\" argument");
  EXPECT_NE(text_of(call("show_node", {{"node", "cab-1-h01"}, {"scene", "second"}})).find("in scene 'second'"),
            std::string::npos);
}

TEST_F(McpTest, NothingIsWritten) {
  const std::string before = read_text(db);
  call("list_scenes");
  call("describe_scene");
  call("query", {{"query", "handle <- drawer <- cabinet"}});
  call("explain", {{"query", "knob"}});
  call("show_node", {{"node", 5}});
  session.reset();
  EXPECT_TRUE(fsg::test::same_text(read_text(db), before));
  // Like every reader, SQLite leaves an empty WAL beside a database in WAL mode: nothing in it.
  if (std::filesystem::exists(db + "-wal")) {
    EXPECT_EQ(std::filesystem::file_size(db + "-wal"), 0u);
  }
}

TEST_F(McpTest, CallsSeeWhatWasCommittedSinceTheLastOne) {
  EXPECT_EQ(structured(call("query", {{"query", "count fridge"}}))["count"], 0);  // the scene is now read and kept
  {
    fsg::Store writer = fsg::Store::open(db);  // another process's ingest, in effect
    fsg::Node n = writer.get_node(5);
    n.label = "fridge";
    writer.update_node(n);
  }
  EXPECT_EQ(structured(call("query", {{"query", "count fridge"}}))["count"], 1);
  EXPECT_EQ(structured(call("query", {{"query", "fridge"}}))["rows"][0]["path"], "fridge #5");
}

TEST_F(McpTest, TentativeNodesAnswerWhenAskedAndTheFrameIsNamed) {
  {
    fsg::Store writer = fsg::Store::open(db);
    writer.set_existence(16, 0.2, true);  // knob oven-1-k0: unlikely to exist
  }
  EXPECT_EQ(structured(call("query", {{"query", "count knob"}}))["count"], 5);
  EXPECT_EQ(structured(call("query", {{"query", "count knob"}, {"tentative", true}}))["count"], 6);
  // Rows rank by probability: the tentative knob (label 1 x P(exists) 0.2) comes after the others (1).
  const json t = structured(call("query", {{"query", "knob"}, {"tentative", true}}));
  ASSERT_EQ(t["rows"].size(), 6u);
  EXPECT_EQ(t["rows"][5]["id"], 16);
  EXPECT_EQ(t["rows"][5]["tentative"], true);
  EXPECT_EQ(t["rows"][5]["existence"], 0.2);
  EXPECT_EQ(t["rows"][5]["probability"], 0.2);
  EXPECT_EQ(structured(call("query", {{"query", "knob"}, {"frame", "world"}}))["frame"], "world");
  EXPECT_EQ(structured(call("describe_scene"))["labels"][15],
            json::parse(R"j({"label":"knob","role":"unit","nodes":5,"tentative":1})j"));
}
