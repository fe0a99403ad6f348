#include "tests/ingest/box_sequence.h"

#include "ingest/sequence/sequence_writer.h"

namespace fsg::test {

namespace {
Box3 bx(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Box3::from_min_max({x0, y0, z0}, {x1, y1, z1});
}
}  // namespace

std::vector<SceneBox> small_kitchen() {
  return {
      {"cabinet", Role::Object, -1, bx(0, 0, 0, 0.8, 0.5, 0.8), {150, 40, 40}},
      {"drawer", Role::Carrier, 0, bx(0.05, -0.02, 0.45, 0.75, 0, 0.75), {200, 180, 150}},
      {"drawer", Role::Carrier, 0, bx(0.05, -0.02, 0.05, 0.75, 0, 0.35), {200, 180, 150}},
      {"handle", Role::Unit, 1, bx(0.3, -0.05, 0.58, 0.5, -0.02, 0.62), {30, 30, 200}},
      {"handle", Role::Unit, 2, bx(0.3, -0.05, 0.18, 0.5, -0.02, 0.22), {30, 30, 200}},
      {"bottle", Role::Object, -1, bx(1.0, -0.1, 0, 1.1, 0, 0.25), {40, 160, 40}},
      {"cap", Role::Unit, 5, bx(1.02, -0.12, 0.25, 1.08, -0.02, 0.29), {220, 220, 40}},
  };
}

CameraIntrinsics box_camera(int width, int height) {
  CameraIntrinsics K;
  K.width = width;
  K.height = height;
  K.fx = K.fy = 0.6875 * width;
  K.cx = 0.5 * width;
  K.cy = 0.5 * height;
  return K;
}

std::vector<Frame> box_frames(const std::vector<SceneBox>& scene, const CameraIntrinsics& K, int frames) {
  std::vector<Frame> out;
  for (int t = 0; t < frames; ++t) {
    // A sweep back and forth along x.
    const int period = 16;
    const int k = t % period;
    const double s = (k < period / 2 ? k : period - k) / double(period / 2);
    const Eigen::Vector3d pos(0.2 + 0.6 * s, -1.4, 0.45);
    Frame f = render(scene, K, camera_looking_along_y(pos), t);
    f.timestamp = 0.1 * t;
    out.push_back(std::move(f));
  }
  return out;
}

void write_box_sequence(const std::string& folder, const std::string& name, const std::vector<SceneBox>& scene,
                        const CameraIntrinsics& K, int frames) {
  SequenceInfo info;
  info.name = name;
  info.intrinsics = K;
  info.depth_scale = 1000.0;
  SequenceWriter w(folder, info);
  for (Frame& f : box_frames(scene, K, frames)) {
    // Depth goes through 16-bit millimetres; keep the engine's input identical
    // on both sides of the writer by rounding here already.
    for (float& d : f.depth.pixels) d = d > 0 ? static_cast<float>(std::round(d * 1000.0) / 1000.0) : 0.0f;
    w.write_frame(f);
  }
  w.finish();
}

}  // namespace fsg::test
