#include "ingest/sequence/image_io.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <stdexcept>

namespace fsg {
namespace {

cv::Mat load(const std::string& path, ImageFileInfo* info) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("is missing");
  cv::Mat m;
  try {
    m = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    m.release();
  }
  if (m.empty()) throw std::runtime_error("cannot be read as an image");
  ImageFileInfo fi;
  fi.width = m.cols;
  fi.height = m.rows;
  fi.channels = m.channels();
  fi.bit_depth = m.depth() == CV_8U ? 8 : m.depth() == CV_16U ? 16 : static_cast<int>(m.elemSize1() * 8);
  if (info) *info = fi;
  return m;
}

std::string describe(const cv::Mat& m) {
  const int bits = m.depth() == CV_8U ? 8 : m.depth() == CV_16U ? 16 : static_cast<int>(m.elemSize1() * 8);
  return std::to_string(bits) + "-bit with " + std::to_string(m.channels()) + " channel(s)";
}

void save(const std::string& path, const cv::Mat& m) {
  bool ok = false;
  try {
    // Fixed compression level: the same pixels always give the same bytes.
    ok = cv::imwrite(path, m, {cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

RgbImage read_rgb_file(const std::string& path, ImageFileInfo* info) {
  cv::Mat m = load(path, info);
  if (m.depth() != CV_8U || (m.channels() != 1 && m.channels() != 3 && m.channels() != 4))
    throw std::runtime_error("is " + describe(m) + ", expected 8-bit colour or grey");
  RgbImage out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const std::uint8_t* row = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.cols; ++x) {
      const std::uint8_t* p = row + static_cast<std::size_t>(x) * m.channels();
      out.at(x, y) = m.channels() == 1 ? Rgb{p[0], p[0], p[0]} : Rgb{p[2], p[1], p[0]};  // OpenCV is BGR
    }
  }
  return out;
}

Image<std::uint16_t> read_u16_file(const std::string& path, ImageFileInfo* info) {
  cv::Mat m = load(path, info);
  if (m.depth() != CV_16U || m.channels() != 1) throw std::runtime_error("is " + describe(m) + ", expected 16-bit with 1 channel");
  Image<std::uint16_t> out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const std::uint16_t* row = m.ptr<std::uint16_t>(y);
    std::copy(row, row + m.cols, &out.at(0, y));
  }
  return out;
}

Image<std::uint8_t> read_u8_file(const std::string& path, ImageFileInfo* info) {
  cv::Mat m = load(path, info);
  if (m.depth() != CV_8U || m.channels() != 1) throw std::runtime_error("is " + describe(m) + ", expected 8-bit with 1 channel");
  Image<std::uint8_t> out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const std::uint8_t* row = m.ptr<std::uint8_t>(y);
    std::copy(row, row + m.cols, &out.at(0, y));
  }
  return out;
}

void write_rgb_png(const std::string& path, const RgbImage& img) {
  cv::Mat m(img.height, img.width, CV_8UC3);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb& c = img.at(x, y);
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);
    }
  save(path, m);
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
