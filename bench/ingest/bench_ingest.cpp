// bench_ingest: frames/s and peak memory of the ingest engine on 640x480
// frames with about 50 detections each (a rendered kitchen wall and a table
// top, tests/engine/box_scene.h), with the stage breakdown. The front end is
// excluded: detections are rendered before the clock starts.
//
// Baseline (same process): the same frames with half the detections (the
// table top removed), so the ratio shows how cost scales with detections.
#include "ingest/pipeline/ingest_session.h"
#include "tests/engine/box_scene.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace {

using namespace fsg;
using test::SceneBox;

std::vector<SceneBox> wall_and_table(bool with_table) {
  const auto bx = test::box_from;
  std::vector<SceneBox> s;
  for (int c = 0; c < 6; ++c) {
    const double x0 = 0.6 * c;
    const int cab = static_cast<int>(s.size());
    s.push_back({"cabinet", Role::Object, -1, bx(x0, 0, 0, x0 + 0.58, 0.5, 0.9), {150, 40, 40}});
    const int drawer = static_cast<int>(s.size());
    s.push_back({"drawer", Role::Carrier, cab, bx(x0 + 0.03, -0.02, 0.65, x0 + 0.55, 0, 0.87), {200, 180, 150}});
    const int door = static_cast<int>(s.size());
    s.push_back({"door", Role::Carrier, cab, bx(x0 + 0.03, -0.02, 0.03, x0 + 0.55, 0, 0.6), {190, 170, 140}});
    s.push_back({"handle", Role::Unit, drawer, bx(x0 + 0.2, -0.05, 0.74, x0 + 0.38, -0.02, 0.78), {30, 30, 200}});
    s.push_back({"handle", Role::Unit, door, bx(x0 + 0.45, -0.05, 0.35, x0 + 0.49, -0.02, 0.55), {30, 30, 200}});
  }
  if (with_table) {
    for (int b = 0; b < 18; ++b) {
      const double x0 = 0.3 + 0.18 * b;
      const int bottle = static_cast<int>(s.size());
      s.push_back({"bottle", Role::Object, -1, bx(x0, -0.9, 0.9, x0 + 0.08, -0.82, 1.15),
                   {static_cast<std::uint8_t>(40 + 11 * b), 160, 40}});
      s.push_back({"cap", Role::Unit, bottle, bx(x0 + 0.02, -0.92, 1.15, x0 + 0.06, -0.84, 1.19), {220, 220, 40}});
    }
  }
  return s;
}

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

struct Result {
  double fps{0};
  double seconds{0};
  double detections_per_frame{0};
  StageTimes stages;
  double store{0};
  std::size_t nodes{0}, edges{0};
};

// Feeds `total` frames cycling through the distinct ones (a camera sweeping
// back and forth); the copy per frame is a memcpy of about 2 MB.
Result run(const std::vector<Frame>& distinct, int total, const CameraIntrinsics& K, const std::string& db) {
  std::filesystem::remove(db);
  Store store = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  SequenceInfo info;
  info.name = "bench";
  info.intrinsics = K;
  IngestOptions o;
  o.scene_name = "bench";
  o.sequence_path = "bench";
  IngestSession session(store, info, o);
  std::size_t dets = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = 0; t < total; ++t) {
    const std::size_t k = static_cast<std::size_t>(t) % (2 * distinct.size() - 2);
    Frame f = distinct[k < distinct.size() ? k : 2 * distinct.size() - 2 - k];
    f.index = t;
    session.feed(f);
    dets += f.detections.size();
  }
  session.finish();
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.fps = double(total) / r.seconds;
  r.detections_per_frame = double(dets) / double(total);
  r.stages = session.mapper().times();
  r.store = session.times().store;
  r.nodes = session.mapper().node_count();
  if (std::getenv("FSG_BENCH_VERBOSE"))
    for (std::size_t i = 1; i <= session.mapper().id_count(); ++i) {
      const MapNode* n = session.mapper().node(static_cast<NodeId>(i));
      if (!n->alive()) continue;
      std::fprintf(stderr, "%zu %s obs %lld centroid %.2f %.2f %.2f\n", i, n->label.c_str(),
                   static_cast<long long>(n->observations), n->centroid.x(), n->centroid.y(), n->centroid.z());
    }
  r.edges = session.edge_count();
  return r;
}

std::vector<Frame> render_frames(const std::vector<SceneBox>& scene, const CameraIntrinsics& K, int distinct) {
  std::vector<Frame> frames;
  for (int t = 0; t < distinct; ++t) {
    const int k = t;
    const Eigen::Vector3d pos(1.0 + 1.6 * k / (distinct - 1), -2.6, 1.3);
    Frame f = test::render(scene, K, test::camera_looking_along_y(pos), t);
    f.index = t;
    frames.push_back(std::move(f));
  }
  return frames;
}

void print(const char* name, const Result& r) {
  const double total = r.seconds;
  std::printf("%-10s %6.1f frames/s  %5.1f detections/frame  %4zu nodes %4zu edges\n", name, r.fps,
              r.detections_per_frame, r.nodes, r.edges);
  std::printf("           stages (share of wall time): lifting %.0f%%  association+existence %.0f%%  edges %.0f%%  "
              "reconciliation %.0f%%  hierarchy %.0f%%  store %.0f%%\n",
              100 * r.stages.lifting / total, 100 * r.stages.association / total, 100 * r.stages.edges / total,
              100 * r.stages.reconciliation / total, 100 * r.stages.hierarchy / total, 100 * r.store / total);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(4, std::atoi(argv[1])) : 60;
  CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = K.fy = 525;
  K.cx = 319.5;
  K.cy = 239.5;
  const std::string db = (std::filesystem::temp_directory_path() / "fsg_bench_ingest.fsg").string();
  std::printf("bench_ingest: %d frames at 640x480 (rendering them first; the front end is not timed)\n", frames);
  const auto full_frames = render_frames(wall_and_table(true), K, 16);
  const auto half_frames = render_frames(wall_and_table(false), K, 16);
  const double rss_frames = peak_rss_mb();
  const Result half = run(half_frames, frames, K, db);
  const Result full = run(full_frames, frames, K, db);
  print("baseline", half);
  print("full", full);
  std::printf("ratio full/baseline: time per frame %.2fx for %.2fx the detections\n", half.fps / full.fps,
              full.detections_per_frame / half.detections_per_frame);
  std::printf("peak memory: %.0f MB (of which %.0f MB are the pre-rendered frames)\n", peak_rss_mb(), rss_frames);
  std::filesystem::remove(db);
  std::filesystem::remove(db + "-wal");
  std::filesystem::remove(db + "-shm");
  return 0;
}
