// `fsg repl DB` with a script on stdin: meta commands, output modes, files,
// several statements per line, errors on stderr and the exit code (sqlite3's rules).
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

using fsg::test::run_fsg;
const auto q = fsg::test::quoted;  // 'text' for a shell command line
using fsg::test::TempDir;

TEST(ReplScript, SeveralStatementsOnOneLineAndModes) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_fsg("repl " + q(db),
                         "count cap; count lid\n"
                         ".mode csv\n"
                         "knob <- lid\n"
                         ".headers off\n"
                         "knob <- lid\n"
                         ".mode tsv\n"
                         ".headers on\n"
                         "count cap\n"
                         ".mode markdown\n"
                         "switch <-[remote] \"ceiling light\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out,
            "2\n"
            "1\n"
            "id,external_id,label,role,centroid,box_min,box_max,score,conf,exist,p,view_dependent,tentative,approach_front,approach_source,reason,path\n"
            "32,kettle-1-lid-k,knob,unit,\"0.300,0.900,0.985\",\"0.280,0.880,0.970\",\"0.320,0.920,1.000\",0.900,"
            "0.750,-,0.750,false,false,\"0.000,-1.000,0.000\",reference view,,\"kettle-1-lid-k <-0.75 \"\"lift to open\"\" kettle-1-lid\"\n"
            "32,kettle-1-lid-k,knob,unit,\"0.300,0.900,0.985\",\"0.280,0.880,0.970\",\"0.320,0.920,1.000\",0.900,"
            "0.750,-,0.750,false,false,\"0.000,-1.000,0.000\",reference view,,\"kettle-1-lid-k <-0.75 \"\"lift to open\"\" kettle-1-lid\"\n"
            "count\n"
            "2\n"
            "| id  | external_id | label        | role | centroid           | conf  | path                                                                             |\n"
            "| --- | ----------- | ------------ | ---- | ------------------ | ----- | -------------------------------------------------------------------------------- |\n"
            "| 38  | switch-1    | light switch | unit | -0.025,0.250,1.250 | 0.810 | light switch #38 <-[remote]0.90 \"control, turn on or turn off\" ceiling light #37 |\n"
            "(1 row)\n");
}

TEST(ReplScript, ErrorsGoToStderrWithTheirLineAndExitOne) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  auto r = run_fsg("repl " + q(db), "count cap\nknob nera lamp\ncount lid in scene nope\n.mode column\ncount lid\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "2\n1\n");  // the script goes on after an error
  EXPECT_EQ(r.err,
            "error at line 2, column 6: unknown predicate 'nera' (did you mean 'near'?)\n"
            "  knob nera lamp\n"
            "       ^^^^\n"
            "error near line 3: no scene 'nope' in the database (scenes: demo_kitchen)\n"
            "error near line 4: .mode table, box, markdown, csv, tsv or json, not 'column'\n");
  // A script without errors exits 0.
  r = run_fsg("repl " + q(db), "count cap\n");
  EXPECT_EQ(r.exit_code, 0);
}

TEST(ReplScript, BailStopsAtTheFirstError) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_fsg("repl " + q(db), ".bail on\ncount cap\ncount cap {bogus > 1}\ncount lid\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "2\n");
  EXPECT_EQ(r.err.rfind("error at line 3, column 12: unknown attribute 'bogus'", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find("line 4"), std::string::npos) << r.err;
}

TEST(ReplScript, OutputOnceAndRead) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const std::string all = tmp.path("all.txt"), one = tmp.path("one.csv"), inc = tmp.path("inc.fsgq");
  fsg::test::write_text(inc, "-- included\ncount lid\n.mode json\ncount cap\n");
  const auto r = run_fsg("repl " + q(db), ".output " + all +
                                              "\n"
                                              "count knob <- lid\n"
                                              ".once " +
                                              one +
                                              "\n"
                                              ".mode csv\n"
                                              "knob <- lid\n"
                                              "count lid\n"
                                              ".output\n"
                                              ".read " +
                                              inc + "\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fsg::test::read_text(all), "1\ncount\n1\n");  // .once took the csv rows
  EXPECT_EQ(fsg::test::read_text(one),
            "id,external_id,label,role,centroid,box_min,box_max,score,conf,exist,p,view_dependent,tentative,approach_front,approach_source,reason,path\n"
            "32,kettle-1-lid-k,knob,unit,\"0.300,0.900,0.985\",\"0.280,0.880,0.970\",\"0.320,0.920,1.000\",0.900,"
            "0.750,-,0.750,false,false,\"0.000,-1.000,0.000\",reference view,,\"kettle-1-lid-k <-0.75 \"\"lift to open\"\" kettle-1-lid\"\n");
  // .read runs in the session's mode (csv here) and keeps what it sets (json).
  EXPECT_EQ(r.out, "count\n1\n{\n  \"all_scenes\": false,\n  \"count\": 2,\n  \"frame\": \"scene\",\n  \"kind\": \"count\",\n"
                   "  \"near_misses\": [],\n  \"note\": null,\n  \"rows\": [],\n  \"scene\": \"demo_kitchen\",\n  \"suggestions\": []\n}\n");
}

TEST(ReplScript, ReadAndOutputErrorsNameTheFile) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const std::string bad = tmp.path("bad.fsgq"), self = tmp.path("self.fsgq");
  fsg::test::write_text(bad, "count cap\n\ncount cap {bogus > 1}\n");
  fsg::test::write_text(self, ".read " + self + "\n");
  const auto r = run_fsg("repl " + q(db), ".read " + bad + "\n.read " + tmp.path("none.fsgq") + "\n.output " +
                                              tmp.path("no/such/dir.txt") + "\n.once\n.read " + self + "\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "2\n");
  EXPECT_NE(r.err.find("error at line 3, column 12 of " + bad + ": unknown attribute 'bogus'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("error near line 2: cannot read '" + tmp.path("none.fsgq") + "'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error near line 3: cannot write '" + tmp.path("no/such/dir.txt") + "'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("error near line 4: .once FILE"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".read nested more than 16 deep (does '" + self + "' read itself?)"), std::string::npos) << r.err;
}

// An error in a .read file gives one position in the file (issue 24): the
// statement's line and column there, not its own "line 1, column 23".
TEST(ReplScript, ReadErrorsGiveOnePositionInTheFile) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const std::string script = tmp.path("script.fsgql");
  fsg::test::write_text(script, "-- knobs\ncount cap\n\ncount lid; count knob <-\n   \"control panel\" nera lamp\n");
  const auto r = run_fsg("repl " + q(db), ".read " + script + "\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "2\n1\n");
  EXPECT_EQ(r.err, "error at line 5, column 20 of " + script +
                       ": unknown predicate 'nera' (did you mean 'near'?)\n"
                       "  \"control panel\" nera lamp\n"
                       "                  ^^^^\n");
}

TEST(ReplScript, SchemaAndLabelsDescribeTheScene) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_fsg("repl " + q(db), ".schema\n.labels\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "scene 'demo_kitchen': 38 nodes (38 active, 0 tentative, 0 retired; 8 objects, 11 carriers, 19 units), 30 edges (29 part, 1 remote)\n"
            "labels (nodes):\n"
            "  object   bottle 2, cabinet 1, ceiling light 1, kettle 1, kitchen cabinet 1, oven 1, table 1\n"
            "  carrier  cabinet door 2, control panel 1, drawer 6, lid 1, oven door 1\n"
            "  unit     cap 2, door handle 2, handle 8, knob 6, light switch 1\n"
            "links (child <- parent, as queries; edges):\n"
            "  \"cabinet door\" <- \"kitchen cabinet\"        2\n"
            "  cap <- bottle                              2\n"
            "  \"control panel\" <- oven                    1\n"
            "  \"door handle\" <- \"cabinet door\"            2\n"
            "  drawer <- cabinet                          6\n"
            "  handle <- drawer                           6\n"
            "  handle <- kettle                           1\n"
            "  handle <- \"oven door\"                      1\n"
            "  knob <- \"control panel\"                    5\n"
            "  knob <- lid                                1\n"
            "  lid <- kettle                              1\n"
            "  \"light switch\" <-[remote] \"ceiling light\"  1\n"
            "  \"oven door\" <- oven                        1\n"
            "label            role     nodes\n"
            "bottle           object   2\n"
            "cabinet          object   1\n"
            "ceiling light    object   1\n"
            "kettle           object   1\n"
            "kitchen cabinet  object   1\n"
            "oven             object   1\n"
            "table            object   1\n"
            "cabinet door     carrier  2\n"
            "control panel    carrier  1\n"
            "drawer           carrier  6\n"
            "lid              carrier  1\n"
            "oven door        carrier  1\n"
            "cap              unit     2\n"
            "door handle      unit     2\n"
            "handle           unit     8\n"
            "knob             unit     6\n"
            "light switch     unit     1\n");
}

TEST(ReplScript, SchemaCountsEdgesBelowTheDefaultRuleAndRetiredNodes) {
  TempDir tmp;
  const std::string g = tmp.path("g.json"), db = tmp.path("g.fsg");
  fsg::test::write_text(g, R"({"format":"fsg-graph","version":1,"scenes":[{"name":"s","nodes":[
    {"id":1,"role":"object","label":"cabinet","box_min":[0,0,0],"box_max":[1,1,1]},
    {"id":2,"role":"carrier","label":"drawer","box_min":[0,0,0],"box_max":[1,1,0.5]},
    {"id":3,"role":"unit","label":"handle","box_min":[0,0,0],"box_max":[0.1,0.1,0.1]},
    {"id":4,"role":"unit","label":"knob","box_min":[0,0,0],"box_max":[0.1,0.1,0.1],"status":"retired"}],
    "edges":[{"child":2,"parent":1},{"child":3,"parent":2,"posterior":0.3,"status":"provisional"},
             {"child":4,"parent":2}]}]})");
  ASSERT_EQ(run_fsg("import " + q(db) + " " + q(g)).exit_code, 0);
  const auto r = run_fsg("repl " + q(db), ".schema s\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "scene 's': 4 nodes (3 active, 0 tentative, 1 retired; 1 objects, 1 carriers, 1 units), 2 edges (2 part, 0 remote)\n"
            "labels (nodes):\n"
            "  object   cabinet 1\n"
            "  carrier  drawer 1\n"
            "  unit     handle 1\n"
            "links (child <- parent, as queries; edges):\n"
            "  drawer <- cabinet  1\n"
            "  (1 more edges are below the default edge rule: confirmed or p >= 0.5; see them with <-[any])\n");
}
