// The fsg-graph JSON format (round trip, errors) and the DOT / PLY exports.
#include "storage/interchange/exporters.h"
#include "storage/interchange/graph_json.h"
#include "storage/store.h"
#include "tests/test_support.h"

using namespace fsg;
using fsg::test::TempDir;

namespace {

// A graph using every field, with values that stress double formatting.
SceneGraph rich_graph() {
  SceneGraph g;
  g.scene.name = "rich";
  g.scene.up = {0.0, -0.4472135954999579, 0.8944271909999159};
  g.scene.source = "test";
  g.scene.config_json = R"({"tau_ass":0.45})";
  ReferenceView v;
  v.kind = ReferenceView::Kind::CameraPose;
  // A rigid pose (import refuses others) with doubles that need all 17 digits.
  v.camera_to_world << std::cos(0.3), -std::sin(0.3), 0, 1.0 / 3.0, std::sin(0.3), std::cos(0.3), 0, 2, 0, 0, 1, 3, 0, 0,
      0, 1;
  g.scene.reference_view = v;
  for (int i = 1; i <= 4; ++i) {
    Node n;
    n.id = i * 10;  // non-contiguous ids survive
    n.external_id = i == 2 ? "" : "ext-" + std::to_string(i);
    n.role = i == 1 ? Role::Object : i == 2 ? Role::Carrier : Role::Unit;
    n.label = i == 1 ? "chest of drawers / dresser" : i == 2 ? "drawer" : "knob \"brass\"";
    n.score = 1.0 / (i + 2);
    n.box = {{0.1 * i, 1e-17, -382.6701354980469}, {0.1 * i + 0.7, 2.0 / 3.0, -382.0}};
    n.centroid = n.box.center();
    n.point_count = i;
    n.observation_count = 2 * i;
    n.first_frame = i;
    n.last_frame = 10 * i;
    if (i >= 3) n.existence = i == 3 ? 0.1 / 3.0 : 0.999;  // ingested nodes; i == 3 tentative
    n.tentative = i == 3;
    if (i == 3) {
      OrientedBox ob;
      ob.center = {1, 2, 3};
      ob.half_extents = {0.5, 0.25, 0.125};
      ob.rotation = Eigen::Quaterniond(0.9, 0.1, 0.3, 0.3).normalized();
      n.oriented_box = ob;
    }
    g.nodes.push_back(n);
  }
  g.edges.push_back({0, 0, 20, 10, EdgeKind::Part, "pull to open", 0.93, 4.1, 4.03, EdgeStatus::Confirmed});
  g.edges.push_back({0, 0, 30, 20, EdgeKind::Part, "", 0.51, 0.2, -0.47, EdgeStatus::Provisional});
  g.edges.push_back({0, 0, 40, 10, EdgeKind::Remote, "control", 1.0, 0, 0, EdgeStatus::Confirmed});
  g.candidates = {{30, 20, 0.51, 0.2, 3, -0.47}, {30, 10, 0.3, 0.1, 1, -1.1}, {30, kNoNode, 0.19, 0, 0, -1.66}};
  g.candidate_history = {{30, 1, 20, 0.5, 0.1}, {30, 1, kNoNode, 0.5, 0}, {30, 4, 20, 0.51, 0.2}};
  PointCloud pc;
  pc.xyz = {{0.1f, 0.2f, 0.3f}, {1e-7f, -3.4e38f, 7.0f / 3.0f}};
  pc.rgb = {{{1, 2, 3}}, {{255, 0, 128}}};
  g.geometry.emplace_back(30, pc);
  Observation o;
  o.node_id = 30;
  o.frame = 4;
  o.box2d = {1.5, 2.5, 100, 200};
  o.score = 0.77;
  o.camera_position = {0.1, 0.2, 0.3};
  o.view_direction = {0, 0, 1};
  g.observations.push_back(o);
  return g;
}

Store fresh(const TempDir& tmp, const std::string& name) {
  OpenOptions o;
  o.mode = OpenOptions::Mode::Create;
  return Store::open(tmp.path(name), o);
}

std::string parse_error(const std::string& text) { return test::graph_json_error(text, "g.json"); }

const char* kMinimal = R"({"format":"fsg-graph","version":1,"scenes":[{"name":"s","nodes":[
  {"id":1,"role":"object","label":"cabinet","box_min":[0,0,0],"box_max":[1,1,1]},
  {"id":2,"role":"unit","label":"knob","box_min":[0,0,0],"box_max":[0.1,0.1,0.1]}],
  "edges":[{"child":2,"parent":1}]}]})";

}  // namespace

TEST(GraphJson, ExportImportExportIsByteIdentical) {
  TempDir tmp;
  Store a = fresh(tmp, "a.fsg");
  const SceneId sa = a.write_scene_graph(rich_graph());
  const std::string first = write_graph_json({a.read_scene_graph(sa, true)}, true);
  const auto parsed = read_graph_json(first, "first.json");
  ASSERT_EQ(parsed.size(), 1u);
  Store b = fresh(tmp, "b.fsg");
  const SceneId sb = b.write_scene_graph(parsed[0]);
  const SceneGraph back = b.read_scene_graph(sb, true);
  EXPECT_EQ(write_graph_json({back}, true), first);
  // And the structs themselves are equal to what was written first.
  const SceneGraph orig = a.read_scene_graph(sa, true);
  EXPECT_EQ(back.nodes, orig.nodes);
  EXPECT_EQ(back.edges, orig.edges);
  EXPECT_EQ(back.candidates, orig.candidates);
  EXPECT_EQ(back.candidate_history, orig.candidate_history);
  EXPECT_EQ(back.observations, orig.observations);
  ASSERT_EQ(back.geometry.size(), 1u);
  EXPECT_EQ(back.geometry[0].second, rich_graph().geometry[0].second);
  EXPECT_EQ(back.scene.reference_view, rich_graph().scene.reference_view);
  EXPECT_EQ(back.scene.up, rich_graph().scene.up);
  EXPECT_EQ(back.scene.config_json, rich_graph().scene.config_json);
}

TEST(GraphJson, GeometryIsOptional) {
  TempDir tmp;
  Store a = fresh(tmp, "a.fsg");
  const SceneId s = a.write_scene_graph(rich_graph());
  const std::string text = write_graph_json({a.read_scene_graph(s, false)}, false);
  EXPECT_EQ(text.find("\"points\""), std::string::npos);
  EXPECT_TRUE(read_graph_json(text, "x")[0].geometry.empty());
}

TEST(GraphJson, MinimalDocumentGetsDefaults) {
  const auto g = read_graph_json(kMinimal, "min.json");
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].scene.up, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(g[0].nodes[1].centroid, Eigen::Vector3d(0.05, 0.05, 0.05));
  EXPECT_EQ(g[0].edges[0].kind, EdgeKind::Part);
  EXPECT_EQ(g[0].edges[0].posterior, 1.0);
  EXPECT_EQ(g[0].edges[0].status, EdgeStatus::Confirmed);
}

TEST(GraphJson, ErrorsNameTheFileAndThePath) {
  EXPECT_EQ(parse_error("{"), parse_error("{"));  // deterministic
  EXPECT_EQ(parse_error("{").rfind("g.json: not valid JSON:", 0), 0u);
  EXPECT_EQ(parse_error(R"({"format":"other","version":1,"scenes":[]})"),
            "g.json: format: is 'other', expected 'fsg-graph'");
  EXPECT_EQ(parse_error(R"({"format":"fsg-graph","version":7,"scenes":[]})"),
            "g.json: version: 7 is not supported (this fsg reads version 1)");
  EXPECT_EQ(parse_error(test::with_replaced(kMinimal, "\"unit\"", "\"gizmo\"")),
            "g.json: scenes[0].nodes[1].role: unknown role 'gizmo' (expected object, carrier or unit)");
  EXPECT_EQ(parse_error(test::with_replaced(kMinimal, "[0.1,0.1,0.1]", "[0.1,0.1]")),
            "g.json: scenes[0].nodes[1].box_max: expected an array of 3 numbers");
  EXPECT_EQ(parse_error(test::with_replaced(kMinimal, "\"parent\":1", "\"parent\":9")),
            "g.json: scenes[0].edges[0].parent: refers to unknown node 9");
  EXPECT_EQ(parse_error(test::with_replaced(kMinimal, "\"id\":2", "\"id\":1")),
            "g.json: scenes[0].nodes[1].id: duplicate node id 1 (also nodes[0])");
  EXPECT_EQ(parse_error(test::with_replaced(kMinimal, "\"box_max\":[1,1,1]", "\"box_max\":[-1,1,1]")),
            "g.json: scenes[0].nodes[0]: box_min exceeds box_max");
  EXPECT_EQ(parse_error(test::with_replaced(kMinimal, "\"box_max\":[1,1,1]", "\"box_max\":[1,1,1],\"existence\":1.5")),
            "g.json: scenes[0].nodes[0].existence: 1.5 is outside [0, 1]");
  EXPECT_EQ(parse_error(test::with_replaced(kMinimal, "\"box_max\":[1,1,1]", "\"box_max\":[1,1,1],\"tentative\":1")),
            "g.json: scenes[0].nodes[0].tentative: expected true or false");
}

TEST(Exporters, DotShowsHierarchyKindsAndStatus) {
  SceneGraph g = rich_graph();
  const std::string dot = export_dot(g);
  EXPECT_EQ(dot.rfind("digraph \"rich\" {", 0), 0u);
  EXPECT_NE(dot.find("n30 [label=\"knob \\\"brass\\\"\\nunit #30\", shape=ellipse, color=\"#59a14f\"];"), std::string::npos) << dot;
  // The role colours are the viewer's (engine/role_colours.h, served by /api/config).
  EXPECT_NE(dot.find("n20 [label=\"drawer\\ncarrier #20\", shape=box, style=rounded, color=\"#f28e2b\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("n10 -> n20 [label=\"pull to open p=0.93\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("n20 -> n30 [label=\"p=0.51\", color=gray];"), std::string::npos) << dot;
  // The remote edge joins two clusters: it must not pull the layout.
  EXPECT_NE(dot.find("n10 -> n40 [label=\"control p=1.00\", style=dashed, constraint=false];"), std::string::npos) << dot;
  // Each object is a cluster with its parts; a part without an object gets a dashed one.
  const std::size_t cluster = dot.find("subgraph cluster_10 {"), other = dot.find("subgraph cluster_40 {");
  ASSERT_NE(cluster, std::string::npos) << dot;
  ASSERT_NE(other, std::string::npos) << dot;
  EXPECT_LT(cluster, dot.find("    n30 [")) << dot;
  EXPECT_GT(other, dot.find("    n30 [")) << dot;
  EXPECT_NE(dot.find("label=\"(no object)\""), std::string::npos) << dot;
}

TEST(Exporters, PlyHasOneVertexPerPointOrBoxCorner) {
  const SceneGraph g = rich_graph();
  const std::string ply = export_ply(g);
  // 3 nodes without points x 8 corners + 2 points.
  EXPECT_NE(ply.find("element vertex 26\n"), std::string::npos);
  EXPECT_NE(ply.find(" 89 161 79 30\n"), std::string::npos) << ply;  // unit colour #59a14f, node id 30
  EXPECT_NE(ply.find(" 78 121 167 10\n"), std::string::npos) << ply;  // object colour #4e79a7, node id 10
  EXPECT_NE(ply.find("(objects blue, carriers orange, units green)"), std::string::npos) << ply;
  std::size_t lines = 0;
  for (std::size_t p = ply.find("end_header\n") + 11; p < ply.size(); p = ply.find('\n', p) + 1) ++lines;
  EXPECT_EQ(lines, 26u);
}

// The comparison the round-trip tests use for whole exports and files: its
// failure message must name where the texts part and stay small however large
// they are (a plain EXPECT_EQ printed and diffed two multi-MB exports whole).
TEST(SameText, NamesTheFirstDifferenceAndStaysSmall) {
  EXPECT_TRUE(fsg::test::same_text("a\nb\n", "a\nb\n"));
  std::string expected(4'000'000, 'x');
  expected[2'000'000] = '\n';
  std::string actual = expected;
  actual[3'000'000] = 'y';
  const ::testing::AssertionResult r = fsg::test::same_text(actual, expected);
  ASSERT_FALSE(r);
  const std::string message = r.message();
  EXPECT_NE(message.find("first difference at byte 3000000, line 2"), std::string::npos) << message.substr(0, 300);
  EXPECT_NE(message.find("4000000 bytes against 4000000 expected"), std::string::npos) << message.substr(0, 300);
  EXPECT_LT(message.size(), 400u);
  // A prefix: the difference is where the shorter one ends.
  const std::string shorter = fsg::test::same_text("abc", "abcdef").message();
  EXPECT_NE(shorter.find("3 bytes against 6 expected; first difference at byte 3, line 1"), std::string::npos) << shorter;
  EXPECT_NE(shorter.find("actual:   ...abc\n  expected: ...abcdef"), std::string::npos) << shorter;
}
