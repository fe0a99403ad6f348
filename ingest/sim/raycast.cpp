#include "ingest/sim/raycast.h"

#include "ingest/sim/rng.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace fsg::sim {

namespace {

bool slab(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& o, const Eigen::Vector3d& inv,
          double t_min, double t_max, double& t_enter, int* axis_out = nullptr) {
  double t0 = t_min, t1 = t_max;
  int axis = -1;
  for (int a = 0; a < 3; ++a) {
    double ta = (lo[a] - o[a]) * inv[a], tb = (hi[a] - o[a]) * inv[a];
    if (ta > tb) std::swap(ta, tb);
    if (std::isnan(ta) || std::isnan(tb)) {  // ray parallel to and on a slab plane
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    if (ta > t0) {
      t0 = ta;
      axis = a;
    }
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  t_enter = t0;
  if (axis_out) *axis_out = axis;
  return true;
}

}  // namespace

bool intersect_primitive(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min,
                         double t_max, Hit& hit) {
  if (p.shape == Primitive::Shape::Box) {
    const Eigen::Vector3d inv = d.cwiseInverse();
    double t;
    int axis;
    if (!slab(p.center - p.half, p.center + p.half, o, inv, t_min, t_max, t, &axis) || axis < 0 || t <= t_min)
      return false;
    hit.t = t;
    hit.normal = Eigen::Vector3d::Zero();
    hit.normal[axis] = d[axis] > 0 ? -1.0 : 1.0;
    return true;
  }
  const int a = p.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  const double r = p.half[b];
  bool found = false;
  double best = t_max;
  Eigen::Vector3d normal;
  // Side: |(o + t d - center) projected on the cross plane| = r.
  const double ob = o[b] - p.center[b], oc = o[c] - p.center[c];
  const double qa = d[b] * d[b] + d[c] * d[c];
  if (qa > 1e-18) {
    const double qb = 2 * (ob * d[b] + oc * d[c]), qc = ob * ob + oc * oc - r * r;
    const double disc = qb * qb - 4 * qa * qc;
    if (disc >= 0) {
      const double t = (-qb - std::sqrt(disc)) / (2 * qa);  // entering root
      if (t > t_min && t < best) {
        const double z = o[a] + t * d[a] - p.center[a];
        if (std::abs(z) <= p.half[a]) {
          best = t;
          found = true;
          normal = Eigen::Vector3d::Zero();
          normal[b] = (ob + t * d[b]) / r;
          normal[c] = (oc + t * d[c]) / r;
        }
      }
    }
  }
  // Caps.
  if (std::abs(d[a]) > 1e-18) {
    for (int side : {-1, 1}) {
      const double t = (p.center[a] + side * p.half[a] - o[a]) / d[a];
      if (t <= t_min || t >= best) continue;
      const double u = ob + t * d[b], v = oc + t * d[c];
      if (u * u + v * v <= r * r && side * d[a] < 0) {
        best = t;
        found = true;
        normal = Eigen::Vector3d::Zero();
        normal[a] = side;
      }
    }
  }
  if (!found) return false;
  hit.t = best;
  hit.normal = normal;
  return true;
}

double distance_to_surface(const Primitive& p, const Eigen::Vector3d& x) {
  const Eigen::Vector3d q = x - p.center;
  if (p.shape == Primitive::Shape::Box) {
    const Eigen::Vector3d e = q.cwiseAbs() - p.half;
    const double outside = e.cwiseMax(0.0).norm();
    return outside > 0 ? outside : -e.maxCoeff();
  }
  const int a = p.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  const double radial = std::hypot(q[b], q[c]) - p.half[b];
  const double axial = std::abs(q[a]) - p.half[a];
  if (radial > 0 || axial > 0) return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
  return -std::max(radial, axial);
}

Bvh::Bvh(const std::vector<Primitive>& primitives) : prims_(primitives) {
  order_.resize(prims_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  if (!order_.empty()) build(0, static_cast<int>(order_.size()));
}

int Bvh::build(int first, int count) {
  NodeBox n;
  n.lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  n.hi = -n.lo;
  for (int i = first; i < first + count; ++i) {
    const Primitive& p = prims_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    n.lo = n.lo.cwiseMin(p.center - p.half);
    n.hi = n.hi.cwiseMax(p.center + p.half);
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(n);
  if (count <= 4) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  // Median split along the longest axis of the box.
  Eigen::Vector3d ext = n.hi - n.lo;
  int axis = 0;
  ext.maxCoeff(&axis);
  auto begin = order_.begin() + first, end = begin + count, mid = begin + count / 2;
  std::nth_element(begin, mid, end, [&](int l, int r) {
    const double cl = prims_[static_cast<std::size_t>(l)].center[axis], cr = prims_[static_cast<std::size_t>(r)].center[axis];
    return cl < cr || (cl == cr && l < r);
  });
  const int left = build(first, count / 2);
  const int right = build(first + count / 2, count - count / 2);
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

bool Bvh::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double t_max, Hit& hit) const {
  if (nodes_.empty()) return false;
  const Eigen::Vector3d inv = d.cwiseInverse();
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  bool found = false;
  double best = t_max;
  while (top > 0) {
    const NodeBox& n = nodes_[static_cast<std::size_t>(stack[--top])];
    double t_enter;
    if (!slab(n.lo, n.hi, o, inv, t_min, best, t_enter)) continue;
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        const int pi = order_[static_cast<std::size_t>(i)];
        Hit h;
        if (!intersect_primitive(prims_[static_cast<std::size_t>(pi)], o, d, t_min, best + 1e-9, h)) continue;
        // Ties (coplanar faces) go to the lower primitive index, so the
        // result does not depend on the traversal order.
        const bool better = !found || h.t < hit.t - 1e-9 || (h.t <= hit.t + 1e-9 && pi < hit.primitive);
        if (!better) continue;
        hit = h;
        hit.primitive = pi;
        best = h.t;
        found = true;
      }
    } else if (top + 2 <= 64) {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return found;
}

namespace {

// Hashed value noise in [0, 1) on a grid of the given cell size: a surface
// texture that is fixed in the world (the same from every viewpoint).
double cell_noise(const Eigen::Vector3d& p, double cell, std::uint64_t salt) {
  const auto ix = static_cast<std::int64_t>(std::floor(p.x() / cell));
  const auto iy = static_cast<std::int64_t>(std::floor(p.y() / cell));
  const auto iz = static_cast<std::int64_t>(std::floor(p.z() / cell));
  const std::uint64_t h = mix64(static_cast<std::uint64_t>(ix), static_cast<std::uint64_t>(iy),
                                static_cast<std::uint64_t>(iz) ^ (salt << 32));
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

RenderBuffers render(const SimScene& scene, const Bvh& bvh, const CameraIntrinsics& k, const Eigen::Matrix4d& pose,
                     std::uint64_t noise_seed, int threads) {
  RenderBuffers out;
  out.rgb = RgbImage(k.width, k.height, Rgb{0, 0, 0});
  out.depth = DepthImage(k.width, k.height, 0.0f);
  out.instance = Image<std::int32_t>(k.width, k.height, -1);
  out.primitive = Image<std::int32_t>(k.width, k.height, -1);
  out.incidence = Image<float>(k.width, k.height, 0.0f);
  const Eigen::Matrix3d r = pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d origin = pose.topRightCorner<3, 1>();
  const Eigen::Vector3d light = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  auto rows = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < k.width; ++x) {
        // Unnormalised ray with camera z = 1, so t is the z-depth.
        const Eigen::Vector3d d = r * Eigen::Vector3d((x - k.cx) / k.fx, (y - k.cy) / k.fy, 1.0);
        Hit h;
        if (!bvh.intersect(origin, d, 1e-6, 1e3, h)) continue;
        const Primitive& p = scene.primitives[static_cast<std::size_t>(h.primitive)];
        const Eigen::Vector3d hit_point = origin + h.t * d;
        const Eigen::Vector3d view = d.normalized();
        const double cos_view = std::abs(h.normal.dot(view));
        const double shade = 0.35 + 0.45 * std::max(0.0, h.normal.dot(light)) + 0.25 * cos_view;
        const std::uint64_t salt = static_cast<std::uint64_t>(p.instance + 2);
        const double tex = 0.86 + 0.18 * cell_noise(hit_point, 0.04, salt) + 0.10 * cell_noise(hit_point, 0.011, salt + 7);
        const std::uint64_t px = mix64(noise_seed, static_cast<std::uint64_t>(y) * 100003u + static_cast<std::uint64_t>(x));
        Rgb c;
        for (int ch = 0; ch < 3; ++ch) {
          const double sensor = (static_cast<double>((px >> (ch * 16)) & 0xffff) / 65535.0 - 0.5) * 8.0;  // +-4 levels
          const double v = p.colour[static_cast<std::size_t>(ch)] * shade * tex + sensor;
          c[static_cast<std::size_t>(ch)] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
        }
        out.rgb.at(x, y) = c;
        out.depth.at(x, y) = static_cast<float>(h.t);
        out.instance.at(x, y) = p.instance;
        out.primitive.at(x, y) = h.primitive;
        out.incidence.at(x, y) = static_cast<float>(cos_view);
      }
    }
  };
  threads = std::max(1, std::min(threads, k.height));
  if (threads == 1) {
    rows(0, k.height);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(rows, k.height * t / threads, k.height * (t + 1) / threads);
    for (auto& th : pool) th.join();
  }
  return out;
}

}  // namespace fsg::sim
