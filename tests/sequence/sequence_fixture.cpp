#include "tests/sequence/sequence_fixture.h"

#include "ingest/sequence/sequence_writer.h"
#include "tests/test_support.h"

#include <fstream>

namespace fsg::test {

SequenceInfo tiny_info() {
  SequenceInfo info;
  info.name = "tiny";
  info.intrinsics = {kW, kH, 10.0, 10.0, 4.0, 3.0};
  info.depth_scale = 1000.0;
  info.up = Eigen::Vector3d(0, 0, 1);
  return info;
}

Frame tiny_frame(int i) {
  Frame f;
  f.index = i;
  f.frame_id = "f" + std::to_string(i);
  f.timestamp = 0.5 * i;
  f.camera_to_world.topRightCorner<3, 1>() = Eigen::Vector3d(0.1 * i, 0, 1);
  f.depth = DepthImage(kW, kH);
  f.rgb = RgbImage(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      f.depth.at(x, y) = x == 0 ? 0.0f : 1.0f + 0.125f * x + 0.001f * y;  // column 0: holes
      f.rgb.at(x, y) = Rgb{static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(40 * y), 7};
    }
  Detection drawer;
  drawer.id = "d0";
  drawer.label = "drawer";
  drawer.role = Role::Carrier;
  drawer.score = 0.9;
  drawer.box = Eigen::Vector4d(1, 1, 7, 5);
  drawer.mask = Mask{1, 1, 6, 4, std::vector<std::uint8_t>(24, 1)};
  drawer.mask.bits[0] = 0;  // a corner the segmenter missed
  Detection knob;
  knob.id = "d1";
  knob.label = "knob";
  knob.role = Role::Unit;
  knob.score = 0.75;
  knob.box = Eigen::Vector4d(3.5, 2, 5, 3.25);
  knob.mask = Mask{3, 2, 2, 2, {1, 1, 0, 1}};
  knob.embedding = {0.5f, -0.25f};
  f.detections = {drawer, knob};
  f.edge_scores = {{"d0", "d1", 0.8}};
  return f;
}

void write_tiny_sequence(const std::string& folder) {
  SequenceWriter w(folder, tiny_info());
  for (int i = 0; i < 3; ++i) w.write_frame(tiny_frame(i));
  w.finish();
}

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_text(path)); }
void write_json(const std::string& path, const nlohmann::json& j) { write_text(path, j.dump()); }

}  // namespace fsg::test
