// COCO RLE: hand-computed runs, the compressed string form, round trips.
#include "ingest/sequence/mask_rle.h"

#include <gtest/gtest.h>

namespace fsg {
namespace {

TEST(MaskRle, EncodesColumnMajorStartingWithZeros) {
  // 3 wide, 2 high; set pixels (1,0), (1,1), (2,1). Column-major order:
  // (0,0) (0,1) | (1,0) (1,1) | (2,0) (2,1)  ->  0 0 1 1 0 1
  Mask m{1, 0, 2, 2, {1, 0, 1, 1}};
  const CocoRle rle = encode_rle(m, 3, 2);
  EXPECT_EQ(rle.height, 2);
  EXPECT_EQ(rle.width, 3);
  EXPECT_EQ(rle.counts, (std::vector<std::uint32_t>{2, 2, 1, 1}));
  const Mask back = decode_rle(rle, 1, 0, 2, 2);
  EXPECT_EQ(back, m);
  EXPECT_EQ(rle_pixels_outside(rle, 1, 0, 2, 1), 2u);  // (1,1) and (2,1) are below a 1-row window
}

// decode_rle and rle_pixels_outside walk the runs column piece by column
// piece; here against the pixel-by-pixel reading of the counts, on random
// masks and windows (runs across several columns, windows partly outside the
// image, empty windows).
TEST(MaskRle, DecodeAndPixelsOutsideEqualThePixelByPixelDefinition) {
  std::uint32_t seed = 9;
  const auto next = [&seed](int m) {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<int>((seed >> 8) % static_cast<std::uint32_t>(m));
  };
  int outside_seen = 0;
  for (int t = 0; t < 400; ++t) {
    CocoRle rle{1 + next(20), 1 + next(20), {}};
    const std::uint32_t total = static_cast<std::uint32_t>(rle.width * rle.height);
    for (std::uint32_t left = total; left > 0;) {
      const std::uint32_t run = std::min<std::uint32_t>(left, static_cast<std::uint32_t>(next(3 * rle.height)));
      rle.counts.push_back(run);
      left -= run;
    }
    std::vector<std::uint8_t> full(total, 0);  // column-major, as the counts
    std::uint32_t pos = 0;
    for (std::size_t i = 0; i < rle.counts.size(); ++i, pos += rle.counts[i - 1])
      for (std::uint32_t p = pos; p < pos + rle.counts[i]; ++p) full[p] = i % 2;
    const int x0 = next(rle.width + 4) - 2, y0 = next(rle.height + 4) - 2, w = next(rle.width + 2), h = next(rle.height + 2);
    const Mask m = decode_rle(rle, x0, y0, w, h);
    std::size_t outside = 0;
    for (int x = 0; x < rle.width; ++x)
      for (int y = 0; y < rle.height; ++y) {
        const bool set = full[static_cast<std::size_t>(x) * rle.height + y] != 0;
        const bool in_window = x >= x0 && y >= y0 && x < x0 + w && y < y0 + h;
        outside += set && !in_window;
        ASSERT_EQ(m.contains(x, y), set && in_window) << "trial " << t << " at " << x << ", " << y;
      }
    EXPECT_EQ(m.x0, std::max(0, x0));
    EXPECT_EQ(m.width, std::max(0, std::min(x0 + w, rle.width) - m.x0));
    ASSERT_EQ(rle_pixels_outside(rle, x0, y0, w, h), outside) << "trial " << t;
    outside_seen += outside > 0;
  }
  EXPECT_GT(outside_seen, 100);
}

TEST(MaskRle, MaskStartingWithSetPixelHasZeroFirstRun) {
  Mask m{0, 0, 2, 1, {1, 1}};
  EXPECT_EQ(encode_rle(m, 2, 1).counts, (std::vector<std::uint32_t>{0, 2}));
}

TEST(MaskRle, CompressedStringMatchesHandComputedCocoEncoding) {
  // 10 -> ':'; 40 -> 'X','1'; 1 -> '1'; 4th count stored as 2 - 40 = -38 -> 'j','N'.
  const std::vector<std::uint32_t> counts{10, 40, 1, 2};
  EXPECT_EQ(compress_counts(counts), ":X11jN");
  EXPECT_EQ(decompress_counts(":X11jN"), counts);
  EXPECT_EQ(compress_counts({3, 2, 5, 4}), "3252");
}

TEST(MaskRle, CompressedRoundTripOnLargeRuns) {
  const std::vector<std::uint32_t> counts{0, 307200, 5, 99999, 1, 123456};
  EXPECT_EQ(decompress_counts(compress_counts(counts)), counts);
}

TEST(MaskRle, RejectsCountsThatDoNotCoverTheImage) {
  CocoRle rle{2, 3, {2, 2}};
  EXPECT_THROW(decode_rle(rle, 0, 0, 3, 2), std::invalid_argument);
  EXPECT_THROW(decompress_counts("X"), std::invalid_argument);  // ends inside a number
}

// Found by fuzz_detections: a run of continuation characters shifted past 64
// bits (undefined behaviour, reported by the sanitized suite) before the
// length check. Seven characters are the most a 32-bit run's difference needs.
TEST(MaskRle, CompressedNumbersLongerThanSevenCharactersAreRefused) {
  // 'd' = 52: 5 bits 10100 with the continuation bit; '0' = 0: the end.
  EXPECT_EQ(decompress_counts("dddddd0"), (std::vector<std::uint32_t>{20u + (20u << 5) + (20u << 10) + (20u << 15) +
                                                                       (20u << 20) + (20u << 25)}));
  try {
    decompress_counts("lo0" + std::string(80, 'd') + "3]");
    FAIL() << "accepted a 83-character number";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "compressed RLE number too long at 10");
  }
  // 'A' = 17: the value 1 with the sign bit, so -31: a negative run.
  try {
    decompress_counts("A");
    FAIL() << "accepted a negative run";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "compressed RLE decodes to a negative run");
  }
}

}  // namespace
}  // namespace fsg
