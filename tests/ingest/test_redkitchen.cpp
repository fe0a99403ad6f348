// Ingest on the real 7-Scenes RedKitchen frames with detections projected from
// 3D box annotations (`fsg synth project`, examples/redkitchen-annotations.json:
// the seven doors of the two runs of base cabinets, each with its bar handle,
// the table, a mug and a cup): `handle <- door <- cabinet` answers each
// annotated handle exactly once, under its own door, and nothing else; and in
// the gravity-aligned scene frame `cup on table` / `mug on table` answer the
// cup and the mug standing on the table, one row each, and `table` the one
// table (the world of this sequence is tilted: its up is about 115 degrees
// from +z).
#include "tests/test_support.h"
#include "storage/interchange/graph_json.h"
#include "storage/scene_frame.h"
#include "storage/store.h"

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <tuple>

namespace fsg {
namespace {

struct Annotated {
  std::string id, label, parent;
  Eigen::Vector3d center{Eigen::Vector3d::Zero()};  // the sequence's world frame
  Eigen::Vector3d half{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d axes{Eigen::Matrix3d::Identity()};  // columns: the box axes in the world frame
};

std::vector<Annotated> read_annotations(const std::string& path) {
  const auto j = nlohmann::json::parse(test::read_text(path));
  std::vector<Annotated> out;
  for (const auto& b : j.at("boxes")) {
    Annotated a;
    a.id = b.at("id").get<std::string>();
    a.label = b.at("label").get<std::string>();
    if (b.contains("parent") && b["parent"].is_string()) a.parent = b["parent"].get<std::string>();
    for (int k = 0; k < 3; ++k) a.center[k] = b.at("center").at(k).get<double>();
    for (int k = 0; k < 3; ++k) a.half[k] = b.at("half_extents").at(k).get<double>();
    if (b.contains("axes"))
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) a.axes(k, c) = b["axes"][static_cast<std::size_t>(c)][static_cast<std::size_t>(k)].get<double>();
    out.push_back(a);
  }
  return out;
}

Eigen::Vector3d vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// The annotated box of `label` whose centre is nearest to p.
const Annotated* nearest(const std::vector<Annotated>& boxes, const std::string& label, const Eigen::Vector3d& p) {
  const Annotated* best = nullptr;
  for (const auto& b : boxes)
    if (b.label == label && (!best || (b.center - p).norm() < (best->center - p).norm())) best = &b;
  return best;
}

TEST(IngestRedKitchen, EachHandleIsAnsweredOnceUnderItsOwnDoor) {
  FSG_REQUIRE_SHARED(rk, "redkitchen");
  // The annotations are checked in and `fsg synth project` is built: a
  // missing one is a failure, never a skip (only ../shared may be absent).
  const std::string ann = test::source_path("examples/redkitchen-annotations.json");
  ASSERT_TRUE(std::filesystem::exists(ann)) << ann;
  test::TempDir dir;
  const auto proj = test::run_fsg("synth project " + rk + " --annotations " + ann + " --out " + dir.path("seq") + " --profile v1");
  ASSERT_EQ(proj.exit_code, 0) << proj.err;
  const auto r = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("seq") + " --quiet --scene rk");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // The annotations are in the sequence's world frame, the rows in the scene frame.
  auto boxes = read_annotations(ann);
  {
    Store store = Store::open(dir.path("g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
    const Scene scene = store.get_scene("rk");
    for (auto& b : boxes) b.center = scene.world_to_scene * b.center;
  }
  std::size_t handles = 0;
  for (const auto& b : boxes) handles += b.label == "handle";
  ASSERT_GE(handles, 7u);
  const auto rows = nlohmann::json::parse(
      test::fsg_out("query " + dir.path("g.fsg") + " --json 'handle <- door <- cabinet'"))["rows"];
  // One row per handle: each row lies on an annotated handle (within 6 cm of
  // its centre), no handle twice, and the door on the row's path is the
  // nearest annotated door to that handle's own door.
  EXPECT_EQ(rows.size(), handles) << rows.dump(1);
  std::map<std::string, int> answered;
  for (const auto& row : rows) {
    const Annotated* h = nearest(boxes, "handle", vec(row["centroid"]));
    ASSERT_TRUE(h);
    EXPECT_LT((h->center - vec(row["centroid"])).norm(), 0.06) << h->id << " " << row.dump();
    ++answered[h->id];
    ASSERT_EQ(row["path"].size(), 3u);
    const auto& door = row["path"][1];
    const auto d = nlohmann::json::parse(test::fsg_out("show " + dir.path("g.fsg") + " " +
                                                       std::to_string(door["id"].get<long long>()) + " --json"));
    const Annotated* own = nearest(boxes, "door", vec(d["centroid"]));
    ASSERT_TRUE(own);
    EXPECT_EQ(own->id, h->parent) << h->id << " hangs under a door nearest to " << own->id;
    EXPECT_FALSE(row["tentative"].get<bool>());
  }
  for (const auto& b : boxes) {
    if (b.label == "handle") {
      EXPECT_EQ(answered[b.id], 1) << b.id;
    }
  }
  // The scored view agrees: every annotated node is found and every
  // annotated edge holds between the matched nodes.
  const auto e = nlohmann::json::parse(test::fsg_out("eval " + dir.path("g.fsg") + " --gt " + dir.path("seq/gt.json") + " --json"));
  EXPECT_EQ(e["nodes"]["overall"]["hits"], e["nodes"]["overall"]["total"]);
  EXPECT_EQ(e["diagnostics"]["matched_triplets"]["hits"], e["diagnostics"]["matched_triplets"]["total"]);
}

// The store ids of the rows of `fsg query DB QUERY --json`.
std::vector<NodeId> row_ids(const std::string& db, const std::string& query) {
  const auto j = nlohmann::json::parse(test::fsg_out("query " + db + " '" + query + "' --json"));
  std::vector<NodeId> out;
  for (const auto& r : j.at("rows")) out.push_back(r.at("id").get<NodeId>());
  return out;
}

// Is the node's centroid (scene frame) inside the annotated box (world frame) grown by `margin`?
bool inside(const Node& n, const Annotated& b, const Scene& scene, double margin) {
  const Eigen::Vector3d world = scene.world_to_scene.conjugate() * n.centroid;
  const Eigen::Vector3d local = b.axes.transpose() * (world - b.center);
  return (local.cwiseAbs().array() <= b.half.array() + margin).all();
}

// Clean detections (`--noise clean`), so what is tested is the frame and the
// predicate, not the detector noise model.
TEST(IngestRedKitchen, CupAndMugStandOnTheTableInTheGravityAlignedFrame) {
  FSG_REQUIRE_SHARED(rk, "redkitchen");
  const std::string ann = test::source_path("examples/redkitchen-annotations.json");
  test::TempDir dir;
  const auto proj =
      test::run_fsg("synth project " + rk + " --annotations " + ann + " --out " + dir.path("seq") + " --noise clean");
  ASSERT_EQ(proj.exit_code, 0) << proj.err;
  const std::string db = dir.path("g.fsg");
  const auto r = test::run_fsg("ingest " + db + " " + dir.path("seq") + " --quiet --scene rk");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  Scene scene;
  std::vector<Node> nodes;
  {
    Store store = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
    scene = store.get_scene("rk");
    nodes = store.nodes(scene.id);
  }
  // The scene frame: up is +z, and the rotation is the rule's for this sequence's up.
  const auto manifest = nlohmann::json::parse(test::read_text(dir.path("seq/manifest.json")));
  const Eigen::Vector3d up(manifest["up"][0].get<double>(), manifest["up"][1].get<double>(),
                           manifest["up"][2].get<double>());
  EXPECT_EQ(scene.up, Eigen::Vector3d::UnitZ());
  EXPECT_LT((scene.world_to_scene.coeffs() - gravity_alignment(up).coeffs()).norm(), 1e-12);
  ASSERT_TRUE(scene.reference_view) << "the first camera pose is the reference view";

  const auto boxes = read_annotations(ann);
  auto box = [&](const std::string& id) {
    for (const auto& b : boxes)
      if (b.id == id) return b;
    ADD_FAILURE() << "no box " << id;
    return Annotated{};
  };
  auto node = [&](NodeId id) {
    for (const Node& n : nodes)
      if (n.id == id) return n;
    ADD_FAILURE() << "no node " << id;
    return Node{};
  };
  // One table, one node: a close-up of part of the table starts a second
  // node (its centroid is too far from the visible part's), and
  // reconciliation folds it into the whole (docs/method.md, "Reconciliation":
  // the smaller node is the one covering less surface, not the one with
  // fewer points).
  const auto tables = row_ids(db, "table");
  ASSERT_EQ(tables.size(), 1u) << "one annotated table";
  EXPECT_TRUE(inside(node(tables[0]), box("table"), scene, 0.02));
  std::int64_t table_frames = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir.path("seq/detections"))) {
    const auto dets = nlohmann::json::parse(test::read_text(f.path().string()))["detections"];
    table_frames += std::any_of(dets.begin(), dets.end(), [](const nlohmann::json& d) { return d["label"] == "table"; });
  }
  ASSERT_GT(table_frames, 0);
  EXPECT_EQ(node(tables[0]).observation_count, table_frames) << "every frame that detected the table, in its node";
  for (const auto& [query, want, other] : {std::tuple<std::string, std::string, std::string>{"cup on table", "cup", "mug"},
                                           {"mug on table", "mug", "cup"}}) {
    const auto ids = row_ids(db, query);
    // One row: the real object, in one node (reconciliation folds its fragments).
    ASSERT_EQ(ids.size(), 1u) << query;
    const Node n = node(ids[0]);
    EXPECT_TRUE(inside(n, box(want), scene, 0.02)) << query << ": row #" << n.id << " " << n.label << " at "
                                                    << n.centroid.transpose() << " is not the real " << want;
    EXPECT_FALSE(inside(n, box(other), scene, 0.02)) << query << ": row #" << n.id << " is the " << other;
    EXPECT_GE(n.observation_count, 30) << query << ": the answer is the object's own node, seen in most frames";
  }

  // The same scene in the sequence's tilted world frame (as ingest stored it
  // before the scene frame): world-axis boxes are bloated, and `on` finds no cup.
  {
    Store store = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
    SceneGraph world = store.read_scene_graph(scene.id, false);
    scene_to_world(world);
    world.scene.name = "rk-world";
    Store w = Store::open(dir.path("world.fsg"), OpenOptions{OpenOptions::Mode::Create});
    w.write_scene_graph(world);
  }
  EXPECT_TRUE(row_ids(dir.path("world.fsg"), "cup on table").empty());
  EXPECT_FALSE(row_ids(dir.path("world.fsg"), "cup near table").empty());
}

}  // namespace
}  // namespace fsg
