#include "ingest/sequence/image_io.h"
#include "ingest/sequence/safe_path.h"

#include "ingest/sequence/image_decode.h"
#include "ingest/sequence/image_encode.h"
#include "io/file.h"
#include "io/json_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fsg {
namespace {

std::string describe(int bits, int channels) {
  return std::to_string(bits) + "-bit with " + std::to_string(channels) + " channel(s)";
}

DecodedImage decode(std::string_view bytes, ImageSize expect, ImageFileInfo* info) {
  if (bytes.empty()) throw std::runtime_error("cannot be read as an image (the file is empty)");
  const ExpectedSize e{expect.width, expect.height};
  DecodedImage d;
  switch (sniff_codec(bytes)) {
    case ImageCodec::Png: d = decode_png(bytes, e); break;
    case ImageCodec::Jpeg: d = decode_jpeg(bytes, e); break;
    // Frames are PNG or JPEG (docs/sequence-format.md); other formats are
    // not read (OpenCV's codecs, which read them, are no longer linked).
    case ImageCodec::Other: throw std::runtime_error("cannot be read as an image");
  }
  if (info) *info = {d.width, d.height, d.channels, d.bit_depth};
  return d;
}

std::string read_bytes(const std::string& path) {
  if (const std::string why = not_a_file_reason(path); !why.empty()) throw std::runtime_error(why);
  try {
    return io::read_file(path);
  } catch (const io::InputError& e) {
    throw std::runtime_error(std::string("cannot be read: ") + e.what());
  }
}

}  // namespace

RgbImage decode_rgb(std::string_view bytes, ImageSize expect, ImageFileInfo* info) {
  const DecodedImage d = decode(bytes, expect, info);
  if (d.bit_depth != 8 || d.channels < 1 || d.channels > 4)
    throw std::runtime_error("is " + describe(d.bit_depth, d.channels) + ", expected 8-bit colour or grey");
  RgbImage out(d.width, d.height);
  const bool grey = d.channels <= 2;
  if (d.channels == 3) {  // the common case, already laid out as Rgb: whole rows at once
    static_assert(sizeof(Rgb) == 3, "Rgb is three packed bytes");
    for (int y = 0; y < d.height; ++y)
      std::memcpy(&out.at(0, y), d.data.data() + d.row_bytes * static_cast<std::size_t>(y),
                  static_cast<std::size_t>(d.width) * 3);
    return out;
  }
  for (int y = 0; y < d.height; ++y) {
    const std::uint8_t* row = d.data.data() + d.row_bytes * static_cast<std::size_t>(y);
    for (int x = 0; x < d.width; ++x) {
      const std::uint8_t* p = row + static_cast<std::size_t>(x) * static_cast<std::size_t>(d.channels);
      out.at(x, y) = grey ? Rgb{p[0], p[0], p[0]} : Rgb{p[0], p[1], p[2]};
    }
  }
  return out;
}

namespace {

// A single-channel image of T samples (8 or 16 bits), row by row.
template <class T>
Image<T> decode_grey(std::string_view bytes, ImageSize expect, ImageFileInfo* info) {
  constexpr int bits = 8 * static_cast<int>(sizeof(T));
  const DecodedImage d = decode(bytes, expect, info);
  if (d.bit_depth != bits || d.channels != 1)
    throw std::runtime_error("is " + describe(d.bit_depth, d.channels) + ", expected " + std::to_string(bits) +
                             "-bit with 1 channel");
  Image<T> out(d.width, d.height);
  for (int y = 0; y < d.height; ++y)
    std::memcpy(&out.at(0, y), d.data.data() + d.row_bytes * static_cast<std::size_t>(y),
                static_cast<std::size_t>(d.width) * sizeof(T));
  return out;
}

}  // namespace

Image<std::uint16_t> decode_u16(std::string_view bytes, ImageSize expect, ImageFileInfo* info) {
  return decode_grey<std::uint16_t>(bytes, expect, info);
}

Image<std::uint8_t> decode_u8(std::string_view bytes, ImageSize expect, ImageFileInfo* info) {
  return decode_grey<std::uint8_t>(bytes, expect, info);
}

RgbImage read_rgb_file(const std::string& path, ImageSize expect, ImageFileInfo* info) {
  return decode_rgb(read_bytes(path), expect, info);
}
Image<std::uint16_t> read_u16_file(const std::string& path, ImageSize expect, ImageFileInfo* info) {
  return decode_u16(read_bytes(path), expect, info);
}
Image<std::uint8_t> read_u8_file(const std::string& path, ImageSize expect, ImageFileInfo* info) {
  return decode_u8(read_bytes(path), expect, info);
}

namespace {

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int write_errno = errno;
  if (std::fclose(f) != 0 || !written)
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(written ? errno : write_errno));
}

void save_png(const std::string& path, const RawImage& raw) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode_png(raw);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  write_bytes(path, bytes);
}

}  // namespace

// Deterministic: the same pixels always give the same bytes (image_encode.h).
void write_rgb_png(const std::string& path, const RgbImage& img) {
  static_assert(sizeof(Rgb) == 3, "Rgb is three packed bytes");
  save_png(path, RawImage{img.width, img.height, 3, 8, reinterpret_cast<const std::uint8_t*>(img.pixels.data()),
                          static_cast<std::size_t>(img.width) * 3});
}

void write_rgb_jpeg(const std::string& path, const RgbImage& img, int quality) {
  if (quality < 1 || quality > 100) throw std::runtime_error("JPEG quality " + std::to_string(quality) + " is not 1-100");
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode_jpeg(RawImage{img.width, img.height, 3, 8, reinterpret_cast<const std::uint8_t*>(img.pixels.data()),
                                 static_cast<std::size_t>(img.width) * 3},
                        quality);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  write_bytes(path, bytes);
}

void write_u16_png(const std::string& path, const Image<std::uint16_t>& img) {
  save_png(path, RawImage{img.width, img.height, 1, 16, reinterpret_cast<const std::uint8_t*>(img.pixels.data()),
                          static_cast<std::size_t>(img.width) * 2});
}

void write_u8_png(const std::string& path, const Image<std::uint8_t>& img) {
  save_png(path, RawImage{img.width, img.height, 1, 8, img.pixels.data(), static_cast<std::size_t>(img.width)});
}

}  // namespace fsg
