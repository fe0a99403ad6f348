#include "tests/ingest/box_sequence.h"

#include "ingest/sequence/sequence_writer.h"

namespace fsg::test {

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
                        const CameraIntrinsics& K, int frames, const std::function<void(Frame&)>& edit) {
  SequenceInfo info;
  info.name = name;
  info.intrinsics = K;
  info.depth_scale = 1000.0;
  SequenceWriter w(folder, info);
  for (Frame& f : box_frames(scene, K, frames)) {
    // Depth goes through 16-bit millimetres; keep the engine's input identical
    // on both sides of the writer by rounding here already.
    for (float& d : f.depth.pixels) d = d > 0 ? static_cast<float>(std::round(d * 1000.0) / 1000.0) : 0.0f;
    if (edit) edit(f);
    w.write_frame(f);
  }
  w.finish();
}

}  // namespace fsg::test
