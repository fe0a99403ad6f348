// `fsg synth project`: annotations projected into real depth (and a hand-made case).
#include "ingest/sequence/sequence_reader.h"
#include "ingest/sim/detector_sim.h"
#include "ingest/sim/project.h"
#include "storage/interchange/graph_json.h"
#include "storage/scene_frame.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>

namespace fsg::test {
namespace {

using sim::AnnotatedBox;
using sim::Annotations;

TEST(Project, DepthTestGivesTheVisiblePartToTheSmallestBox) {
  // A wall 2 m in front of the camera; a big box around part of it and a small one inside.
  const CameraIntrinsics k{20, 10, 10, 10, 9.5, 4.5};
  DepthImage depth(20, 10, 2.0f);
  depth.at(3, 3) = 0.0f;  // no reading: no owner
  Annotations a;
  AnnotatedBox big;
  big.id = "door";
  big.box.center = Eigen::Vector3d(0, 0, 2);
  big.box.half_extents = Eigen::Vector3d(0.5, 0.3, 0.05);
  AnnotatedBox small = big;
  small.id = "handle";
  small.box.half_extents = Eigen::Vector3d(0.1, 0.1, 0.05);
  AnnotatedBox hidden = big;  // behind the wall: never visible
  hidden.id = "hidden";
  hidden.box.center = Eigen::Vector3d(0, 0, 2.5);
  a.boxes = {big, small, hidden};
  const auto ids = sim::project_instances(a, depth, k, Eigen::Matrix4d::Identity(), 0.0);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) {
      // x_world = (x - 9.5) / 10 * 2
      const double wx = (x - 9.5) / 5.0, wy = (y - 4.5) / 5.0;
      int expect = -1;
      if (std::abs(wx) <= 0.5 && std::abs(wy) <= 0.3) expect = 0;
      if (std::abs(wx) <= 0.1 && std::abs(wy) <= 0.1) expect = 1;
      if (x == 3 && y == 3) expect = -1;
      EXPECT_EQ(ids.at(x, y), expect) << x << "," << y;
    }
}

// The door's detected box in frame i+1 agrees with its frame-i mask carried
// over by depth and the two poses.
TEST(Project, RedKitchenDoorBoxIsStableBetweenNeighbouringFrames) {
  FSG_REQUIRE_SHARED(dir, "redkitchen");
  const Annotations ann = sim::read_annotations(source_path("examples/redkitchen-annotations.json"));
  const int door = ann.index_of("door-1c");
  ASSERT_GE(door, 0);
  std::vector<sim::InstanceInfo> infos;
  for (const auto& b : ann.boxes) infos.push_back({b.label, b.role, b.parent.empty() ? -1 : ann.index_of(b.parent), b.kind});
  ReadOptions o;
  o.read_rgb = false;
  const auto reader = SequenceReader::open(dir, o);
  const CameraIntrinsics k = reader->info().intrinsics;
  int compared = 0;
  for (std::size_t i : {58u, 59u, 60u, 61u}) {
    const Frame a = reader->read_frame(i), b = reader->read_frame(i + 1);
    auto door_detection = [&](const Frame& f) -> std::optional<Detection> {
      const auto ids = sim::project_instances(ann, f.depth, k, f.camera_to_world, 0.008);
      const auto d = sim::simulate_detections({&ids, &f.depth, &infos, f.camera_to_world}, sim::DetectorSettings::clean(), 1);
      for (std::size_t n = 0; n < d.detections.size(); ++n)
        if (d.source[n] == door) return d.detections[n];
      return std::nullopt;
    };
    const auto da = door_detection(a), db = door_detection(b);
    ASSERT_TRUE(da && db) << "door-1c should be seen in frames " << i << " and " << i + 1;
    // Carry frame a's door pixels into frame b.
    const Eigen::Matrix4d a_to_b = b.camera_to_world.inverse() * a.camera_to_world;
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (int y = da->mask.y0; y < da->mask.y0 + da->mask.height; ++y)
      for (int x = da->mask.x0; x < da->mask.x0 + da->mask.width; ++x) {
        if (!da->mask.contains(x, y)) continue;
        const double z = a.depth.at(x, y);
        const Eigen::Vector4d p = a_to_b * Eigen::Vector4d((x - k.cx) / k.fx * z, (y - k.cy) / k.fy * z, z, 1);
        const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
        x0 = std::min(x0, u), y0 = std::min(y0, v), x1 = std::max(x1, u + 1), y1 = std::max(y1, v + 1);
      }
    // Clip to the image, as the detection is.
    x0 = std::max(x0, 0.0), y0 = std::max(y0, 0.0), x1 = std::min(x1, double(k.width)), y1 = std::min(y1, double(k.height));
    const Eigen::Vector4d predicted(x0, y0, x1, y1);
    // Left, top and right edges are the door's own; the bottom one is where a
    // chair in front cuts it, which moves with the viewpoint (not a pose check).
    for (int s = 0; s < 3; ++s) EXPECT_NEAR(db->box[s], predicted[s], 4.0) << "frame " << i << " side " << s;
    ++compared;
  }
  EXPECT_EQ(compared, 4);
}

TEST(Project, WritesAValidSequenceWithGroundTruth) {
  FSG_REQUIRE_SHARED(dir, "redkitchen");
  TempDir tmp;
  const auto r = run_fsg("synth project '" + dir + "' --annotations '" + source_path("examples/redkitchen-annotations.json") +
                         "' --out '" + tmp.path("rk") + "' --every 20 --overlay '" + tmp.path("o.png") +
                         "' --overlay-frame frame-000600");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "projected 24 annotated boxes into 5 frames: " + r.out.substr(r.out.find(": ") + 2));
  // Progress on stderr as `fsg ingest` shows it: not a terminal here, so a line per tenth of the run (5 frames: each).
  const std::regex progress("(frames [1-5]/5  detections [0-9]+  [0-9.]+ fps  eta ([0-9]+s|--)\n){5}");
  EXPECT_TRUE(std::regex_match(r.err, progress)) << r.err;
  EXPECT_EQ(r.err.find("frames 5/5  detections "), r.err.rfind("frames ")) << r.err;
  const auto quiet = run_fsg("synth project '" + dir + "' --annotations '" + source_path("examples/redkitchen-annotations.json") +
                             "' --out '" + tmp.path("rk2") + "' --every 50 --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(run_fsg("validate '" + tmp.path("rk") + "'").exit_code, 0);
  // The ground truth is in the gravity-aligned scene frame ingest will use:
  // up +z, the rotation recorded, the annotated cup's centre rotated with it.
  const SceneGraph gt = read_graph_json_file(tmp.path("rk/gt.json")).at(0);
  const auto up = nlohmann::json::parse(read_text(tmp.path("rk/manifest.json")))["up"];
  const Eigen::Quaterniond q = gravity_alignment({up[0].get<double>(), up[1].get<double>(), up[2].get<double>()});
  EXPECT_EQ(gt.scene.up, Eigen::Vector3d::UnitZ());
  EXPECT_LT((gt.scene.world_to_scene.coeffs() - q.coeffs()).norm(), 1e-12);
  const sim::Annotations ann = sim::read_annotations(source_path("examples/redkitchen-annotations.json"));
  const Node* cup = nullptr;
  for (const Node& n : gt.nodes)
    if (n.external_id == "cup") cup = &n;
  ASSERT_TRUE(cup);
  EXPECT_LT((cup->centroid - q * ann.boxes[static_cast<std::size_t>(ann.index_of("cup"))].box.center).norm(), 1e-9);
  EXPECT_FALSE(read_text(tmp.path("o.png")).empty());
  EXPECT_EQ(run_fsg("import '" + tmp.path("db") + "' '" + tmp.path("rk/gt.json") + "'").exit_code, 0);
}

}  // namespace
}  // namespace fsg::test
