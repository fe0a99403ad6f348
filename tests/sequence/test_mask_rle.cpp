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

}  // namespace
}  // namespace fsg
