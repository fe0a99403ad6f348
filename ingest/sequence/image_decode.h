// PNG and JPEG decoding from memory with libpng / libjpeg directly, so that a
// broken file is an exception with the library's reason and nothing is
// printed (OpenCV lets libpng write "libpng error: Read Error" to stderr).
// Internal to ingest/sequence (image_io.cpp is its one user; the fuzz target
// calls it too).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fsg {

// Images larger than this are refused from their header, before any pixel is
// decoded (2^25 = 33.5 M pixels: an 8K frame fits).
constexpr std::int64_t kMaxImagePixels = std::int64_t(1) << 25;

enum class ImageCodec { Png, Jpeg, Other };
ImageCodec sniff_codec(std::string_view bytes);

struct DecodedImage {
  int width{0}, height{0};
  int channels{0};   // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bit_depth{0};  // 8 or 16
  std::vector<std::uint8_t> data;  // rows top to bottom; 16-bit samples in host byte order
  std::size_t row_bytes{0};
};

// The size it must have (0: any); a mismatch is reported from the header.
struct ExpectedSize {
  int width{0}, height{0};
};

// Decodes a PNG or JPEG (the codec from its signature). Throws
// std::runtime_error with a short reason ("is not a valid PNG image (IDAT:
// invalid distance too far back)", "is 8x7, expected 8x6", ...).
DecodedImage decode_png(std::string_view bytes, ExpectedSize expect = {});
DecodedImage decode_jpeg(std::string_view bytes, ExpectedSize expect = {});
// The IJG quality (1-100) a JPEG's luminance quantisation table was scaled
// to, estimated from the header alone (as ImageMagick's `identify` does); 0
// when the bytes are not a readable baseline JPEG (exact for 20-98; the
// clamped tables of lower qualities and of 100 read a little off). `fsg synth project`
// writes colour at its source's quality.
int jpeg_quality(std::string_view bytes);

}  // namespace fsg
