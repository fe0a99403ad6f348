// Image files <-> engine/frame.h images. OpenCV stays inside image_io.cpp.
#pragma once

#include "engine/frame.h"

#include <cstdint>
#include <string>

namespace fsg {

// What a file holds, before it is converted.
struct ImageFileInfo {
  int width{0};
  int height{0};
  int channels{0};
  int bit_depth{0};  // 8 or 16 (other depths are reported as read)
};

// Each reader throws std::runtime_error with a short reason ("cannot be read",
// "is 8-bit, expected 16-bit", ...); callers add the file, frame and field.
RgbImage read_rgb_file(const std::string& path, ImageFileInfo* info = nullptr);  // 8-bit colour or grey
Image<std::uint16_t> read_u16_file(const std::string& path, ImageFileInfo* info = nullptr);  // 16-bit, 1 channel
Image<std::uint8_t> read_u8_file(const std::string& path, ImageFileInfo* info = nullptr);    // 8-bit, 1 channel

// PNG writers (deterministic output). Throw std::runtime_error on failure.
void write_rgb_png(const std::string& path, const RgbImage& img);
void write_u16_png(const std::string& path, const Image<std::uint16_t>& img);
void write_u8_png(const std::string& path, const Image<std::uint8_t>& img);

}  // namespace fsg
