// In-memory form of one posed RGB-D frame and the open-vocabulary front end's
// output for it. Readers (ingest/) fill these; the simulator writes files that
// read back into them; the engine consumes them. No OpenCV types here.
#pragma once

#include "engine/graph.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fsg {

struct CameraIntrinsics {
  int width{0};
  int height{0};
  double fx{0}, fy{0}, cx{0}, cy{0};
  bool operator==(const CameraIntrinsics& o) const {
    return width == o.width && height == o.height && fx == o.fx && fy == o.fy && cx == o.cx && cy == o.cy;
  }
};

// Row-major image. at(x, y) with x the column.
template <class T>
struct Image {
  int width{0};
  int height{0};
  std::vector<T> pixels;
  Image() = default;
  Image(int w, int h, T fill = T{}) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
  bool empty() const { return pixels.empty(); }
  T& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const T& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  bool operator==(const Image& o) const { return width == o.width && height == o.height && pixels == o.pixels; }
};

using Rgb = std::array<std::uint8_t, 3>;
using RgbImage = Image<Rgb>;
using DepthImage = Image<float>;  // metres; 0 = invalid

// A binary mask stored over its own window of the frame: pixel (x, y) of the
// frame is bits[(y - y0) * width + (x - x0)] when inside the window, else 0.
struct Mask {
  int x0{0}, y0{0};
  int width{0}, height{0};
  std::vector<std::uint8_t> bits;  // 0 or 1
  bool contains(int x, int y) const {
    return x >= x0 && y >= y0 && x < x0 + width && y < y0 + height &&
           bits[static_cast<std::size_t>(y - y0) * width + (x - x0)] != 0;
  }
  std::size_t area() const {
    std::size_t n = 0;
    for (auto b : bits) n += b != 0;
    return n;
  }
  bool operator==(const Mask& o) const {
    return x0 == o.x0 && y0 == o.y0 && width == o.width && height == o.height && bits == o.bits;
  }
};

struct Detection {
  std::string id;                   // unique within the frame
  std::string label;                // free text from the open-vocabulary detector
  std::optional<Role> role;         // when the front end knows it
  double score{0.0};                // (0, 1]
  Eigen::Vector4d box{Eigen::Vector4d::Zero()};  // x0 y0 x1 y1, pixels
  Mask mask;
  std::vector<float> embedding;     // optional appearance or text embedding
};

// The VLM's 2D functional edge score for a (parent, child) pair of this frame.
struct EdgeScore {
  std::string parent_id;  // detection ids
  std::string child_id;
  double score{0.0};      // (0, 1)
};

struct Frame {
  FrameIndex index{0};     // position in the sequence, 0-based
  std::string frame_id;    // the manifest's id
  double timestamp{0.0};
  Eigen::Matrix4d camera_to_world{Eigen::Matrix4d::Identity()};  // OpenCV camera axes
  RgbImage rgb;            // may be empty when a reader skips colour
  DepthImage depth;
  std::vector<Detection> detections;
  std::vector<EdgeScore> edge_scores;
};

// What a sequence says about itself, before any frame is read.
struct SequenceInfo {
  std::string name;
  std::string format;            // e.g. "fsg-sequence" or "7scenes"
  int format_version{1};
  CameraIntrinsics intrinsics;
  double depth_scale{1000.0};    // depth units per metre
  Eigen::Vector3d up{0.0, 0.0, 1.0};
  std::size_t frame_count{0};
};

}  // namespace fsg
