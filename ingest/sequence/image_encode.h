// PNG and JPEG encoding with libpng / libjpeg directly (image_io.cpp's
// writers): PNG at zlib level 3 with the RLE strategy (the pixels OpenCV's
// writer wrote before, in about 10% fewer bytes), baseline JPEG with libjpeg's
// defaults at an IJG quality. Linking OpenCV's image codecs instead made every
// fsg process load about 140 shared libraries (0.2 s of CPU per start;
// docs/benchmarks.md, "Process start").
// Internal to ingest/sequence.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fsg {

// Pixels to encode: rows top to bottom, `row_bytes` apart; 16-bit samples in
// host byte order.
struct RawImage {
  int width{0}, height{0};
  int channels{0};   // 1 grey or 3 RGB
  int bit_depth{0};  // 8, or 16 (PNG grey only)
  const std::uint8_t* data{nullptr};
  std::size_t row_bytes{0};
};

// The file's bytes; throws std::runtime_error with libpng's / libjpeg's reason.
std::vector<std::uint8_t> encode_png(const RawImage& img);
std::vector<std::uint8_t> encode_jpeg(const RawImage& img, int quality);  // 8-bit only

}  // namespace fsg
