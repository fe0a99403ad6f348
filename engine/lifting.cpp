#include "engine/lifting.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace fsg {

namespace {

struct Sample {
  int u, v;
  float z;
};

void rgb_to_hsv(const Rgb& c, int& h, int& s, int& v) {
  const int r = c[0], g = c[1], b = c[2];
  const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
  v = mx;
  s = mx == 0 ? 0 : (255 * (mx - mn) + mx / 2) / mx;
  if (mx == mn) {
    h = 0;
    return;
  }
  double hd;
  const double d = mx - mn;
  if (mx == r) hd = 60.0 * (g - b) / d;
  else if (mx == g) hd = 120.0 + 60.0 * (b - r) / d;
  else hd = 240.0 + 60.0 * (r - g) / d;
  if (hd < 0) hd += 360.0;
  h = std::min(179, static_cast<int>(hd / 2.0));
}

}  // namespace

std::vector<float> hsv_histogram(const std::vector<Rgb>& colors, int bins) {
  std::vector<float> hist(static_cast<std::size_t>(bins) * bins * bins, 0.0f);
  for (const Rgb& c : colors) {
    int h, s, v;
    rgb_to_hsv(c, h, s, v);
    const int hb = std::min(bins - 1, h * bins / 180);
    const int sb = std::min(bins - 1, s * bins / 256);
    const int vb = std::min(bins - 1, v * bins / 256);
    hist[(static_cast<std::size_t>(hb) * bins + sb) * bins + vb] += 1.0f;
  }
  double n2 = 0;
  for (float x : hist) n2 += double(x) * x;
  if (n2 > 0) {
    const float inv = static_cast<float>(1.0 / std::sqrt(n2));
    for (float& x : hist) x *= inv;
  }
  return hist;
}

namespace {

// The floats' bit patterns mapped so that unsigned order is the floats' order.
std::uint32_t order_key(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

float from_order_key(std::uint32_t k) {
  const std::uint32_t u = (k & 0x80000000u) ? (k ^ 0x80000000u) : ~k;
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// The k-th smallest of the points' coordinate `axis` (0-based), the value
// std::nth_element puts at k, by radix selection on the order keys (11, 11,
// then 10 bits): a few linear passes instead of nth_element's data-dependent
// branches. Returns false, leaving the answer to nth_element, where it could
// differ: a NaN among the values (no order), or a zero answer (+0 and -0
// compare equal, and which of them nth_element leaves at k depends on the
// order of the values).
bool radix_select(const std::vector<Eigen::Vector3f>& points, int axis, std::size_t k, float& out) {
  thread_local std::vector<std::uint32_t> keys;
  keys.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float f = points[i][axis];
    if (std::isnan(f)) return false;
    keys[i] = order_key(f);
  }
  std::size_t m = keys.size();
  std::uint32_t hist[2048];
  for (const auto& [shift, bits] : {std::pair<int, int>{21, 11}, {10, 11}, {0, 10}}) {
    const std::uint32_t digit_mask = (1u << bits) - 1;
    std::fill(hist, hist + (1u << bits), 0u);
    for (std::size_t i = 0; i < m; ++i) ++hist[(keys[i] >> shift) & digit_mask];
    std::uint32_t digit = 0;
    while (k >= hist[digit]) k -= hist[digit++];
    if (hist[digit] == m) continue;  // every candidate has this digit
    std::size_t kept = 0;
    for (std::size_t i = 0; i < m; ++i)
      if (((keys[i] >> shift) & digit_mask) == digit) keys[kept++] = keys[i];
    m = kept;
  }
  out = from_order_key(keys[0]);  // all candidates left are the same key
  return out != 0.0f;
}

}  // namespace

Eigen::Vector3d median_point(const std::vector<Eigen::Vector3f>& points) {
  if (points.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d m;
  const std::size_t mid = (points.size() - 1) / 2;
  std::vector<float> axis;
  for (int a = 0; a < 3; ++a) {
    float value;
    if (points.size() >= 64 && radix_select(points, a, mid, value)) {
      m[a] = value;
      continue;
    }
    axis.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) axis[i] = points[i][a];
    std::nth_element(axis.begin(), axis.begin() + static_cast<std::ptrdiff_t>(mid), axis.end());
    m[a] = axis[mid];
  }
  return m;
}

LiftedMask lift_mask(const Mask& mask, const Frame& frame, const CameraIntrinsics& K, const LiftingConfig& config) {
  LiftedMask out;
  const DepthImage& depth = frame.depth;
  if (depth.empty()) {
    out.reason = "frame has no depth";
    return out;
  }
  if (K.fx <= 0 || K.fy <= 0) {
    out.reason = "invalid intrinsics";
    return out;
  }
  const std::size_t area = mask.area();
  if (area == 0) {
    out.reason = "empty mask";
    return out;
  }
  const int stride = std::max(1, static_cast<int>(std::ceil(std::sqrt(double(area) / std::max(1, config.max_samples)))));
  out.stride = stride;
  const bool colour = !frame.rgb.empty() && frame.rgb.width == depth.width && frame.rgb.height == depth.height;

  std::vector<Sample> samples;
  std::vector<Rgb> mask_colors;
  samples.reserve(std::min<std::size_t>(area, static_cast<std::size_t>(config.max_samples) * 2));
  // The grid is anchored at the frame origin so the same pixels are sampled
  // whatever the mask window is.
  const int ys = mask.y0 + ((stride - mask.y0 % stride) % stride);
  const int xs = mask.x0 + ((stride - mask.x0 % stride) % stride);
  for (int y = std::max(0, ys); y < std::min(mask.y0 + mask.height, depth.height); y += stride) {
    for (int x = std::max(0, xs); x < std::min(mask.x0 + mask.width, depth.width); x += stride) {
      if (!mask.contains(x, y)) continue;
      ++out.sampled_pixels;
      if (colour) mask_colors.push_back(frame.rgb.at(x, y));
      const float z = depth.at(x, y);
      if (!std::isfinite(z) || z < config.min_depth || z > config.max_depth) continue;
      samples.push_back({x, y, z});
    }
  }
  out.valid_pixels = static_cast<int>(samples.size());
  if (colour) out.histogram = hsv_histogram(mask_colors, config.histogram_bins);
  if (static_cast<int>(samples.size()) < config.min_points) {
    out.reason = "too few valid depth pixels (" + std::to_string(samples.size()) + ")";
    return out;
  }

  // Depth layers: split the sorted depths at gaps larger than depth_gap.
  std::vector<float> sorted(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) sorted[i] = samples[i].z;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::pair<float, float>> layers;  // [lo, hi]
  float lo = sorted.front();
  // A surface slanted up to max_slant from the image plane, sampled every
  // `stride` pixels, steps stride z / f tan(max_slant) in depth from row to
  // row (a bed top or floor seen at a grazing angle): such steps are one
  // surface, not a gap.
  const double slant = stride / std::min(K.fx, K.fy) * std::tan(config.max_slant_degrees * M_PI / 180.0);
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i] - sorted[i - 1] > std::max(config.depth_gap, slant * sorted[i - 1])) {
      layers.push_back({lo, sorted[i - 1]});
      lo = sorted[i];
    }
  }
  layers.push_back({lo, sorted.back()});

  std::pair<float, float> keep = layers.front();
  if (layers.size() > 1) {
    const double cx = mask.x0 + 0.5 * (mask.width - 1), cy = mask.y0 + 0.5 * (mask.height - 1);
    const double hw = 0.5 * config.centre_fraction * mask.width, hh = 0.5 * config.centre_fraction * mask.height;
    std::vector<float> centre;
    for (const Sample& s : samples)
      if (std::abs(s.u - cx) <= hw && std::abs(s.v - cy) <= hh) centre.push_back(s.z);
    if (!centre.empty()) {
      const std::size_t mid = (centre.size() - 1) / 2;
      std::nth_element(centre.begin(), centre.begin() + static_cast<std::ptrdiff_t>(mid), centre.end());
      const float zc = centre[mid];
      for (const auto& l : layers)
        if (zc >= l.first && zc <= l.second) keep = l;
    } else {
      std::size_t best = 0;
      for (const auto& l : layers) {
        const auto n = static_cast<std::size_t>(std::upper_bound(sorted.begin(), sorted.end(), l.second) -
                                                std::lower_bound(sorted.begin(), sorted.end(), l.first));
        if (n > best) {
          best = n;
          keep = l;
        }
      }
    }
  }

  const Eigen::Matrix3d R = frame.camera_to_world.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = frame.camera_to_world.topRightCorner<3, 1>();
  for (const Sample& s : samples) {
    if (s.z < keep.first || s.z > keep.second) continue;
    const Eigen::Vector3d pc((s.u - K.cx) * s.z / K.fx, (s.v - K.cy) * s.z / K.fy, s.z);
    const Eigen::Vector3d pw = R * pc + t;
    const Eigen::Vector3f pf = pw.cast<float>();
    out.points.push_back(pf);
    out.box.extend(pf.cast<double>());
    if (colour) out.colors.push_back(frame.rgb.at(s.u, s.v));
  }
  if (static_cast<int>(out.points.size()) < config.min_points) {
    out.reason = "too few points in the kept depth layer";
    out.points.clear();
    out.colors.clear();
    out.box = Box3{};
    return out;
  }
  out.centroid = median_point(out.points);
  out.ok = true;
  return out;
}

}  // namespace fsg
