// `fsg synth --from-graph`: a real SceneFun3D layout rendered with its graph as
// the ground truth (docs/simulator.md, "Real layouts").
#include "ingest/sim/scene_from_graph.h"
#include "storage/interchange/graph_json.h"
#include "storage/interchange/scenefun3d.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

namespace fsg::test {
namespace {

TEST(SceneFromGraph, TheRenderedLayoutIsTheGraph) {
  FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
  const SceneGraph g = read_scenefun3d_file(dir + "/420683.json");
  const sim::SimScene s = sim::scene_from_graph(g, 1);
  ASSERT_EQ(s.instances.size(), g.nodes.size());
  const SceneGraph gt = sim::ground_truth(s, "420683-s1");
  ASSERT_EQ(gt.nodes.size(), g.nodes.size());
  // One shift moves every box; units keep their sizes (moved out of their
  // parent's face), objects without units keep their boxes exactly.
  std::map<NodeId, NodeId> parent;  // part edges: a box includes its parts
  for (const Edge& e : gt.edges)
    if (e.kind == EdgeKind::Part) parent[e.child_id] = e.parent_id;
  Box3 all;
  for (const Node& n : g.nodes) all.extend(n.box);
  const Eigen::Vector3d offset(0.6 - all.min.x(), 0.6 - all.min.y(), -all.min.z());
  int exact = 0;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& a = g.nodes[i];
    const Node& b = gt.nodes[i];
    EXPECT_EQ(b.label, a.label);
    EXPECT_EQ(b.role, a.role);
    EXPECT_EQ(b.external_id, a.external_id);
    if (a.role == Role::Unit) {
      const Eigen::Vector3d size = a.box.max - a.box.min, got = b.box.max - b.box.min;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], std::max(size[k], std::min(0.01, got[k])), 1e-9) << a.label;
      continue;
    }
    bool has_units = false;
    for (const auto& [c, p] : parent) has_units |= p == b.id;
    if (has_units) continue;
    EXPECT_LT((b.box.min - (a.box.min + offset)).norm(), 1e-9) << a.label;
    EXPECT_LT((b.box.max - (a.box.max + offset)).norm(), 1e-9) << a.label;
    ++exact;
  }
  EXPECT_GE(exact, 3);  // 420683 has 3 objects with no parts
  // Every node with an annotated relation keeps one parent, with its relation text.
  std::map<NodeId, const Edge*> first;
  for (const Edge& e : g.edges)
    if (!first.count(e.child_id) || (e.kind == EdgeKind::Part && first[e.child_id]->kind != EdgeKind::Part)) first[e.child_id] = &e;
  ASSERT_EQ(gt.edges.size(), first.size());
  for (const Edge& e : gt.edges) {
    ASSERT_TRUE(first.count(e.child_id));
    EXPECT_EQ(e.parent_id, first[e.child_id]->parent_id);
    EXPECT_EQ(e.relation, first[e.child_id]->relation);
    EXPECT_EQ(e.kind, first[e.child_id]->kind);
  }
  // A unit moved out of its parent has its centre outside the parent's box.
  for (const Edge& e : gt.edges) {
    if (e.kind != EdgeKind::Part) continue;
    const Node& c = gt.nodes[static_cast<std::size_t>(e.child_id - 1)];
    const Node& p = g.nodes[static_cast<std::size_t>(e.parent_id - 1)];
    Box3 pb = p.box;
    pb.min += offset;
    pb.max += offset;
    EXPECT_FALSE(pb.contains(c.box.center())) << c.label;
  }
  EXPECT_GE(s.keyframes.size(), 2u);
}

TEST(SceneFromGraph, SynthRendersEveryLayoutAndValidates) {
  FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
  TempDir tmp;
  for (const char* id : {"421013", "466183"}) {
    const std::string out = tmp.path(id);
    const auto r = run_fsg(std::string("synth '") + out + "' --from-graph '" + dir + "/" + id + ".json' --seed 2 --frames 6 --width 96 --height 72");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto v = run_fsg("validate '" + out + "'");
    EXPECT_EQ(v.out, std::string("OK: ") + id + "-s2 (fsg-sequence v1, 6 frames, 96x72)\n");
    const SceneGraph gt = read_graph_json_file(out + "/gt.json").at(0);
    EXPECT_EQ(gt.nodes.size(), read_scenefun3d_file(dir + "/" + id + ".json").nodes.size());
  }
}

TEST(SceneFromGraph, BadLayoutsAreClearErrors) {
  TempDir tmp;
  auto r = run_fsg("synth '" + tmp.path("x") + "' --from-graph '" + tmp.path("none.json") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("none.json"), std::string::npos) << r.err;
  write_text(tmp.path("empty.json"), "{\"scene_id\": \"e\", \"node_list\": []}");
  r = run_fsg("synth '" + tmp.path("x") + "' --from-graph '" + tmp.path("empty.json") + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("the graph 'e' has no nodes"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fsg::test
