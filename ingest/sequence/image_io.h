// Image files <-> engine/frame.h images: PNG and JPEG, decoded by
// image_decode.cpp and encoded by image_encode.cpp (libpng / libjpeg, errors
// captured, nothing printed); other formats are refused.
#pragma once

#include "engine/frame.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace fsg {

// What a file holds, before it is converted.
struct ImageFileInfo {
  int width{0};
  int height{0};
  int channels{0};
  int bit_depth{0};  // 8 or 16 (other depths are reported as read)
};

// The size an image must have; 0 x 0: any. A mismatch is found from the
// file's header, before its pixels are decoded.
struct ImageSize {
  int width{0};
  int height{0};
};

// Each reader throws std::runtime_error with a short reason ("is missing",
// "cannot be read as an image", "is 8-bit, expected 16-bit", "is 8x7, expected
// 8x6", ...); callers add the file, frame and field.
RgbImage read_rgb_file(const std::string& path, ImageSize expect = {}, ImageFileInfo* info = nullptr);  // 8-bit colour or grey
Image<std::uint16_t> read_u16_file(const std::string& path, ImageSize expect = {}, ImageFileInfo* info = nullptr);  // 16-bit, 1 channel
Image<std::uint8_t> read_u8_file(const std::string& path, ImageSize expect = {}, ImageFileInfo* info = nullptr);    // 8-bit, 1 channel
// The same from the bytes of a file (what the readers and the fuzz target call).
RgbImage decode_rgb(std::string_view bytes, ImageSize expect = {}, ImageFileInfo* info = nullptr);
Image<std::uint16_t> decode_u16(std::string_view bytes, ImageSize expect = {}, ImageFileInfo* info = nullptr);
Image<std::uint8_t> decode_u8(std::string_view bytes, ImageSize expect = {}, ImageFileInfo* info = nullptr);

// PNG writers (deterministic output). Throw std::runtime_error on failure.
void write_rgb_png(const std::string& path, const RgbImage& img);
void write_u16_png(const std::string& path, const Image<std::uint16_t>& img);
void write_u8_png(const std::string& path, const Image<std::uint8_t>& img);
// Baseline JPEG at IJG quality 1-100 (libjpeg's defaults; deterministic).
void write_rgb_jpeg(const std::string& path, const RgbImage& img, int quality);

}  // namespace fsg
