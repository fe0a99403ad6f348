// COCO run-length encoding of binary masks (column-major, counts start with a
// run of zeros), both the uncompressed list form and COCO's compressed string.
#pragma once

#include "engine/frame.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fsg {

// A full-image mask in COCO order: counts alternate 0-runs and 1-runs down the
// columns of an image of size height x width.
struct CocoRle {
  int height{0};
  int width{0};
  std::vector<std::uint32_t> counts;
};

// Encodes the mask over a full image of the given size (uncompressed counts).
CocoRle encode_rle(const Mask& mask, int image_width, int image_height);
// Decodes into a Mask over the window [x0, x0 + w) x [y0, y0 + h) (clipped to
// the image). Throws std::invalid_argument when the counts do not sum to h * w.
Mask decode_rle(const CocoRle& rle, int x0, int y0, int w, int h);
// The set pixels of the full-image mask that lie outside the given window.
std::size_t rle_pixels_outside(const CocoRle& rle, int x0, int y0, int w, int h);

// COCO's compressed string form (pycocotools' rleToString / rleFrString).
std::string compress_counts(const std::vector<std::uint32_t>& counts);
// Throws std::invalid_argument on a malformed string.
std::vector<std::uint32_t> decompress_counts(const std::string& s);

}  // namespace fsg
