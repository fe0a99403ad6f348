// Importing the 20 real SceneFun3D graphs.
#include "storage/interchange/graph_json.h"
#include "storage/interchange/scenefun3d.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <filesystem>
#include <map>

using namespace fsg;
using fsg::test::TempDir;

namespace {

// Per-scene (nodes, edges), counted independently from the source files.
const std::map<std::string, std::pair<int, int>> kExpected = {
    {"420683", {21, 12}}, {"421013", {22, 10}}, {"421015", {11, 7}},  {"421063", {12, 7}},  {"421254", {28, 23}},
    {"421267", {18, 11}}, {"421380", {22, 17}}, {"421602", {19, 13}}, {"422007", {16, 13}}, {"422391", {10, 4}},
    {"422813", {13, 8}},  {"422826", {10, 6}},  {"460417", {14, 8}},  {"460419", {14, 8}},  {"466183", {14, 6}},
    {"466192", {8, 5}},   {"466803", {6, 4}},   {"467293", {7, 5}},   {"468076", {9, 4}},   {"469011", {43, 24}}};

}  // namespace

TEST(SceneFun3D, ImportsAllTwentyScenesWithExactCounts) {
  FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
  TempDir tmp;
  OpenOptions o;
  o.mode = OpenOptions::Mode::Create;
  Store store = Store::open(tmp.path("sf.fsg"), o);
  int files = 0;
  {
    Store::Transaction tx(store);
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.find_first_not_of("0123456789") != name.size() - 5) continue;  // <digits>.json only
      store.write_scene_graph(read_scenefun3d_file(entry.path().string()));
      ++files;
    }
    tx.commit();
  }
  EXPECT_EQ(files, 20);
  std::int64_t nodes = 0, edges = 0, remote = 0;
  for (const SceneStats& s : store.stats().scenes) {
    remote += s.remote_edges;
    ASSERT_TRUE(kExpected.count(s.name)) << s.name;
    EXPECT_EQ(s.nodes, kExpected.at(s.name).first) << s.name;
    EXPECT_EQ(s.edges, kExpected.at(s.name).second) << s.name;
    EXPECT_EQ(s.carriers, 0) << "SceneFun3D graphs are two-level";
    EXPECT_EQ(s.confirmed_edges, s.edges);
    nodes += s.nodes;
    edges += s.edges;
  }
  EXPECT_EQ(nodes, 317);
  EXPECT_EQ(edges, 195);
  EXPECT_EQ(remote, 34);  // docs/interchange.md, remote rule
}

TEST(SceneFun3D, KeepsIdsRolesRelationsAndThePlanView) {
  FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
  const SceneGraph g = read_scenefun3d_file(dir + "/420683.json");
  EXPECT_EQ(g.scene.name, "420683");
  EXPECT_EQ(g.scene.up, Eigen::Vector3d(0, 0, 1));
  ASSERT_TRUE(g.scene.reference_view);
  EXPECT_EQ(g.scene.reference_view->view_direction(), Eigen::Vector3d(0, 1, 0));
  const Node& knob = g.nodes[0];
  EXPECT_EQ(knob.external_id, "1b45ca90-7c63-4bed-945b-ee564321a724");
  EXPECT_EQ(knob.label, "knob");
  EXPECT_EQ(knob.role, Role::Unit);
  EXPECT_DOUBLE_EQ(knob.box.min.z(), 382.660400390625);
  EXPECT_DOUBLE_EQ(knob.centroid.x(), 0.4708098769187927);
  // The switch -> ceiling light edge is remote; a handle -> door edge is a part.
  int remote = 0, part = 0;
  for (const Edge& e : g.edges) {
    const Node* child = g.find_node(e.child_id);
    ASSERT_NE(child, nullptr);
    if (child->label == "switch panel / electric outlet") {
      EXPECT_EQ(e.kind, EdgeKind::Remote);
      EXPECT_EQ(e.relation, "control, turn on or turn off");
      EXPECT_EQ(g.find_node(e.parent_id)->label, "ceiling light");
      ++remote;
    }
    if (child->label == "handle" && g.find_node(e.parent_id)->label == "door") {
      EXPECT_EQ(e.kind, EdgeKind::Part);
      ++part;
    }
    EXPECT_EQ(e.posterior, 1.0);
    EXPECT_EQ(e.status, EdgeStatus::Confirmed);
  }
  EXPECT_EQ(remote, 1);
  EXPECT_GE(part, 1);
}

TEST(SceneFun3D, RemoteRuleOnTheBenchmarkVocabulary) {
  EXPECT_TRUE(is_remote_relation("light switch", "control, turn on or turn off"));
  EXPECT_TRUE(is_remote_relation("remote", "control"));
  EXPECT_TRUE(is_remote_relation("electric outlet", "provide power"));
  EXPECT_TRUE(is_remote_relation("power strip", "provide power"));
  EXPECT_FALSE(is_remote_relation("faucet / handle", "control the water flow"));
  EXPECT_FALSE(is_remote_relation("knob", "rotate to adjust the setting"));
  EXPECT_FALSE(is_remote_relation("handle", "pull to open or close a drawer"));
}

TEST(SceneFun3D, BadFilesGetMessagesNamingTheField) {
  auto err = [](const std::string& text) {
    try {
      read_scenefun3d_text(text, "x.json");
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("(parsed)");
  };
  EXPECT_EQ(err("{}"), "x.json: (document): missing \"node_list\"");
  EXPECT_EQ(err(R"({"node_list":[{"node_id":"a","label":"knob","is_functional_part_like":true}]})"),
            "x.json: node_list[0]: missing \"geometry\"");
  EXPECT_EQ(err(R"({"node_list":[{"node_id":"a","label":"knob","is_functional_part_like":true,
                    "geometry":{"bbox_min":[0,0,0],"bbox_max":[1,1,1]}}],
                    "functional_relations":[{"first_node_id":"a","second_node_id":"zz"}]})"),
            "x.json: functional_relations[0].second_node_id: unknown node zz");
}
