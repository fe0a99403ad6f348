// The 7-Scenes / 3DMatch layout: a hand-made folder and the real RedKitchen frames.
#include "ingest/sequence/detections_json.h"
#include "ingest/sequence/image_io.h"
#include "ingest/sequence/sequence_reader.h"
#include "tests/sequence/sequence_fixture.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fsg::test {
namespace {

void write_tiny_seven_scenes(const std::string& dir) {
  std::filesystem::create_directories(dir);
  write_text(dir + "/camera-intrinsics.txt", "10 0 4\n0 10 3\n0 0 1\n");
  write_text(dir + "/gravity-direction.txt", "0 0 -2\n");
  for (int n : {20, 10}) {  // listed out of order on purpose
    const std::string stem = dir + "/frame-0000" + std::to_string(n);
    Image<std::uint16_t> depth(kW, kH, 1500);
    depth.at(1, 1) = 0;
    depth.at(2, 1) = 65535;  // 7-Scenes' other "no reading"
    write_u16_png(stem + ".depth.png", depth);
    write_rgb_png(stem + ".color.png", RgbImage(kW, kH, Rgb{1, 2, 3}));
    write_text(stem + ".pose.txt", "1 0 0 0.5\n0 1 0 0\n0 0 1 " + std::to_string(n / 10) + "\n0 0 0 1\n");
  }
}

TEST(SevenScenes, ReadsTheLayoutWithGravityAndHoles) {
  TempDir tmp;
  write_tiny_seven_scenes(tmp.path("s"));
  ReadOptions o;
  o.register_colour = false;
  const auto reader = SequenceReader::open(tmp.path("s"), o);
  const SequenceInfo& info = reader->info();
  EXPECT_EQ(info.format, "7scenes");
  EXPECT_EQ(info.intrinsics, (CameraIntrinsics{kW, kH, 10, 10, 4, 3}));
  EXPECT_EQ(info.up, Eigen::Vector3d(0, 0, 1));  // -gravity, normalised
  ASSERT_EQ(info.frame_count, 2u);
  EXPECT_EQ(reader->frame_id(0), "frame-000010");
  const Frame f = reader->read_frame(1);
  EXPECT_EQ(f.frame_id, "frame-000020");
  EXPECT_DOUBLE_EQ(f.timestamp, 20.0 / 30.0);
  EXPECT_EQ(f.camera_to_world(2, 3), 2.0);
  EXPECT_FLOAT_EQ(f.depth.at(0, 0), 1.5f);
  EXPECT_EQ(f.depth.at(1, 1), 0.0f);
  EXPECT_EQ(f.depth.at(2, 1), 0.0f);
  EXPECT_EQ(f.rgb.at(3, 3), (Rgb{1, 2, 3}));
  EXPECT_TRUE(f.detections.empty());
}

TEST(SevenScenes, DetectionsFromAGivenFolder) {
  TempDir tmp;
  write_tiny_seven_scenes(tmp.path("s"));
  std::filesystem::create_directories(tmp.path("dets"));
  FrameDetections d{{tiny_frame(0).detections}, {{"d0", "d1", 0.6}}};
  write_text(tmp.path("dets/frame-000020.json"), write_detections_json("frame-000020", d, kW, kH));
  ReadOptions o;
  o.detections_folder = tmp.path("dets");
  const auto reader = SequenceReader::open(tmp.path("s"), o);
  EXPECT_TRUE(reader->read_frame(0).detections.empty());  // no file for frame 10
  const Frame f = reader->read_frame(1);
  ASSERT_EQ(f.detections.size(), 2u);
  EXPECT_EQ(f.detections[1].label, "knob");
  EXPECT_EQ(f.edge_scores.at(0).score, 0.6);
}

TEST(SevenScenes, BadPoseNamesTheFile) {
  TempDir tmp;
  write_tiny_seven_scenes(tmp.path("s"));
  write_text(tmp.path("s/frame-000010.pose.txt"), "1 0 0\n0 1 0\n");
  const auto reader = SequenceReader::open(tmp.path("s"));
  const auto problems = reader->validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], tmp.path("s/frame-000010.pose.txt") + ": frame frame-000010: pose: expected 16 numbers, found 6");
}

TEST(SevenScenes, NotASequence) {
  TempDir tmp;
  try {
    SequenceReader::open(tmp.path(""));
    FAIL();
  } catch (const SequenceError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a sequence: it has neither manifest.json"), std::string::npos);
  }
}

TEST(RedKitchen, RealFramesReadAndValidate) {
  FSG_REQUIRE_SHARED(dir, "redkitchen");
  const auto reader = SequenceReader::open(dir);
  const SequenceInfo& info = reader->info();
  EXPECT_EQ(info.format, "7scenes");
  EXPECT_EQ(info.intrinsics, (CameraIntrinsics{640, 480, 585, 585, 320, 240}));
  ASSERT_EQ(info.frame_count, 100u);
  EXPECT_EQ(reader->frame_id(99), "frame-000990");
  // up = -gravity of gravity-direction.txt, normalised.
  const Eigen::Vector3d g(-8.874603550e-03, 9.044256210e-01, 4.265391830e-01);
  EXPECT_LT((info.up + g.normalized()).norm(), 1e-9);
  const Frame f = reader->read_frame(0);
  EXPECT_NEAR(f.camera_to_world(0, 0), 0.9093129, 1e-7);
  EXPECT_NEAR(f.camera_to_world(2, 3), 0.29656917, 1e-7);
  std::size_t valid = 0;
  double sum = 0;
  for (float d : f.depth.pixels)
    if (d > 0) ++valid, sum += d;
  EXPECT_GT(valid, f.depth.pixels.size() / 2);
  const double mean = sum / static_cast<double>(valid);
  EXPECT_GT(mean, 0.5);  // an indoor kitchen: metres, not millimetres
  EXPECT_LT(mean, 5.0);
  EXPECT_EQ(f.rgb.width, 640);
  ReadOptions fast;
  fast.read_rgb = false;
  EXPECT_TRUE(SequenceReader::open(dir, fast)->validate().empty());
}

}  // namespace
}  // namespace fsg::test
