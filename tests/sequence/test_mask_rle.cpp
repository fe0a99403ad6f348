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
