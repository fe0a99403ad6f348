// Scene kinds and their ground truth: hierarchy, relations, boxes and points.
#include "ingest/sim/scenes.h"
#include "ingest/sim/vocabulary.h"

#include <gtest/gtest.h>

#include <map>

namespace fsg::sim {
namespace {

int count_label(const SimScene& s, const std::string& label) {
  int n = 0;
  for (const auto& i : s.instances) n += i.label == label;
  return n;
}

const SimInstance* find(const SimScene& s, const std::string& external_id) {
  for (const auto& i : s.instances)
    if (i.external_id == external_id) return &i;
  return nullptr;
}

TEST(Scenes, KitchenHierarchy) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const SimScene s = make_kitchen(seed);
    const SimInstance* panel = find(s, "oven/control panel");
    ASSERT_NE(panel, nullptr);
    EXPECT_EQ(panel->role, Role::Carrier);
    EXPECT_EQ(s.instances[static_cast<std::size_t>(panel->parent)].label, "oven");
    int knobs = 0, caps = 0, bottles = 0;
    for (const auto& i : s.instances) {
      if (i.parent >= 0 && s.instances[static_cast<std::size_t>(i.parent)].external_id == "oven/control panel") {
        ++knobs;
        EXPECT_EQ(i.label, "knob");
        EXPECT_EQ(i.relation, "rotate to adjust the setting");
      }
      if (i.label == "cap") {
        ++caps;
        EXPECT_EQ(s.instances[static_cast<std::size_t>(i.parent)].label, "bottle");  // O <- U
      }
      bottles += i.label == "bottle";
      if (i.label == "drawer") {  // O <- C <- U
        EXPECT_EQ(s.instances[static_cast<std::size_t>(i.parent)].label, "cabinet");
        EXPECT_EQ(i.relation, "pull to open or close a drawer");
      }
      if (i.role == Role::Unit && i.parent >= 0) {
        EXPECT_FALSE(i.relation.empty()) << i.external_id;
      }
    }
    EXPECT_GE(knobs, 4);
    EXPECT_LE(knobs, 6);
    EXPECT_GE(bottles, 3);
    EXPECT_LE(bottles, 6);
    EXPECT_EQ(caps, bottles);
    EXPECT_EQ(count_label(s, "kettle"), 1);
    EXPECT_EQ(count_label(s, "fridge"), 1);
    EXPECT_EQ(count_label(s, "faucet"), 1);
    ASSERT_NE(find(s, "kettle/lid/knob"), nullptr);
    ASSERT_NE(find(s, "pot/lid/knob"), nullptr);
  }
}

TEST(Scenes, BedroomHasTwoDressersAndRemoteEdges) {
  const SimScene s = make_bedroom(5);
  EXPECT_EQ(count_label(s, "dresser"), 2);
  EXPECT_EQ(count_label(s, "nightstand"), 2);
  EXPECT_EQ(count_label(s, "wardrobe"), 1);
  const SimInstance* sw = find(s, "light switch");
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(sw->kind, EdgeKind::Remote);
  EXPECT_EQ(s.instances[static_cast<std::size_t>(sw->parent)].label, "ceiling light");
  EXPECT_EQ(sw->relation, "control, turn on or turn off");
  const SimInstance* remote = find(s, "remote control");
  ASSERT_NE(remote, nullptr);
  EXPECT_EQ(s.instances[static_cast<std::size_t>(remote->parent)].label, "television");
  // Dressers: 2 columns of 3-5 drawers, each drawer with one knob.
  const auto children = s.part_children();
  for (std::size_t i = 0; i < s.instances.size(); ++i) {
    if (s.instances[i].label != "dresser") continue;
    const auto& drawers = children[i];
    EXPECT_EQ(drawers.size() % 2, 0u);
    EXPECT_GE(drawers.size(), 6u);
    EXPECT_LE(drawers.size(), 10u);
    for (int d : drawers) {
      ASSERT_EQ(children[static_cast<std::size_t>(d)].size(), 1u);
      EXPECT_EQ(s.instances[static_cast<std::size_t>(children[static_cast<std::size_t>(d)][0])].label, "knob");
    }
  }
}

TEST(Scenes, GroundTruthBoxesContainTheirPointsAndParts) {
  for (const std::string& kind : scene_kinds()) {
    const SimScene s = make_scene(kind, 11);
    const SceneGraph g = ground_truth(s, kind);
    ASSERT_EQ(g.nodes.size(), s.instances.size());
    ASSERT_EQ(g.geometry.size(), g.nodes.size());
    for (std::size_t i = 0; i < g.nodes.size(); ++i) {
      const Node& n = g.nodes[i];
      const PointCloud& pc = g.geometry[i].second;
      ASSERT_FALSE(pc.xyz.empty()) << n.external_id;
      EXPECT_EQ(n.point_count, static_cast<std::int64_t>(pc.xyz.size()));
      Box3 grown = n.box;  // points are floats: allow their rounding
      grown.min.array() -= 1e-5;
      grown.max.array() += 1e-5;
      for (const auto& p : pc.xyz) ASSERT_TRUE(grown.contains(p.cast<double>())) << kind << " " << n.external_id;
    }
    for (const Edge& e : g.edges) {
      const Node* child = g.find_node(e.child_id);
      const Node* parent = g.find_node(e.parent_id);
      ASSERT_TRUE(child && parent);
      if (e.kind == EdgeKind::Part) {  // a part lies inside its parent's box
        EXPECT_TRUE(parent->box.contains(child->box.min) && parent->box.contains(child->box.max)) << child->external_id;
      }
    }
  }
}

TEST(Scenes, GroundTruthLabelsCarrySynonyms) {
  EXPECT_EQ(ground_truth_label("cabinet"), "cabinet / cupboard");
  EXPECT_EQ(ground_truth_label("dresser"), "dresser / chest of drawers");
  EXPECT_EQ(ground_truth_label("handle"), "handle");  // "drawer handle" is the same head noun
  EXPECT_EQ(ground_truth_label("unheard-of thing"), "unheard-of thing");
}

TEST(Scenes, SameSeedSameSceneOtherSeedOtherScene) {
  const SimScene a = make_kitchen(42), b = make_kitchen(42), c = make_kitchen(43);
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (std::size_t i = 0; i < a.primitives.size(); ++i) EXPECT_EQ(a.primitives[i].center, b.primitives[i].center);
  bool differs = a.primitives.size() != c.primitives.size();
  for (std::size_t i = 0; !differs && i < a.primitives.size(); ++i) differs = a.primitives[i].center != c.primitives[i].center;
  EXPECT_TRUE(differs);
  EXPECT_THROW(make_scene("garage", 1), std::invalid_argument);
}

}  // namespace
}  // namespace fsg::sim
