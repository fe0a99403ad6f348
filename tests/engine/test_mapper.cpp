#include "engine/association.h"
#include "engine/mapper.h"
#include "tests/engine/box_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <set>

namespace fsg {
namespace {

using test::SceneBox;

std::vector<SceneBox> kitchen() { return test::small_kitchen(); }

CameraIntrinsics camera() { return test::box_camera(160, 120); }

std::vector<Frame> sequence(const std::vector<SceneBox>& scene, int frames) {
  std::vector<Frame> out;
  for (int t = 0; t < frames; ++t) {
    const Eigen::Vector3d pos(0.2 + 0.6 * t / std::max(1, frames - 1), -1.4, 0.45);
    out.push_back(test::render(scene, camera(), test::camera_looking_along_y(pos), t));
  }
  return out;
}

// For each GT box, the node of its label and role whose centroid lies within
// 5 cm of the box (only the front faces are seen), nearest to the box centre;
// nodes merged into others are not in the graph.
std::vector<NodeId> match_gt(const Mapper& m, const std::vector<SceneBox>& scene) {
  std::vector<NodeId> out;
  const SceneGraph g = m.graph(false, true);
  for (const auto& b : scene) {
    NodeId best = kNoNode;
    double bd = 1e9;
    for (const Node& n : g.nodes) {
      if (n.role != b.role || n.label != b.label || n.status != NodeStatus::Active) continue;
      if (box_gap(b.box, Box3::from_min_max(n.centroid, n.centroid)) > 0.05) continue;
      const double d = (n.centroid - b.box.center()).norm();
      if (d < bd) { bd = d; best = n.id; }
    }
    out.push_back(best);
  }
  return out;
}

TEST(Mapper, CleanDetectionsRecoverTheGroundTruthGraph) {
  const auto scene = kitchen();
  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  for (const Frame& f : sequence(scene, 8)) m.process(f);
  ASSERT_EQ(m.node_count(), scene.size());
  const auto ids = match_gt(m, scene);
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_NE(ids[i], kNoNode) << "GT box " << i << " " << scene[i].label;
  const auto edges = m.edges(true);
  std::map<NodeId, NodeId> parent;
  for (const Edge& e : edges) parent[e.child_id] = e.parent_id;
  EXPECT_EQ(edges.size(), 5u);
  EXPECT_EQ(m.edge_count(), 5u);
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (scene[i].parent < 0) continue;
    EXPECT_EQ(parent[ids[i]], ids[static_cast<std::size_t>(scene[i].parent)]) << "child " << i;
  }
  // Without stage 4, every fine node hangs from its object.
  for (const Edge& e : m.edges(false)) EXPECT_EQ(m.node(e.parent_id)->role, Role::Object);
  // The handle edge carries the map's relation.
  for (const Edge& e : edges) {
    if (e.child_id == ids[3]) {
      EXPECT_EQ(e.relation, "pull to open or close");
    }
  }
}

TEST(Mapper, AFrontEndRoleTheMapRulesOutIsReplacedByTheMapsRole) {
  // Every other frame the front end calls the upper drawer an object: the map
  // says a drawer is a carrier, so the detections still fuse into one carrier
  // node instead of starting an object duplicate that would steal its handle.
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 0; t < frames.size(); t += 2)
    for (Detection& d : frames[t].detections)
      if (d.label == "drawer" && d.box[1] < 50) d.role = Role::Object;
  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) m.process(f);
  EXPECT_EQ(m.node_count(), scene.size());
  for (const Node& n : m.graph(false, true).nodes) {
    if (n.label == "drawer") {
      EXPECT_EQ(n.role, Role::Carrier);
    }
  }
}

TEST(Mapper, AnObjectRoleDoorInsideItsCabinetIsTheCabinetsCarrier) {
  // The front end names the upper drawer "door" and, every other frame,
  // calls it an object. The map allows "door" as an object (a room door),
  // but the cabinet seen around it lists doors as its carriers: those
  // detections fuse into the one door carrier node instead of starting an
  // object "door" node beside the cabinet (the duplicate that, seen in the
  // same frames as the cabinet, later took the cabinet's detections on
  // RedKitchen and could never be merged back).
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 0; t < frames.size(); ++t)
    for (Detection& d : frames[t].detections)
      if (d.label == "drawer" && d.box[1] < 50) {
        d.label = "door";
        if (t % 2 == 0) d.role = Role::Object;
      }
  for (const bool rule : {true, false}) {
    EngineConfig c;
    c.candidates.parts_inside_objects = rule;
    Mapper m(c, InteractabilityMap::default_map(), camera());
    for (const Frame& f : frames) m.process(f);
    const SceneGraph g = m.graph(false, true);
    int doors = 0, object_doors = 0;
    for (const Node& n : g.nodes) {
      if (n.label != "door" || n.status != NodeStatus::Active) continue;
      ++doors;
      object_doors += n.role == Role::Object;
    }
    if (rule) {
      EXPECT_EQ(m.node_count(), scene.size());
      EXPECT_EQ(doors, 1);
      EXPECT_EQ(object_doors, 0);
    } else {
      EXPECT_EQ(object_doors, 1) << "without the rule the object-role detections start an object door";
    }
  }
}

// fusion.label_pool_similarity reaches the node's label: the cabinet is
// called "nightstand" in 4 of 10 frames (a confusion), "dresser" in 3 and
// "drawer chest" in 3 (two names of one thing, J 0.8 here): one node, named
// "dresser" with the pooling, "nightstand" without it.
TEST(Mapper, TheNamesOfOneThingOutvoteAConfusionTogether) {
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 10);
  for (std::size_t t = 0; t < frames.size(); ++t)
    for (Detection& d : frames[t].detections)
      if (d.label == "cabinet") d.label = t < 4 ? "nightstand" : t < 7 ? "dresser" : "drawer chest";
  const auto J = [](const std::string& a, const std::string& b) {
    if (a == b) return 1.0;
    const std::set<std::string> pair = {a, b};
    if (pair == std::set<std::string>{"dresser", "drawer chest"}) return 0.8;
    const std::set<std::string> names = {"nightstand", "dresser", "drawer chest"};
    return names.count(a) && names.count(b) ? 0.7 : token_label_similarity(a, b);
  };
  for (const double pool : {0.75, 0.0}) {
    EngineConfig config;
    config.fusion.label_pool_similarity = pool;
    Mapper m(config, InteractabilityMap::default_map(), camera(), J);
    for (const Frame& f : frames) m.process(f);
    std::vector<std::string> objects;
    for (const Node& n : m.graph(false, true).nodes)
      if (n.role == Role::Object && n.status == NodeStatus::Active && n.label != "bottle") objects.push_back(n.label);
    EXPECT_EQ(objects, std::vector<std::string>{pool > 0 ? "dresser" : "nightstand"}) << "pool " << pool;
  }
}

TEST(Mapper, AHandleSeenOnlyWithoutItsCabinetHangsUnderTheDrawerItLayInside) {
  // The cabinet is never detected in the frames that show the top handle
  // (and those frames show the handle only), so stage 3 has no object to
  // pair the handle with; its mask lay inside the top drawer's in each of
  // them: stage 4 gives it that drawer, a provisional edge (no evidence: L = 0).
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 0; t < frames.size(); ++t) {
    auto& ds = frames[t].detections;
    const bool late = t >= 4;
    ds.erase(std::remove_if(ds.begin(), ds.end(),
                            [&](const Detection& d) {
                              const bool top_handle = d.label == "handle" && d.box[1] < 50;
                              return late ? d.label == "cabinet" : top_handle;
                            }),
             ds.end());
  }
  for (const bool rule : {true, false}) {
    EngineConfig c;
    c.hierarchy.orphan_units = rule;
    c.hierarchy.contained_orphans = false;  // this test is about 2D support alone
    Mapper m(c, InteractabilityMap::default_map(), camera());
    for (const Frame& f : frames) m.process(f);
    const auto ids = match_gt(m, scene);
    ASSERT_NE(ids[3], kNoNode) << "the top handle's node";
    ASSERT_NE(ids[1], kNoNode) << "the top drawer's node";
    EXPECT_TRUE(m.candidates(ids[3]).empty()) << "no object was seen with the handle";
    const auto edges = m.edges(true);
    const auto it = std::find_if(edges.begin(), edges.end(), [&](const Edge& e) { return e.child_id == ids[3]; });
    if (!rule) {
      EXPECT_EQ(it, edges.end());
      continue;
    }
    ASSERT_NE(it, edges.end());
    EXPECT_EQ(it->parent_id, ids[1]);
    EXPECT_EQ(it->status, EdgeStatus::Provisional);
    EXPECT_EQ(it->relation, "pull to open or close");
    EXPECT_GE(it->decision, c.hierarchy.min_score);
    const auto unshaped = m.edges(false);
    EXPECT_TRUE(std::none_of(unshaped.begin(), unshaped.end(), [&](const Edge& e) { return e.child_id == ids[3]; }))
        << "stage 4 only: the unshaped graph has no edge for it";
  }
}

TEST(Mapper, AHandleSeenWithNeitherItsCabinetNorItsDrawerHangsUnderTheCabinetHoldingIt) {
  // The top handle is detected only in frames 4-7, which detect neither the
  // cabinet nor the top drawer: stage 3 has no object to pair it with and
  // stage 4 no carrier that held it in 2D. Its points lie inside the
  // cabinet's box (grown by hierarchy.container_margin): with
  // hierarchy.contained_orphans it hangs under the cabinet, a provisional
  // edge (L = 0) whose posterior is the share of its points inside (1).
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 0; t < frames.size(); ++t) {
    auto& ds = frames[t].detections;
    const bool late = t >= 4;
    ds.erase(std::remove_if(ds.begin(), ds.end(),
                            [&](const Detection& d) {
                              const bool top = d.box[1] < 50;
                              if (d.label == "handle" && top) return !late;
                              return late && (d.label == "cabinet" || (d.label == "drawer" && top));
                            }),
             ds.end());
  }
  for (const bool rule : {true, false}) {
    EngineConfig c;
    c.hierarchy.contained_orphans = rule;
    Mapper m(c, InteractabilityMap::default_map(), camera());
    for (const Frame& f : frames) m.process(f);
    const auto ids = match_gt(m, scene);
    ASSERT_NE(ids[3], kNoNode) << "the top handle's node";
    ASSERT_NE(ids[0], kNoNode) << "the cabinet's node";
    ASSERT_FALSE(m.tentative(ids[0]));
    EXPECT_TRUE(m.candidates(ids[3]).empty()) << "no object was seen with the handle";
    const auto edges = m.edges(true);
    const auto it = std::find_if(edges.begin(), edges.end(), [&](const Edge& e) { return e.child_id == ids[3]; });
    if (!rule) {
      EXPECT_EQ(it, edges.end()) << "no 2D support either: without the rule no edge";
      continue;
    }
    ASSERT_NE(it, edges.end());
    EXPECT_EQ(it->parent_id, ids[0]);
    EXPECT_EQ(it->kind, EdgeKind::Part);
    EXPECT_EQ(it->status, EdgeStatus::Provisional);
    EXPECT_EQ(it->log_odds, 0.0);
    EXPECT_EQ(it->posterior, 1.0);
  }
}

TEST(Mapper, NodesTheFramesShowButTheDetectorMissesBecomeTentative) {
  // The bottle is detected in the first two frames only, although every
  // frame shows it: each later frame is evidence against it (existence), so
  // it ends tentative; everything detected in every frame is certain.
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 2; t < frames.size(); ++t) {
    auto& ds = frames[t].detections;
    ds.erase(std::remove_if(ds.begin(), ds.end(), [](const Detection& d) { return d.label == "bottle"; }), ds.end());
  }
  EngineConfig c;
  c.calibration = CalibrationConfig{};  // the model's own P(exists) (the identity map)
  Mapper m(c, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) m.process(f);
  const SceneGraph g = m.graph(false, true);
  ASSERT_EQ(g.nodes.size(), scene.size());
  std::map<NodeId, const Node*> by_id;
  for (const Node& n : g.nodes) by_id[n.id] = &n;
  for (const Node& n : g.nodes) {
    const bool missed = n.label == "bottle";
    ASSERT_TRUE(n.existence) << n.label;
    EXPECT_EQ(n.tentative, missed) << n.label << " P(exists) " << *n.existence;
    if (missed) EXPECT_LT(*n.existence, 0.01) << n.label;
    else EXPECT_GT(*n.existence, 0.999) << n.label;
    EXPECT_EQ(n.status, NodeStatus::Active);
  }
  // The cap keeps its edge to the tentative bottle (its only candidate), so a
  // query that asks for tentative nodes still finds the hierarchy.
  EXPECT_EQ(g.edges.size(), 5u);
  for (const Edge& e : g.edges)
    EXPECT_EQ(by_id.at(e.parent_id)->tentative, by_id.at(e.child_id)->label == "cap") << by_id.at(e.child_id)->label;
  // With the threshold at 0 nothing is tentative (the paper's graph).
  c.existence.tentative_below = 0;
  Mapper all(c, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) all.process(f);
  for (const Node& n : all.graph(false, true).nodes) EXPECT_FALSE(n.tentative) << n.label;
}

TEST(Mapper, ANodeDetectedOnlyAtFalsePositiveScoresStaysTentative) {
  // The bottle is detected in every frame, but always at 0.4, the score of
  // the detector's false positives (existence.score_evidence): each frame's
  // detection (+2.9) is cancelled by its score (-3), so it stays near the
  // prior; the others, detected at 0.9, are certain. With the score ignored
  // the bottle is certain too.
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (Frame& f : frames)
    for (Detection& d : f.detections)
      if (d.label == "bottle") d.score = 0.4;
  EngineConfig c;
  c.calibration = CalibrationConfig{};  // the model's own P(exists)
  for (const bool use_score : {true, false}) {
    c.existence.score_evidence = use_score;
    Mapper m(c, InteractabilityMap::default_map(), camera());
    for (const Frame& f : frames) m.process(f);
    const SceneGraph g = m.graph(false, true);
    ASSERT_EQ(g.nodes.size(), scene.size());
    for (const Node& n : g.nodes) {
      ASSERT_TRUE(n.existence) << n.label;
      const bool low = use_score && n.label == "bottle";
      EXPECT_EQ(n.tentative, low) << n.label << " P(exists) " << *n.existence << " score evidence " << use_score;
      if (low) EXPECT_LT(*n.existence, 0.2) << n.label;
      else EXPECT_GT(*n.existence, 0.999) << n.label;
    }
  }
}

// The top drawer (detection d1) seen as its right 55% in frames 4-7, as if
// something in front cut its mask: no gate takes that slice for the drawer
// (its centroid is 16 cm from the drawer's), so a duplicate starts.
std::vector<Frame> with_cut_drawer(const std::vector<SceneBox>& scene) {
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 4; t < frames.size(); ++t)
    for (Detection& d : frames[t].detections)
      if (d.id == "d1") test::crop_columns(d, 0.45, 1.0);
  return frames;
}

TEST(Mapper, ReconciliationMergesTheSliceIntoItsDrawerAndMovesItsEvidence) {
  const auto scene = kitchen();
  const auto frames = with_cut_drawer(scene);
  EngineConfig off;
  off.reconcile.enabled = false;
  Mapper split(off, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) split.process(f);
  ASSERT_EQ(split.node_count(), scene.size() + 1);  // the slice is a second top drawer
  EXPECT_EQ(split.reconcile_all(), 0);

  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  int merged = 0;
  for (const Frame& f : frames) merged += m.process(f).merged;
  // The pass after frame 4 (every 5 frames) merged the slice of frame 4 into
  // the drawer of frames 0-3; frame 5's slice started again (the gate still
  // fails), took frames 6 and 7, and the final pass merged it too.
  EXPECT_EQ(merged, 1);
  ASSERT_EQ(m.merges().size(), 1u);
  EXPECT_EQ(m.merges()[0].frame, 4);
  EXPECT_EQ(m.reconcile_all(), 1);
  EXPECT_EQ(m.reconcile_all(), 0);
  ASSERT_EQ(m.merges().size(), 2u);
  EXPECT_EQ(m.merges()[0].survivor_id, m.merges()[1].survivor_id);
  EXPECT_EQ(m.merges()[1].frame, 7);
  const NodeMerge mg = m.merges()[1];
  EXPECT_EQ(m.node(mg.old_id)->frames, (std::vector<FrameIndex>{5, 6, 7}));
  EXPECT_EQ(m.node_count(), scene.size());
  EXPECT_EQ(m.id_count(), scene.size() + 2);
  const MapNode* slice = m.node(mg.old_id);
  const MapNode* drawer = m.node(mg.survivor_id);
  EXPECT_FALSE(slice->alive());
  EXPECT_EQ(slice->merged_into, drawer->id);
  EXPECT_EQ(m.current(mg.old_id), drawer->id);
  EXPECT_EQ(drawer->label, "drawer");
  EXPECT_EQ(drawer->observations, 8);
  EXPECT_EQ(drawer->frames, (std::vector<FrameIndex>{0, 1, 2, 3, 4, 5, 6, 7}));
  // Its candidate-parent distribution is one, with the evidence of all 8 frames.
  const auto cands = m.candidates(drawer->id);
  EXPECT_TRUE(m.candidates(slice->id).empty());
  std::int64_t pair_frames = 0;
  for (const Candidate& c : cands)
    if (c.parent_id != kNoNode) pair_frames += c.observations;
  EXPECT_EQ(pair_frames, 8);
  // The same graph as the split one otherwise: the top handle under the drawer.
  const auto ids = match_gt(m, scene);
  EXPECT_EQ(ids[1], drawer->id);
  std::map<NodeId, NodeId> parent;
  for (const Edge& e : m.edges(true)) parent[e.child_id] = e.parent_id;
  EXPECT_EQ(parent[ids[3]], drawer->id);
  EXPECT_EQ(parent[drawer->id], ids[0]);
  EXPECT_FALSE(parent.count(slice->id));
  // The delta carries the merge for the store.
  const MapperDelta d = m.take_delta();
  EXPECT_EQ(d.merges, m.merges());
}

TEST(Mapper, TwoDetectionsOfOneFrameSideBySideAreNeverMergedOneReportedTwiceIs) {
  // In frames 0 and 1 the front end reports the top drawer twice (the same
  // mask). The two nodes were matched in the same frames, but only with
  // nested boxes (identical here): one thing reported twice, not two
  // things, so reconciliation merges them (reconcile.nested_share). The
  // top and the bottom drawer, seen side by side in every frame, stay two.
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 0; t < 2; ++t) {
    Detection copy;
    for (const Detection& d : frames[t].detections)
      if (d.id == "d1") copy = d;
    copy.id = "d1-again";
    frames[t].detections.push_back(copy);
  }
  const auto top_drawers = [](const Mapper& m, bool alive_only) {
    std::vector<const MapNode*> out;
    for (NodeId id = 1; id <= static_cast<NodeId>(m.id_count()); ++id)
      if (m.node(id)->label == "drawer" && m.node(id)->centroid.z() > 0.4 && (m.node(id)->alive() || !alive_only))
        out.push_back(m.node(id));
    return out;
  };
  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) m.process(f);
  m.reconcile_all();
  ASSERT_EQ(top_drawers(m, false).size(), 2u);
  ASSERT_EQ(top_drawers(m, true).size(), 1u);
  const MapNode& top = *top_drawers(m, true)[0];
  ASSERT_EQ(m.merges().size(), 1u);
  EXPECT_EQ(m.merges()[0].survivor_id, top.id);
  EXPECT_FALSE(m.tentative(top.id));
  // The copy, a "drawer" as the survivor is, was a view of it: its boxes are
  // the survivor's sightings (frames 0 and 1 keep one box each, the
  // identical union; frame 3 the copy's alone), none kept apart as absorbed.
  EXPECT_EQ(top.frame_boxes.size(), top.frames.size());
  EXPECT_TRUE(top.absorbed_boxes.empty());
  // The bottom drawer was matched beside it in every frame: covisible.
  const MapNode* bottom = nullptr;
  for (NodeId id = 1; id <= static_cast<NodeId>(m.id_count()); ++id)
    if (m.node(id)->alive() && m.node(id)->label == "drawer" && m.node(id)->centroid.z() <= 0.4) bottom = m.node(id);
  ASSERT_NE(bottom, nullptr);
  const auto e = merge_evidence(top, *bottom, token_label_similarity, EngineConfig{}.reconcile);
  EXPECT_TRUE(e.covisible);
  EXPECT_FALSE(e.merge);
  // With every shared frame counted (nested_share 0, the reference's rule)
  // the copy stays a node of its own, and ends tentative.
  EngineConfig strict;
  strict.reconcile.nested_share = 0;
  Mapper r(strict, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) r.process(f);
  EXPECT_EQ(r.reconcile_all(), 0);
  EXPECT_TRUE(r.merges().empty());
  const auto two = top_drawers(r, true);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_TRUE(merge_evidence(*two[0], *two[1], token_label_similarity, strict.reconcile).covisible);
  // Association then hands the drawer's detection to one node or the other
  // from frame to frame (each takes 4 or 6 of the 8). On frame counts alone
  // (existence.score_evidence off) the one with fewer ends tentative; with
  // the scores (0.9, a real detection's each time) both are kept: the
  // existence model says a real thing is there, not that it is there once
  // (that is the nested rule's job, above).
  EXPECT_FALSE(r.tentative(two[0]->id));
  EXPECT_FALSE(r.tentative(two[1]->id));
  strict.existence.score_evidence = false;
  Mapper counts(strict, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) counts.process(f);
  counts.reconcile_all();
  const auto two_by_counts = top_drawers(counts, true);
  ASSERT_EQ(two_by_counts.size(), 2u);
  EXPECT_NE(counts.tentative(two_by_counts[0]->id), counts.tentative(two_by_counts[1]->id));
}

// The front end reports the two drawers (d1, d2) of a frame as one
// detection, their masks united (a segmenter merging adjacent siblings).
void merge_the_drawers(Frame& frame) {
  auto& ds = frame.detections;
  const auto top = std::find_if(ds.begin(), ds.end(), [](const Detection& d) { return d.id == "d1"; });
  const auto bottom = std::find_if(ds.begin(), ds.end(), [](const Detection& d) { return d.id == "d2"; });
  ASSERT_TRUE(top != ds.end() && bottom != ds.end());
  Detection both = *top;
  both.id = "d1+d2";
  both.box = top->box.cwiseMin(bottom->box);
  both.box.tail<2>() = top->box.tail<2>().cwiseMax(bottom->box.tail<2>());
  Mask m;
  m.x0 = static_cast<int>(both.box[0]);
  m.y0 = static_cast<int>(both.box[1]);
  m.width = static_cast<int>(both.box[2]) - m.x0;
  m.height = static_cast<int>(both.box[3]) - m.y0;
  m.bits.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  for (int y = m.y0; y < m.y0 + m.height; ++y)
    for (int x = m.x0; x < m.x0 + m.width; ++x)
      m.bits[static_cast<std::size_t>(y - m.y0) * m.width + (x - m.x0)] = top->mask.contains(x, y) || bottom->mask.contains(x, y);
  both.mask = m;
  ds.erase(std::remove_if(ds.begin(), ds.end(), [](const Detection& d) { return d.id == "d1" || d.id == "d2"; }), ds.end());
  ds.push_back(both);
}

TEST(Mapper, ADetectionOfTwoKnownDrawersAsOneIsLeftOut) {
  // Frames 4 and 5 report the two drawers as one detection (their masks
  // united, as a front end that merges adjacent siblings does). Both drawers
  // were detected apart in frames 0-3, so that detection is two things seen
  // as one: it is neither fused (no drawer grows over the other) nor started.
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 4; t < 6; ++t) merge_the_drawers(frames[t]);
  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  int left_out = 0;
  for (const Frame& f : frames) left_out += m.process(f).merged_detections;
  EXPECT_EQ(left_out, 2);
  EXPECT_EQ(m.node_count(), scene.size());
  const auto ids = match_gt(m, scene);
  for (int d : {1, 2}) {
    const MapNode* drawer = m.node(ids[static_cast<std::size_t>(d)]);
    ASSERT_TRUE(drawer);
    EXPECT_EQ(drawer->observations, 6);
    EXPECT_LT(drawer->box.max.z() - drawer->box.min.z(), 0.35);  // one drawer's height, not both
    // The detector saw both inside the merged mask: frames 4 and 5 are no
    // misses for their existence (association.merged_seen_not_missed).
    EXPECT_EQ(drawer->existence.count(4), 0u);
    EXPECT_EQ(drawer->existence.count(5), 0u);
    EXPECT_GT(drawer->existence.at(3), 0.0);
  }
  // Counted as misses, the frames lower each drawer's existence evidence.
  EngineConfig missed;
  missed.association.merged_seen_not_missed = false;
  Mapper x(missed, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) x.process(f);
  const auto xids = match_gt(x, scene);
  for (int d : {1, 2}) {
    const MapNode* drawer = x.node(xids[static_cast<std::size_t>(d)]);
    ASSERT_TRUE(drawer);
    ASSERT_EQ(drawer->existence.count(4), 1u);
    EXPECT_LT(drawer->existence.at(4), 0.0);
    EXPECT_LT(drawer->existence_sum, m.node(ids[static_cast<std::size_t>(d)])->existence_sum);
  }
  // Without the guard the united detection fuses into one drawer, which then
  // spans both until frame 6 sees them apart and splits it
  // (association.split_merged); without that too it spans both for good.
  const auto tallest_drawer = [&](bool split) {
    EngineConfig off;
    off.association.merged_guard = false;
    off.association.split_merged = split;
    Mapper u(off, InteractabilityMap::default_map(), camera());
    int splits = 0;
    for (const Frame& f : frames) {
      const FrameReport r = u.process(f);
      EXPECT_EQ(r.merged_detections, 0);
      splits += r.split_nodes;
    }
    EXPECT_EQ(splits, split ? 1 : 0);
    double tallest = 0;
    for (NodeId id = 1; id <= static_cast<NodeId>(u.id_count()); ++id)
      if (u.node(id)->alive() && u.node(id)->label == "drawer")
        tallest = std::max(tallest, u.node(id)->box.max.z() - u.node(id)->box.min.z());
    return tallest;
  };
  EXPECT_LT(tallest_drawer(true), 0.35);
  EXPECT_GT(tallest_drawer(false), 0.6);
}

TEST(Mapper, ADrawerBornFromAMergedMaskIsSplitWhenTheDrawersAreSeenApart) {
  // Frames 0-4 report the two drawers as one detection: the drawer node it
  // starts spans both (nothing could tell them apart yet), and both handles
  // lie inside its mask. From frame 5 on they are detected apart: the upper
  // one is matched to the spanning node, the lower one starts a node inside
  // that node's projection. That frame splits the spanning node: the lower
  // drawer's points and the lower handle's 2D support (5 merged frames)
  // move to the new node, so each drawer is one drawer high and each handle
  // ends under its own drawer.
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 0; t < 5; ++t) merge_the_drawers(frames[t]);
  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  int splits = 0;
  for (const Frame& f : frames) splits += m.process(f).split_nodes;
  m.reconcile_all();
  EXPECT_EQ(splits, 1);
  const auto ids = match_gt(m, scene);
  std::map<NodeId, NodeId> parent;
  for (const Edge& e : m.edges(true)) parent[e.child_id] = e.parent_id;
  for (int d : {1, 2}) {
    const MapNode* drawer = m.node(ids[static_cast<std::size_t>(d)]);
    ASSERT_TRUE(drawer) << "drawer " << d;
    EXPECT_LT(drawer->box.max.z() - drawer->box.min.z(), 0.35) << "drawer " << d;  // one drawer's height
  }
  EXPECT_NE(ids[1], ids[2]);
  EXPECT_EQ(parent[ids[3]], ids[1]);
  EXPECT_EQ(parent[ids[4]], ids[2]);
  // Without the split the first node keeps spanning both drawers and takes
  // the lower handle (5 merged frames against 3 of its own drawer).
  EngineConfig off;
  off.association.split_merged = false;
  Mapper u(off, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) EXPECT_EQ(u.process(f).split_nodes, 0);
  u.reconcile_all();
  double tallest = 0;
  for (NodeId id = 1; id <= static_cast<NodeId>(u.id_count()); ++id)
    if (u.node(id)->alive() && u.node(id)->label == "drawer")
      tallest = std::max(tallest, u.node(id)->box.max.z() - u.node(id)->box.min.z());
  EXPECT_GT(tallest, 0.6);
  // Seen apart from the first frame on, no node ever holds both: no split.
  Mapper clean(EngineConfig{}, InteractabilityMap::default_map(), camera());
  for (const Frame& f : sequence(scene, 8)) EXPECT_EQ(clean.process(f).split_nodes, 0);
}

TEST(Mapper, AblationsRunOnTheSameEngine) {
  const auto scene = kitchen();
  for (Ablation a : {Ablation::AssocOpenFG, Ablation::NoGoCount, Ablation::Hierarchy2D}) {
    EngineConfig c;
    c.ablation = a;
    Mapper m(c, InteractabilityMap::default_map(), camera());
    for (const Frame& f : sequence(scene, 6)) m.process(f);
    const auto ids = match_gt(m, scene);
    std::map<NodeId, NodeId> parent;
    for (const Edge& e : m.edges(true)) parent[e.child_id] = e.parent_id;
    // On clean input every variant still finds the handle -> drawer edges.
    EXPECT_EQ(parent[ids[3]], ids[1]) << to_string(a);
    EXPECT_EQ(parent[ids[6]], ids[5]) << to_string(a);
  }
}

TEST(Mapper, SnapshotResumesToTheSameGraph) {
  const auto scene = kitchen();
  const auto frames = sequence(scene, 8);
  Mapper full(EngineConfig{}, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) full.process(f);
  Mapper first(EngineConfig{}, InteractabilityMap::default_map(), camera());
  for (int t = 0; t < 4; ++t) first.process(frames[static_cast<std::size_t>(t)]);
  const auto bytes = first.save_state();
  Mapper resumed(EngineConfig{}, InteractabilityMap::default_map(), camera());
  resumed.load_state(bytes);
  EXPECT_EQ(resumed.save_state(), bytes);
  // Each node's mask sizes (existence.area_from_detections) come back.
  std::size_t sizes = 0;
  for (NodeId id = 1; id <= static_cast<NodeId>(first.id_count()); ++id) {
    EXPECT_EQ(resumed.node(id)->mask_sizes, first.node(id)->mask_sizes) << "node " << id;
    sizes += first.node(id)->mask_sizes.size();
  }
  EXPECT_GT(sizes, 0u);
  for (int t = 4; t < 8; ++t) resumed.process(frames[static_cast<std::size_t>(t)]);
  EXPECT_EQ(resumed.save_state(), full.save_state());
  const SceneGraph a = full.graph(true, true), b = resumed.graph(true, true);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.candidates, b.candidates);
  // A snapshot without points reloads them from elsewhere (the store's geometry).
  Mapper lean(EngineConfig{}, InteractabilityMap::default_map(), camera());
  lean.load_state(first.save_state(false), [&](NodeId id) {
    PointCloud pc;
    pc.xyz = first.node(id)->points;
    pc.rgb.assign(first.node(id)->colors.begin(), first.node(id)->colors.end());
    return pc;
  });
  EXPECT_EQ(lean.save_state(), bytes);
  // (Each node's detection box per frame, 40 bytes a sighting, is in both.)
  EXPECT_LT(first.save_state(false).size(), bytes.size() / 3);
  // Corrupt snapshots are refused, not read past their end.
  auto cut = bytes;
  cut.resize(cut.size() / 2);
  EXPECT_THROW(resumed.load_state(cut), std::invalid_argument);
  EXPECT_THROW(resumed.load_state({1, 2, 3}), std::invalid_argument);
}

TEST(Mapper, DeltaListsWhatChanged) {
  const auto scene = kitchen();
  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  const auto frames = sequence(scene, 2);
  const FrameReport r = m.process(frames[0]);
  EXPECT_EQ(r.created, static_cast<int>(m.node_count()));
  const MapperDelta d = m.take_delta();
  EXPECT_EQ(d.nodes.size(), m.node_count());
  EXPECT_EQ(d.observations.size(), static_cast<std::size_t>(r.lifted));
  EXPECT_EQ(d.children.size(), 5u);  // two drawers, two handles and the cap got evidence
  EXPECT_TRUE(m.take_delta().nodes.empty());
  const FrameReport r2 = m.process(frames[1]);
  EXPECT_EQ(r2.created, 0);
  EXPECT_EQ(r2.matched, r2.lifted);
}

TEST(Mapper, RejectsDepthOfTheWrongSize) {
  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  Frame f;
  f.index = 3;
  f.frame_id = "x";
  f.depth = DepthImage(10, 10, 1.0f);
  try {
    m.process(f);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "frame 3 (x): depth is 10x10, the intrinsics say 160x120");
  }
}

TEST(Mapper, TokenLabelSimilarity) {
  EXPECT_DOUBLE_EQ(token_label_similarity("Handle", "handle"), 1.0);
  EXPECT_DOUBLE_EQ(token_label_similarity("drawer handle", "handle"), 0.5);
  EXPECT_DOUBLE_EQ(token_label_similarity("knob", "handle"), 0.0);
}

}  // namespace
}  // namespace fsg

namespace fsg {
namespace {

// Keeps the image columns [from, to) of every detection (as if the image
// border cut the view there), dropping detections left empty.
void keep_columns(Frame& f, int from, int to) {
  std::vector<Detection> kept;
  for (Detection d : f.detections) {
    int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
    for (int y = d.mask.y0; y < d.mask.y0 + d.mask.height; ++y)
      for (int x = d.mask.x0; x < d.mask.x0 + d.mask.width; ++x) {
        const std::size_t k = static_cast<std::size_t>(y - d.mask.y0) * d.mask.width + (x - d.mask.x0);
        if (!d.mask.bits[k]) continue;
        if (x < from || x >= to) d.mask.bits[k] = 0;
        else x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    if (x1 < 0) continue;
    d.box = Eigen::Vector4d(x0, y0, x1 + 1, y1 + 1);
    kept.push_back(std::move(d));
  }
  f.detections = std::move(kept);
}

int alive_with_label(const Mapper& m, const std::string& label) {
  int n = 0;
  for (NodeId id = 1; id <= static_cast<NodeId>(m.id_count()); ++id)
    n += m.node(id)->alive() && m.node(id)->label == label;
  return n;
}

TEST(Mapper, FragmentsOfALargeObjectSeenPiecewiseBecomeOneNode) {
  // Frames 0-3 see the left part of the view, frames 4-7 the right part: the
  // cabinet is never wholly in view and its two pieces share no frame and
  // few points; the drawers took each piece as their parent in some frame.
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  for (std::size_t t = 0; t < frames.size(); ++t) keep_columns(frames[t], t < 4 ? 0 : 70, t < 4 ? 90 : 160);
  EngineConfig on;
  on.reconcile.fragments = true;
  Mapper split(EngineConfig{}, InteractabilityMap::default_map(), camera());  // the default: off
  for (const Frame& f : frames) split.process(f);
  split.reconcile_all();
  EXPECT_EQ(alive_with_label(split, "cabinet"), 2);
  Mapper m(on, InteractabilityMap::default_map(), camera());
  for (const Frame& f : frames) m.process(f);
  m.reconcile_all();
  EXPECT_EQ(alive_with_label(m, "cabinet"), 1);
  // Too far apart (a gap beyond 0.15 of the diagonal): two things.
  std::vector<Frame> apart = sequence(scene, 8);
  for (std::size_t t = 0; t < apart.size(); ++t) keep_columns(apart[t], t < 4 ? 0 : 95, t < 4 ? 65 : 160);
  Mapper far(on, InteractabilityMap::default_map(), camera());
  for (const Frame& f : apart) far.process(f);
  far.reconcile_all();
  EXPECT_EQ(alive_with_label(far, "cabinet"), 2);
}

// Grows a detection's mask by r pixels on every side (within the image), as a
// segmenter's mask bleeds onto what lies behind the thing; the box grows too.
void bleed(Detection& d, int r, int width, int height) {
  const Mask& m = d.mask;
  Mask g;
  g.x0 = std::max(0, m.x0 - r);
  g.y0 = std::max(0, m.y0 - r);
  g.width = std::min(width, m.x0 + m.width + r) - g.x0;
  g.height = std::min(height, m.y0 + m.height + r) - g.y0;
  g.bits.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int y = g.y0; y < g.y0 + g.height; ++y)
    for (int x = g.x0; x < g.x0 + g.width; ++x)
      for (int dy = -r; dy <= r && !g.bits[static_cast<std::size_t>(y - g.y0) * g.width + (x - g.x0)]; ++dy)
        for (int dx = -r; dx <= r; ++dx)
          if (m.contains(x + dx, y + dy)) {
            g.bits[static_cast<std::size_t>(y - g.y0) * g.width + (x - g.x0)] = 1;
            break;
          }
  d.mask = std::move(g);
  d.box = Eigen::Vector4d(d.mask.x0, d.mask.y0, d.mask.x0 + d.mask.width - 1, d.mask.y0 + d.mask.height - 1);
}

TEST(Mapper, AUnitWhoseMaskBledIsNotExpectedAtItsBledSize) {
  // The top handle (d3) is detected in frames 0-2 and missed in 3-6, though
  // every frame shows it. In frame 0 its mask bled 6 px onto the drawer behind
  // it (3 cm behind: one depth layer), so its cloud covers the drawer around
  // it. Projected, that cloud is several times the handle's masks: each miss
  // then says the detector failed on a large thing. With
  // existence.area_from_detections a miss expects the median of the handle's
  // own masks (scaled by depth), so the misses weigh less. (Reconciliation
  // every frame: the bled frame's node and the next frame's are one from
  // frame 1 on.)
  const auto scene = kitchen();
  std::vector<Frame> frames = sequence(scene, 8);
  frames.pop_back();
  for (Detection& d : frames[0].detections)
    if (d.id == "d3") bleed(d, 6, camera().width, camera().height);
  for (std::size_t t = 3; t < frames.size(); ++t) {
    auto& ds = frames[t].detections;
    ds.erase(std::remove_if(ds.begin(), ds.end(), [](const Detection& d) { return d.id == "d3"; }), ds.end());
  }
  EngineConfig c;
  c.calibration = CalibrationConfig{};  // the model's own P(exists)
  c.reconcile.every_frames = 1;
  std::map<bool, const MapNode*> handle;
  std::map<bool, std::unique_ptr<Mapper>> mappers;
  for (const bool rule : {true, false}) {
    c.existence.area_from_detections = rule;
    mappers[rule] = std::make_unique<Mapper>(c, InteractabilityMap::default_map(), camera());
    for (const Frame& f : frames) mappers[rule]->process(f);
    EXPECT_EQ(alive_with_label(*mappers[rule], "handle"), 2);  // one node per handle
    const std::vector<NodeId> ids = match_gt(*mappers[rule], scene);
    ASSERT_NE(ids[3], kNoNode);
    handle[rule] = mappers[rule]->node(ids[3]);
    EXPECT_EQ(handle[rule]->frames, (std::vector<FrameIndex>{0, 1, 2}));
    EXPECT_EQ(handle[rule]->mask_sizes.size(), 3u);
  }
  // The bled mask (frame 0) is 9.5 times the other two at the same scale:
  // mask area x depth^2 828.4 against 87.5 px m^2.
  const std::map<FrameIndex, double>& sizes = handle[true]->mask_sizes;
  EXPECT_NEAR(sizes.at(0), 828.41, 0.01);
  EXPECT_NEAR(sizes.at(1), 87.48, 0.01);
  EXPECT_NEAR(sizes.at(2), 87.48, 0.01);
  // Detected frames are the same either way; each miss (frames 3-6) expects
  // the masks' median, 87.5 / z^2 px, instead of the bled cloud's projection:
  // p_miss 0.142 instead of 0.084.
  for (FrameIndex t = 0; t < 3; ++t) EXPECT_EQ(handle[true]->existence.at(t), handle[false]->existence.at(t));
  for (FrameIndex t = 3; t < 7; ++t) {
    EXPECT_NEAR(handle[true]->existence.at(t), -1.9045, 0.001) << "frame " << t;
    EXPECT_NEAR(handle[false]->existence.at(t), -2.4245, 0.001) << "frame " << t;
  }
  // Three detections and four misses: kept (P 0.86) with the rule, tentative
  // (P 0.44) without it.
  EXPECT_NEAR(handle[true]->existence_sum, 4.0397, 0.001);
  EXPECT_NEAR(handle[false]->existence_sum, 1.9595, 0.001);
  EXPECT_FALSE(mappers[true]->tentative(handle[true]->id));
  EXPECT_TRUE(mappers[false]->tentative(handle[false]->id));
  EXPECT_NEAR(mappers[true]->existence(handle[true]->id), 0.863, 0.001);
  EXPECT_NEAR(mappers[false]->existence(handle[false]->id), 0.441, 0.001);
}

TEST(Mapper, AMaskCutByTheImageBorderIsNoMeasureOfTheThingsSize) {
  // existence.area_from_detections keeps a node's mask sizes only from
  // detections clear of the image border: a cut mask shows part of the thing.
  const auto scene = kitchen();
  Mapper m(EngineConfig{}, InteractabilityMap::default_map(), camera());
  for (int t = 0; t < 8; ++t)  // close up (0.7 m): the cabinet runs off the image
    m.process(test::render(scene, camera(), test::camera_looking_along_y(Eigen::Vector3d(0.2 + 0.1 * t, -0.7, 0.45)), t));
  const EngineConfig c;
  std::size_t cut = 0, clear = 0;
  for (NodeId id = 1; id <= static_cast<NodeId>(m.id_count()); ++id) {
    const MapNode& v = *m.node(id);
    std::set<FrameIndex> expected;
    for (const auto& [f, box] : v.frame_boxes) {
      if (touches_border(box, camera(), c.association.border_margin)) ++cut;
      else expected.insert(f);
    }
    std::set<FrameIndex> got;
    for (const auto& [f, a] : v.mask_sizes) {
      got.insert(f);
      EXPECT_GT(a, 0.0) << v.label << " frame " << f;
    }
    EXPECT_EQ(got, expected) << v.label;
    clear += expected.size();
  }
  // The sequence has both kinds.
  EXPECT_EQ(cut, 32u);
  EXPECT_EQ(clear, 18u);
}

}  // namespace
}  // namespace fsg
