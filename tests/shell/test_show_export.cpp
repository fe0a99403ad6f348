// What `fsg show`, the REPL's `show` and `fsg export` print (issue 24): one
// candidate format that says what the distribution is over, beside the
// carrier decision, with a legend; pictures and PLY without the nodes queries
// leave out (retired, tentative) unless asked, and then marked.
#include "engine/candidate_text.h"
#include "tests/test_support.h"

#include <map>

using fsg::test::run_fsg;
const auto q = fsg::test::quoted;  // 'text' for a shell command line
using fsg::test::TempDir;

namespace {

// An oven with a control panel (carrier) and a knob on it; stage 3's
// distribution of the knob is over objects (the oven, or none); a door of the
// oven with a handle, a tentative handle, and a retired fridge.
constexpr const char* kGraph = R"({"format":"fsg-graph","version":1,"scenes":[{"name":"oven","nodes":[
 {"id":1,"role":"object","label":"oven","box_min":[0,0,0],"box_max":[1,1,1]},
 {"id":2,"role":"carrier","label":"control panel","box_min":[0,0,0.8],"box_max":[1,0.1,1]},
 {"id":3,"role":"unit","label":"knob","box_min":[0.2,0,0.85],"box_max":[0.3,0.05,0.95]},
 {"id":4,"role":"carrier","label":"oven door","box_min":[0,0,0],"box_max":[1,0.1,0.7]},
 {"id":5,"role":"unit","label":"handle","box_min":[0.1,0,0.6],"box_max":[0.9,0.05,0.65]},
 {"id":6,"role":"unit","label":"handle","box_min":[0.1,0,0.1],"box_max":[0.9,0.05,0.15],"existence":0.25,"tentative":true},
 {"id":7,"role":"object","label":"fridge","box_min":[2,0,0],"box_max":[3,1,2],"status":"retired"}],
 "edges":[
 {"child":2,"parent":1,"kind":"part","relation":"control","posterior":0.95,"status":"confirmed"},
 {"child":3,"parent":2,"kind":"part","relation":"rotate","posterior":0.9,"status":"confirmed"},
 {"child":4,"parent":1,"kind":"part","relation":"open","posterior":1.0,"status":"confirmed"},
 {"child":5,"parent":4,"kind":"part","relation":"pull","posterior":0.8,"status":"confirmed"},
 {"child":6,"parent":4,"kind":"part","relation":"pull","posterior":0.6,"status":"provisional"}],
 "candidates":[
 {"child":3,"parent":1,"probability":0.9,"log_odds":2.0,"observations":7,"decision":1.8946},
 {"child":3,"parent":null,"probability":0.1,"log_odds":0.0,"observations":0,"decision":-2.3026},
 {"child":4,"parent":1,"probability":1.0,"log_odds":16.5,"observations":1,"decision":16.5}]}]})";

std::string import_oven(const TempDir& tmp) {
  const std::string g = tmp.path("oven.json"), db = tmp.path("oven.fsg");
  fsg::test::write_text(g, kGraph);
  const auto r = run_fsg("import " + q(db) + " " + q(g));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return db;
}

std::string after(const std::string& text, const std::string& from) {
  const std::size_t at = text.find(from);
  return at == std::string::npos ? "(no '" + from + "' in:\n" + text + ")" : text.substr(at);
}

const std::string kLegend =
    "  z: the posterior probability that the node is part of that object (stage 3, frame by frame)\n"
    "  L: its 2D evidence, the sum of logit(2D edge score) over the frames the pair was seen in\n"
    "  decision: L + log of the model's own z (before calibration); the highest is the chosen object. p (parents, children): the edge's posterior\n";

}  // namespace

TEST(ShowCandidates, FsgShowSaysWhatTheDistributionIsOverBesideTheCarrierDecision) {
  TempDir tmp;
  const std::string db = import_oven(tmp);
  auto r = run_fsg("show " + q(db) + " 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(after(r.out, "candidate objects"),
            "candidate objects (stage 3: which object it is part of; calibrated z, summing to at most 1):\n"
            "  #1 oven (object)  z=0.900  L=2.000  decision=1.895   seen in 7 frames  chosen\n"
            "  (no object)       z=0.100  L=0.000  decision=-2.303  seen in 0 frames\n"
            "carrier decision (stage 4): #2 control panel (carrier), a carrier of the chosen object, is its parent\n" +
                kLegend + "observations: 0\n");
  // A carrier's parent is the chosen object itself; a node without candidates says so.
  r = run_fsg("show " + q(db) + " 4");
  EXPECT_NE(r.out.find("  #1 oven (object)  z=1.000  L=16.500  decision=16.500  seen in 1 frame  chosen\n"
                       "carrier decision (stage 4): none: its parent is the chosen object #1 oven (object) itself\n"),
            std::string::npos)
      << r.out;
  r = run_fsg("show " + q(db) + " 5");
  EXPECT_NE(r.out.find("candidate objects (stage 3: which object it is part of; calibrated z, summing to at most 1): (none stored)\n"
                       "observations: 0\n"),
            std::string::npos)
      << r.out;
  // The JSON marks the chosen candidate.
  r = run_fsg("show " + q(db) + " 3 --json");
  EXPECT_NE(r.out.find("\"chosen\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"chosen\": false"), std::string::npos) << r.out;
}

TEST(ShowCandidates, TheReplPrintsTheSameSection) {
  TempDir tmp;
  const std::string db = import_oven(tmp);
  const auto r = run_fsg("repl " + q(db), "show #3\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string indented;
  for (const std::string& line : {std::string("candidate objects (stage 3: which object it is part of; calibrated z, summing to at most 1):\n"),
                                  std::string("  #1 oven (object)  z=0.900  L=2.000  decision=1.895   seen in 7 frames  chosen\n"),
                                  std::string("  (no object)       z=0.100  L=0.000  decision=-2.303  seen in 0 frames\n"),
                                  std::string("carrier decision (stage 4): #2 control panel (carrier), a carrier of the chosen object, is its parent\n")})
    indented += "  " + line;
  for (std::size_t at = 0, nl; (nl = kLegend.find('\n', at)) != std::string::npos; at = nl + 1)
    indented += "  " + kLegend.substr(at, nl + 1 - at);
  EXPECT_EQ(after(r.out, "  candidate objects"), indented + "  observations: 0\n");
}

TEST(ExportHiddenNodes, PicturesLeaveOutRetiredAndTentativeNodesUnlessAsked) {
  TempDir tmp;
  const std::string db = import_oven(tmp);
  auto r = run_fsg("export " + q(db) + " --format dot -o " + q(tmp.path("a.dot")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "exported scene 'oven' (5 nodes; left out: 1 tentative, 1 retired (--tentative, --retired draw them)) to " +
                       tmp.path("a.dot") + "\n");
  const std::string plain = fsg::test::read_text(tmp.path("a.dot"));
  EXPECT_EQ(plain.find("n6 "), std::string::npos) << plain;
  EXPECT_EQ(plain.find("n7 "), std::string::npos) << plain;
  EXPECT_EQ(plain.find("-> n6"), std::string::npos) << plain;  // nor the edge to the tentative handle
  EXPECT_EQ(plain.find("legend"), std::string::npos) << plain;
  // Asked for, they are drawn marked, with a legend.
  r = run_fsg("export " + q(db) + " --format dot --tentative --retired");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("  n6 [label=\"handle\\nunit #6\\ntentative: P(exists) 0.25\", style=\"dotted\", color=\"#9E9E9E\", "
                       "fontcolor=\"#8A8A8A\"];\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("  n7 [label=\"fridge\\nobject #7\\nretired\", style=\"dashed\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  n4 -> n6 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("legend_retired [label=\"retired: merged into another node\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("legend_tentative [label=\"tentative: P(exists) below the threshold\""), std::string::npos) << r.out;
  // One flag draws one kind.
  r = run_fsg("export " + q(db) + " --format dot --tentative");
  EXPECT_NE(r.out.find("  n6 [label="), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("n7 "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("legend_retired"), std::string::npos) << r.out;
  // PLY: left out, or faded toward grey (the knob #3 keeps its green).
  r = run_fsg("export " + q(db) + " --format ply");
  EXPECT_EQ(r.out.find(" 6\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("element vertex 40\n"), std::string::npos) << r.out;  // 5 nodes x 8 box corners
  r = run_fsg("export " + q(db) + " --format ply --tentative --retired");
  EXPECT_NE(r.out.find("element vertex 56\n"), std::string::npos) << r.out;
  // The role colours are engine/role_colours.h's (the viewer's).
  EXPECT_NE(r.out.find("0.1 0 0.1 161 186 158 6\n"), std::string::npos) << r.out;  // unit green (89,161,79) faded
  EXPECT_NE(r.out.find("2 0 0 157 172 188 7\n"), std::string::npos) << r.out;      // object blue (78,121,167) faded
  EXPECT_NE(r.out.find("0.2 0 0.85 89 161 79 3\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("comment retired and tentative nodes (not in query answers) faded toward grey\n"), std::string::npos);
  // SVG (and PNG) are rendered from that DOT.
  if (fsg::test::run_shell("command -v dot").exit_code == 0) {
    r = run_fsg("export " + q(db) + " --format svg");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find("tentative: P(exists) 0.25"), std::string::npos);
    r = run_fsg("export " + q(db) + " --format svg --tentative");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("tentative: P(exists) 0.25"), std::string::npos);
    EXPECT_NE(r.out.find("not in query answers"), std::string::npos);
  }
  // JSON, the interchange format, holds every node; the flags are refused there.
  r = run_fsg("export " + q(db));
  EXPECT_NE(r.out.find("\"id\": 7"), std::string::npos) << r.out;
  r = run_fsg("export " + q(db) + " --tentative");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg export: --tentative and --retired are for dot, svg, png and ply; json always holds every node\n");
}

TEST(ExportHiddenNodes, RetiredNodesOfAnIngestSayWhereTheyWent) {
  TempDir tmp;
  const std::string db = tmp.path("k.fsg");
  ASSERT_EQ(run_fsg("ingest " + q(db) + " " + q(fsg::test::source_path("examples/kitchen-sequence")) + " --quiet").exit_code, 0);
  auto r = run_fsg("export " + q(db) + " --format dot -o " + q(tmp.path("k.dot")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "exported scene 'kitchen-s3' (50 nodes; left out: 7 tentative, 25 retired (--tentative, --retired draw "
                   "them)) to " + tmp.path("k.dot") + "\n");
  r = run_fsg("export " + q(db) + " --format dot --retired");
  // Fridge #68 was merged into #71 (the chain `fsg show 68` prints, followed to its end).
  EXPECT_NE(r.out.find("  n68 [label=\"fridge\\nobject #68\\nretired: merged into #71\", style=\"dashed\""), std::string::npos)
      << r.out;
  const auto show = run_fsg("show " + q(db) + " 68");
  EXPECT_NE(show.out.find("#71 fridge (object)"), std::string::npos) << show.out;
}

// The carrier decision's other cases, straight from the formatter.
TEST(ShowCandidates, CarrierDecisionSaysWhenTheParentIsNotUnderTheChosenObject) {
  using namespace fsg;
  std::map<NodeId, Node> nodes;
  nodes[1] = fsg::test::box_node(1, "oven", Role::Object, {0, 0, 0}, {1, 1, 1});
  nodes[2] = fsg::test::box_node(2, "table", Role::Object, {2, 0, 0}, {3, 1, 1});
  nodes[3] = fsg::test::box_node(3, "drawer", Role::Carrier, {2, 0, 0}, {3, 0.1, 0.5});
  std::map<NodeId, std::vector<Edge>> parents;
  Edge e;
  e.child_id = 3, e.parent_id = 2, e.kind = EdgeKind::Part, e.posterior = 0.7;
  parents[3] = {e};
  const CandidateTextLookup lookup{[&](NodeId id) { return nodes.count(id) ? std::optional<Node>(nodes[id]) : std::nullopt; },
                                   [&](NodeId id) { return parents.count(id) ? parents[id] : std::vector<Edge>{}; }};
  Candidate oven{4, 1, 0.6, 1.0, 3, 0.49}, none{4, kNoNode, 0.4, 0.0, 0, -0.92};
  auto decision = [](const std::string& section) {
    const std::size_t at = section.find("carrier decision");
    return section.substr(at, section.find('\n', at) - at);
  };
  // The node hangs on a carrier of another object.
  Edge on_drawer;
  on_drawer.child_id = 4, on_drawer.parent_id = 3, on_drawer.kind = EdgeKind::Part, on_drawer.posterior = 0.6;
  EXPECT_EQ(decision(candidate_section({oven, none}, {on_drawer}, lookup, "")),
            "carrier decision (stage 4): #3 drawer (carrier) is its parent, not under the chosen object #1 oven (object)");
  // No parent edge; the null candidate chosen.
  EXPECT_EQ(decision(candidate_section({oven, none}, {}, lookup, "")), "carrier decision (stage 4): none: it has no parent edge");
  none.decision = 1.0;
  const std::string s = candidate_section({oven, none}, {on_drawer}, lookup, "");
  EXPECT_EQ(decision(s), "carrier decision (stage 4): #3 drawer (carrier) is its parent, although no object was chosen "
                         "(the null candidate wins)");
  EXPECT_NE(s.find("(no object)       z=0.400  L=0.000  decision=1.000  seen in 0 frames  chosen\n"), std::string::npos) << s;
  // A remote edge is no part parent while a part edge exists.
  Edge remote = on_drawer;
  remote.parent_id = 1, remote.kind = EdgeKind::Remote, remote.posterior = 0.99;
  EXPECT_EQ(main_parent_edge({remote, on_drawer})->parent_id, 3);
}
