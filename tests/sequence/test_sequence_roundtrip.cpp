// SequenceWriter -> SequenceReader round trip of the fsg-sequence layout.
#include "ingest/sequence/image_decode.h"
#include "ingest/sequence/image_io.h"
#include "ingest/sequence/sequence_reader.h"
#include "ingest/sequence/sequence_writer.h"
#include "tests/sequence/sequence_fixture.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace fsg::test {
namespace {

TEST(SequenceRoundTrip, ReadsBackWhatTheWriterWrote) {
  TempDir tmp;
  write_tiny_sequence(tmp.path("seq"));
  const auto reader = SequenceReader::open(tmp.path("seq"));
  const SequenceInfo& info = reader->info();
  EXPECT_EQ(info.format, "fsg-sequence");
  EXPECT_EQ(info.format_version, 1);
  EXPECT_EQ(info.name, "tiny");
  EXPECT_EQ(info.intrinsics, tiny_info().intrinsics);
  EXPECT_EQ(info.depth_scale, 1000.0);
  EXPECT_EQ(info.up, Eigen::Vector3d(0, 0, 1));
  ASSERT_EQ(info.frame_count, 3u);
  EXPECT_TRUE(reader->validate().empty());
  for (int i = 0; i < 3; ++i) {
    const Frame expect = tiny_frame(i);
    const Frame got = reader->read_frame(static_cast<std::size_t>(i));
    EXPECT_EQ(got.index, i);
    EXPECT_EQ(got.frame_id, expect.frame_id);
    EXPECT_EQ(got.timestamp, expect.timestamp);
    EXPECT_EQ(got.camera_to_world, expect.camera_to_world);
    EXPECT_EQ(got.rgb, expect.rgb);
    ASSERT_EQ(got.depth.width, kW);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)  // millimetre PNG: exact to 0.5 mm
        EXPECT_NEAR(got.depth.at(x, y), expect.depth.at(x, y), 0.0005) << x << "," << y;
    EXPECT_EQ(got.depth.at(0, 2), 0.0f);
    ASSERT_EQ(got.detections.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(got.detections[k].id, expect.detections[k].id);
      EXPECT_EQ(got.detections[k].label, expect.detections[k].label);
      EXPECT_EQ(got.detections[k].role, expect.detections[k].role);
      EXPECT_EQ(got.detections[k].score, expect.detections[k].score);
      EXPECT_EQ(got.detections[k].box, expect.detections[k].box);
      EXPECT_EQ(got.detections[k].embedding, expect.detections[k].embedding);
    }
    EXPECT_EQ(got.detections[0].mask, expect.detections[0].mask);
    // The knob's box 3.5..5 x 2..3.25 covers the pixel window [3, 5) x [2, 4).
    EXPECT_EQ(got.detections[1].mask, (Mask{3, 2, 2, 2, {1, 1, 0, 1}}));
    ASSERT_EQ(got.edge_scores.size(), 1u);
    EXPECT_EQ(got.edge_scores[0].parent_id, "d0");
    EXPECT_EQ(got.edge_scores[0].child_id, "d1");
    EXPECT_EQ(got.edge_scores[0].score, 0.8);
  }
}

TEST(SequenceRoundTrip, WriterIsDeterministic) {
  TempDir tmp;
  write_tiny_sequence(tmp.path("a"));
  write_tiny_sequence(tmp.path("b"));
  for (const char* f : {"manifest.json", "rgb/f1.png", "depth/f1.png", "detections/f1.json"})
    EXPECT_TRUE(test::same_text(read_text(tmp.path(std::string("a/") + f)), read_text(tmp.path(std::string("b/") + f)))) << f;
}

// JPEG colour (what `fsg synth project` writes for a JPEG source): the
// manifest names rgb/<id>.jpg, the reader decodes it, and the file's
// estimated quality is the one it was written at.
TEST(SequenceRoundTrip, JpegColourIsWrittenAtItsQualityAndReadsBack) {
  TempDir tmp;
  {
    SequenceWriter w(tmp.path("seq"), tiny_info());
    w.set_colour_jpeg(83);
    for (int i = 0; i < 3; ++i) w.write_frame(tiny_frame(i));
    w.finish();
  }
  EXPECT_NE(read_text(tmp.path("seq/manifest.json")).find("\"rgb\": \"rgb/f1.jpg\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(tmp.path("seq/rgb/f1.png")));
  EXPECT_EQ(jpeg_quality(read_text(tmp.path("seq/rgb/f1.jpg"))), 83);
  const auto reader = SequenceReader::open(tmp.path("seq"));
  EXPECT_TRUE(reader->validate().empty());
  const Frame got = reader->read_frame(1);
  EXPECT_EQ(got.rgb.width, kW);
  EXPECT_EQ(got.rgb.height, kH);
  for (const int q : {20, 50, 75, 90, 95}) {  // below 20 and at 100 tables clamp at 255 or 1: approximate
    write_rgb_jpeg(tmp.path("q.jpg"), tiny_frame(0).rgb, q);
    EXPECT_EQ(jpeg_quality(read_text(tmp.path("q.jpg"))), q) << q;
  }
  EXPECT_EQ(jpeg_quality("not a jpeg"), 0);
  SequenceWriter w(tmp.path("bad"), tiny_info());
  EXPECT_THROW(w.set_colour_jpeg(0), std::runtime_error);
}

TEST(SequenceRoundTrip, AcceptsCompressedCountsAndPngMasks) {
  TempDir tmp;
  write_tiny_sequence(tmp.path("seq"));
  auto det = read_json(tmp.path("seq/detections/f0.json"));
  // Knob mask as COCO's compressed string; the drawer's as a PNG file.
  // Knob pixels (3,2) (4,2) (4,3), column-major over 8x6: indices 20, 26, 27,
  // so counts 20 1 5 2 20; compressed (differences from the 4th on): "d0151?".
  det["detections"][1]["mask"] = {{"size", {kH, kW}}, {"counts", "d0151?"}};
  Image<std::uint8_t> png(kW, kH, 0);
  for (int y = 2; y < 5; ++y)
    for (int x = 2; x < 6; ++x) png.at(x, y) = 255;
  write_u8_png(tmp.path("seq/drawer-mask.png"), png);
  det["detections"][0]["mask"] = {{"png", "drawer-mask.png"}};
  write_json(tmp.path("seq/detections/f0.json"), det);
  auto reader = SequenceReader::open(tmp.path("seq"));
  const Frame f = reader->read_frame(0);
  EXPECT_EQ(f.detections[1].mask, (Mask{3, 2, 2, 2, {1, 1, 0, 1}}));
  EXPECT_EQ(f.detections[0].mask.area(), 12u);
  EXPECT_TRUE(f.detections[0].mask.contains(5, 4));
  EXPECT_FALSE(f.detections[0].mask.contains(1, 1));
}

TEST(SequenceRoundTrip, DepthToRawRoundsAndMarksInvalid) {
  DepthImage d(4, 1);
  d.pixels = {0.0f, 1.2344f, -1.0f, 70.0f};
  const auto raw = depth_to_raw(d, 1000.0);
  EXPECT_EQ(raw.pixels, (std::vector<std::uint16_t>{0, 1234, 0, 0}));
}

// Depth is written with every row filtered against the row above (PNG
// filter type 2, Up), which libpng reads back about twice as fast as the
// adaptive choice (mostly Paeth) on real depth (image_encode.cpp); the pixels
// come back exactly, noise and holes included.
TEST(SequenceRoundTrip, DepthPngRowsAreUpFilteredAndKeepEveryPixel) {
  TempDir tmp;
  Image<std::uint16_t> depth(64, 48);
  std::uint32_t seed = 3;
  for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
    seed = seed * 1664525u + 1013904223u;
    const auto x = static_cast<std::uint16_t>(800 + (i % 64) * 9 + (i / 64) * 4 + (seed >> 28));  // a slanted, noisy wall
    depth.pixels[i] = (seed >> 8) % 17 == 0 ? 0 : x;                                               // with holes
  }
  write_u16_png(tmp.path("d.png"), depth);
  EXPECT_EQ(read_u16_file(tmp.path("d.png")).pixels, depth.pixels);
  std::ifstream in(tmp.path("d.png"), std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string idat;  // the IDAT chunks' bytes, joined
  for (std::size_t at = 8; at + 12 <= file.size();) {
    const auto byte = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(file[at + k])); };
    const std::uint32_t n = byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
    if (file.compare(at + 4, 4, "IDAT") == 0) idat += file.substr(at + 8, n);
    at += 12 + n;
  }
  const std::size_t row = 1 + 64 * 2;  // the filter byte, then 64 big-endian samples
  std::string raw(row * 48, '\0');
  uLongf raw_size = static_cast<uLongf>(raw.size());
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(&raw[0]), &raw_size, reinterpret_cast<const Bytef*>(idat.data()),
                       static_cast<uLong>(idat.size())),
            Z_OK);
  ASSERT_EQ(raw_size, row * 48);
  for (std::size_t y = 0; y < 48; ++y) EXPECT_EQ(raw[y * row], 2) << "row " << y;
}

// The PNG writers (libpng, image_encode.cpp) give back exactly the pixels
// written, 16-bit extremes included; a file that is neither PNG nor JPEG
// (here a BMP header) is refused; a write that cannot happen names the path.
TEST(SequenceRoundTrip, PngWritersKeepEveryPixelAndOtherFormatsAreRefused) {
  TempDir tmp;
  Image<std::uint16_t> depth(3, 2);
  depth.pixels = {0, 1, 255, 256, 65534, 65535};
  write_u16_png(tmp.path("d.png"), depth);
  EXPECT_EQ(read_u16_file(tmp.path("d.png")).pixels, depth.pixels);
  Image<std::uint8_t> mask(2, 2);
  mask.pixels = {0, 255, 7, 128};
  write_u8_png(tmp.path("m.png"), mask);
  EXPECT_EQ(read_u8_file(tmp.path("m.png")).pixels, mask.pixels);
  RgbImage rgb(2, 1);
  rgb.pixels = {Rgb{1, 2, 3}, Rgb{250, 0, 7}};
  write_rgb_png(tmp.path("c.png"), rgb);
  const RgbImage back = read_rgb_file(tmp.path("c.png"));
  ASSERT_EQ(back.pixels.size(), 2u);
  EXPECT_EQ(back.at(0, 0), (Rgb{1, 2, 3}));
  EXPECT_EQ(back.at(1, 0), (Rgb{250, 0, 7}));
  try {
    decode_rgb(std::string("BM\x3e\0\0\0\0\0\0\0\x36\0\0\0", 14));
    ADD_FAILURE() << "a BMP was decoded";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot be read as an image");
  }
  try {
    write_u16_png(tmp.path("no/such/dir/d.png"), depth);
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + tmp.path("no/such/dir/d.png") + "': No such file or directory");
  }
  EXPECT_THROW(write_u8_png(tmp.path("empty.png"), Image<std::uint8_t>(0, 0)), std::runtime_error);
}

}  // namespace
}  // namespace fsg::test
