#include "ingest/sequence/image_io.h"
#include "ingest/sequence/safe_path.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ingest/sequence/image_decode.h"
#include "io/file.h"
#include "io/json_reader.h"

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fsg {
namespace {

std::string describe(int bits, int channels) {
  return std::to_string(bits) + "-bit with " + std::to_string(channels) + " channel(s)";
}

// Formats other than PNG and JPEG (BMP, TIFF, ...): OpenCV, as before.
DecodedImage decode_other(std::string_view bytes, ImageSize expect) {
  cv::Mat m;
  try {
    const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
    m = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    m.release();
  }
  if (m.empty()) throw std::runtime_error("cannot be read as an image");
  if (expect.width > 0 && (m.cols != expect.width || m.rows != expect.height))
    throw std::runtime_error("is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + ", expected " +
                             std::to_string(expect.width) + "x" + std::to_string(expect.height));
  DecodedImage d;
  d.width = m.cols;
  d.height = m.rows;
  d.channels = m.channels();
  d.bit_depth = m.depth() == CV_8U ? 8 : m.depth() == CV_16U ? 16 : static_cast<int>(m.elemSize1() * 8);
  d.row_bytes = m.cols * m.elemSize();
  d.data.resize(d.row_bytes * static_cast<std::size_t>(m.rows));
  for (int y = 0; y < m.rows; ++y) std::memcpy(d.data.data() + d.row_bytes * y, m.ptr(y), d.row_bytes);
  // OpenCV gives BGR(A); the other decoders RGB(A).
  if (d.bit_depth == 8 && d.channels >= 3)
    for (std::size_t k = 0; k + 2 < d.data.size(); k += static_cast<std::size_t>(d.channels)) std::swap(d.data[k], d.data[k + 2]);
  return d;
}

DecodedImage decode(std::string_view bytes, ImageSize expect, ImageFileInfo* info) {
  if (bytes.empty()) throw std::runtime_error("cannot be read as an image (the file is empty)");
  const ExpectedSize e{expect.width, expect.height};
  DecodedImage d;
  switch (sniff_codec(bytes)) {
    case ImageCodec::Png: d = decode_png(bytes, e); break;
    case ImageCodec::Jpeg: d = decode_jpeg(bytes, e); break;
    case ImageCodec::Other: d = decode_other(bytes, expect); break;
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

// Fixed parameters (PNG: compression level 3): the same pixels always give the same bytes.
void save(const std::string& path, const cv::Mat& m, const std::vector<int>& params = {cv::IMWRITE_PNG_COMPRESSION, 3}) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, m, params);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

void write_rgb_png(const std::string& path, const RgbImage& img) {
  cv::Mat m(img.height, img.width, CV_8UC3);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb& c = img.at(x, y);
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);
    }
  save(path, m);
}

void write_rgb_jpeg(const std::string& path, const RgbImage& img, int quality) {
  if (quality < 1 || quality > 100) throw std::runtime_error("JPEG quality " + std::to_string(quality) + " is not 1-100");
  cv::Mat m(img.height, img.width, CV_8UC3);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb& c = img.at(x, y);
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);
    }
  save(path, m, {cv::IMWRITE_JPEG_QUALITY, quality});
}

void write_u16_png(const std::string& path, const Image<std::uint16_t>& img) {
  cv::Mat m(img.height, img.width, CV_16UC1, const_cast<std::uint16_t*>(img.pixels.data()));
  save(path, m);
}

void write_u8_png(const std::string& path, const Image<std::uint8_t>& img) {
  cv::Mat m(img.height, img.width, CV_8UC1, const_cast<std::uint8_t*>(img.pixels.data()));
  save(path, m);
}

}  // namespace fsg
