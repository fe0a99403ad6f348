#include "ingest/sim/detector_sim.h"

#include "ingest/sim/rng.h"
#include "ingest/sim/vocabulary.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace fsg::sim {
namespace {

// A binary mask over a window of the image.
struct Region {
  int x0{0}, y0{0}, w{0}, h{0};
  std::vector<std::uint8_t> bits;
  bool in(int x, int y) const { return x >= x0 && y >= y0 && x < x0 + w && y < y0 + h; }
  bool get(int x, int y) const { return in(x, y) && bits[static_cast<std::size_t>(y - y0) * w + (x - x0)] != 0; }
  void set(int x, int y, bool v) {
    if (in(x, y)) bits[static_cast<std::size_t>(y - y0) * w + (x - x0)] = v ? 1 : 0;
  }
  std::size_t area() const { return static_cast<std::size_t>(std::count(bits.begin(), bits.end(), 1)); }
};

constexpr int kDx[4] = {1, -1, 0, 0};
constexpr int kDy[4] = {0, 0, 1, -1};

struct PixelBox {
  int x0{1 << 30}, y0{1 << 30}, x1{-1}, y1{-1};  // inclusive
  void add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

double clamp01(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }
int level(Role r) { return static_cast<int>(r); }

class Simulator {
 public:
  Simulator(const DetectorInput& in, const DetectorSettings& s, std::uint64_t seed)
      : ids_(*in.instance), depth_(*in.depth), inst_(*in.instances), s_(s), seed_(seed), pose_(in.camera_to_world) {
    W_ = ids_.width;
    H_ = ids_.height;
  }

  SimulatedDetections run() {
    collect_pixels();
    SimulatedDetections out;
    const std::size_t n = inst_.size();
    std::vector<char> detected(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (pixels_[i].size() < std::max(1.0, s_.min_pixels)) continue;
      out.visible.push_back(static_cast<int>(i));
      Rng rng(mix64(seed_, 1, i));
      detected[i] = !rng.chance(miss_probability(static_cast<int>(i)));
    }
    // Merges of adjacent same-label siblings.
    std::vector<int> merged_into(n, -1), swallowed(n, -1);
    for (std::size_t a = 0; a < n; ++a) {
      if (!detected[a] || merged_into[a] >= 0 || swallowed[a] >= 0 || s_.merge_prob <= 0) continue;
      for (std::size_t b = a + 1; b < n; ++b) {
        if (!detected[b] || merged_into[b] >= 0 || swallowed[b] >= 0) continue;
        if (inst_[a].label != inst_[b].label || inst_[a].role != inst_[b].role || inst_[a].parent != inst_[b].parent) continue;
        if (!adjacent(boxes_[a], boxes_[b], static_cast<int>(s_.merge_gap_pixels))) continue;
        Rng rng(mix64(seed_, 2, a * n + b));
        if (!rng.chance(s_.merge_prob)) continue;
        const std::size_t keep = pixels_[a].size() >= pixels_[b].size() ? a : b, gone = keep == a ? b : a;
        merged_into[gone] = static_cast<int>(keep);
        swallowed[keep] = static_cast<int>(gone);
        break;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!detected[i] || merged_into[i] >= 0) continue;
      Detection d;
      if (!make_detection(static_cast<int>(i), swallowed[i], d)) continue;
      out.detections.push_back(std::move(d));
      out.source.push_back(static_cast<int>(i));
      out.merged_with.push_back(swallowed[i]);
    }
    false_positives(out);
    for (std::size_t k = 0; k < out.detections.size(); ++k) out.detections[k].id = "d" + std::to_string(k);
    edge_scores(out);
    return out;
  }

 private:
  bool in_subtree(int leaf, int root) const {
    for (int g = leaf; g >= 0; g = inst_[static_cast<std::size_t>(g)].kind == EdgeKind::Part ? inst_[static_cast<std::size_t>(g)].parent : -1)
      if (g == root) return true;
    return false;
  }

  void collect_pixels() {
    pixels_.assign(inst_.size(), {});
    boxes_.assign(inst_.size(), {});
    for (int y = 0; y < H_; ++y)
      for (int x = 0; x < W_; ++x) {
        int g = ids_.at(x, y);
        while (g >= 0 && static_cast<std::size_t>(g) < inst_.size()) {
          pixels_[static_cast<std::size_t>(g)].push_back(y * W_ + x);
          boxes_[static_cast<std::size_t>(g)].add(x, y);
          g = inst_[static_cast<std::size_t>(g)].kind == EdgeKind::Part ? inst_[static_cast<std::size_t>(g)].parent : -1;
        }
      }
  }

  static bool adjacent(const PixelBox& a, const PixelBox& b, int gap) {
    const int gx = std::max({0, b.x0 - a.x1 - 1, a.x0 - b.x1 - 1});
    const int gy = std::max({0, b.y0 - a.y1 - 1, a.y0 - b.y1 - 1});
    return gx <= gap && gy <= gap;
  }

  double miss_probability(int i) const {
    const auto& px = pixels_[static_cast<std::size_t>(i)];
    double zsum = 0;
    int zn = 0, boundary = 0, occluded = 0;
    for (int p : px) {
      const int x = p % W_, y = p / W_;
      const float z = depth_.at(x, y);
      if (z > 0) zsum += z, ++zn;
      bool edge = false, occ = false;
      for (int k = 0; k < 4; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (nx < 0 || ny < 0 || nx >= W_ || ny >= H_) {
          edge = occ = true;  // cut by the image border
          continue;
        }
        if (in_subtree(ids_.at(nx, ny), i)) continue;
        edge = true;
        const float nz = depth_.at(nx, ny);
        if (z > 0 && nz > 0 && nz < z - 0.02f) occ = true;  // something nearer covers it
      }
      boundary += edge;
      occluded += occ;
    }
    const double area = static_cast<double>(px.size()) / (static_cast<double>(W_) * H_);
    const double z = zn ? zsum / zn : 0.0;
    const double far = s_.far_end > s_.far_start ? clamp01((z - s_.far_start) / (s_.far_end - s_.far_start), 0, 1) : 0;
    const double occ = boundary ? static_cast<double>(occluded) / boundary : 0.0;
    const double small = s_.small_area > 0 ? std::exp(-area / s_.small_area) : 0.0;
    return clamp01(s_.miss_base + s_.miss_small * small + s_.miss_far * far + s_.miss_occluded * occ, 0, 1);
  }

  Region region_of(int i, int j, int margin) const {
    PixelBox b = boxes_[static_cast<std::size_t>(i)];
    if (j >= 0) {
      const PixelBox& c = boxes_[static_cast<std::size_t>(j)];
      b.add(c.x0, c.y0);
      b.add(c.x1, c.y1);
    }
    Region r;
    r.x0 = std::max(0, b.x0 - margin);
    r.y0 = std::max(0, b.y0 - margin);
    r.w = std::min(W_ - 1, b.x1 + margin) - r.x0 + 1;
    r.h = std::min(H_ - 1, b.y1 + margin) - r.y0 + 1;
    r.bits.assign(static_cast<std::size_t>(r.w) * r.h, 0);
    for (int p : pixels_[static_cast<std::size_t>(i)]) r.set(p % W_, p / W_, true);
    if (j >= 0)
      for (int p : pixels_[static_cast<std::size_t>(j)]) r.set(p % W_, p / W_, true);
    return r;
  }

  static void morph(Region& r, bool dilate) {
    Region o = r;
    for (int y = r.y0; y < r.y0 + r.h; ++y)
      for (int x = r.x0; x < r.x0 + r.w; ++x) {
        bool any = false, all = true;
        for (int k = 0; k < 4; ++k) {
          const bool v = o.get(x + kDx[k], y + kDy[k]);
          any |= v;
          all &= v;
        }
        if (dilate && any) r.set(x, y, true);
        if (!dilate && !all) r.set(x, y, false);
      }
  }

  void mask_noise(int i, Region& r, Rng& rng) const {
    const double u = rng.uniform();
    if (u < s_.erode_prob) morph(r, false);
    else if (u < s_.erode_prob + s_.dilate_prob) morph(r, true);
    if (s_.ragged_prob > 0) {
      std::vector<std::pair<int, int>> flip;
      for (int y = r.y0; y < r.y0 + r.h; ++y)
        for (int x = r.x0; x < r.x0 + r.w; ++x) {
          const bool v = r.get(x, y);
          bool border = false;
          for (int k = 0; k < 4; ++k) border |= r.get(x + kDx[k], y + kDy[k]) != v;
          if (border && rng.chance(s_.ragged_prob)) flip.emplace_back(x, y);
        }
      for (auto [x, y] : flip) r.set(x, y, !r.get(x, y));
    }
    if (s_.bleed_prob > 0 && rng.chance(s_.bleed_prob)) {
      // Bleed into one instance that touches the mask.
      std::vector<int> neighbours;
      for (int y = r.y0; y < r.y0 + r.h; ++y)
        for (int x = r.x0; x < r.x0 + r.w; ++x) {
          if (!r.get(x, y)) continue;
          for (int k = 0; k < 4; ++k) {
            const int nx = x + kDx[k], ny = y + kDy[k];
            if (nx < 0 || ny < 0 || nx >= W_ || ny >= H_ || r.get(nx, ny)) continue;
            const int l = ids_.at(nx, ny);
            if (l >= 0 && !in_subtree(l, i) && std::find(neighbours.begin(), neighbours.end(), l) == neighbours.end())
              neighbours.push_back(l);
          }
        }
      if (!neighbours.empty()) {
        const int victim = neighbours[static_cast<std::size_t>(rng.integer(0, static_cast<int>(neighbours.size()) - 1))];
        for (int step = 0; step < static_cast<int>(s_.bleed_pixels); ++step) {
          Region o = r;
          for (int y = r.y0; y < r.y0 + r.h; ++y)
            for (int x = r.x0; x < r.x0 + r.w; ++x) {
              if (o.get(x, y) || ids_.at(x, y) != victim) continue;
              for (int k = 0; k < 4; ++k)
                if (o.get(x + kDx[k], y + kDy[k])) r.set(x, y, true);
            }
        }
      }
    }
  }

  bool make_detection(int i, int j, Detection& d) {
    Rng rng(mix64(seed_, 3, static_cast<std::uint64_t>(i)));
    const InstanceInfo& info = inst_[static_cast<std::size_t>(i)];
    Region r = region_of(i, j, static_cast<int>(s_.bleed_pixels) + 2);
    const Region exact = r;
    mask_noise(i, r, rng);
    if (r.area() == 0) r = exact;
    PixelBox tight;
    for (int y = r.y0; y < r.y0 + r.h; ++y)
      for (int x = r.x0; x < r.x0 + r.w; ++x)
        if (r.get(x, y)) tight.add(x, y);
    double bx0 = tight.x0, by0 = tight.y0, bx1 = tight.x1 + 1, by1 = tight.y1 + 1;
    if (s_.box_jitter > 0) {
      const double bw = bx1 - bx0, bh = by1 - by0;
      bx0 = clamp01(bx0 + rng.normal(0, s_.box_jitter * bw), 0, W_);
      bx1 = clamp01(bx1 + rng.normal(0, s_.box_jitter * bw), 0, W_);
      by0 = clamp01(by0 + rng.normal(0, s_.box_jitter * bh), 0, H_);
      by1 = clamp01(by1 + rng.normal(0, s_.box_jitter * bh), 0, H_);
      if (bx1 - bx0 < 1 || by1 - by0 < 1) {
        bx0 = tight.x0, by0 = tight.y0, bx1 = tight.x1 + 1, by1 = tight.y1 + 1;
      }
    }
    // The segmenter is prompted with the box: the mask stays inside it.
    const int wx0 = static_cast<int>(std::floor(bx0)), wy0 = static_cast<int>(std::floor(by0));
    const int wx1 = static_cast<int>(std::ceil(bx1)), wy1 = static_cast<int>(std::ceil(by1));
    d.mask.x0 = wx0;
    d.mask.y0 = wy0;
    d.mask.width = wx1 - wx0;
    d.mask.height = wy1 - wy0;
    d.mask.bits.assign(static_cast<std::size_t>(d.mask.width) * d.mask.height, 0);
    for (int y = wy0; y < wy1; ++y)
      for (int x = wx0; x < wx1; ++x) d.mask.bits[static_cast<std::size_t>(y - wy0) * d.mask.width + (x - wx0)] = r.get(x, y);
    if (d.mask.area() == 0) return false;
    d.box = Eigen::Vector4d(bx0, by0, bx1, by1);
    // Label: canonical, a synonym, or a confusion.
    const LabelInfo& li = label_info(info.label);
    d.label = info.label;
    if (!li.confusions.empty() && rng.chance(s_.label_confusion))
      d.label = li.confusions[static_cast<std::size_t>(rng.integer(0, static_cast<int>(li.confusions.size()) - 1))];
    else if (li.synonyms.size() > 1 && rng.chance(s_.synonym_prob))
      d.label = li.synonyms[static_cast<std::size_t>(rng.integer(1, static_cast<int>(li.synonyms.size()) - 1))];
    d.role = info.role;
    if (rng.chance(s_.role_unknown)) d.role.reset();
    else if (rng.chance(s_.role_wrong)) d.role = static_cast<Role>((level(info.role) + rng.integer(1, 2)) % 3);
    d.score = clamp01(rng.normal(s_.score_mean, s_.score_sigma), 0.05, 1.0);
    return true;
  }

  void false_positives(SimulatedDetections& out) const {
    Rng rng(mix64(seed_, 4, 0));
    const int count = s_.fp_per_frame > 0 ? rng.poisson(s_.fp_per_frame) : 0;
    const auto& labels = known_labels();
    for (int k = 0; k < count; ++k) {
      const int cx = rng.integer(0, W_ - 1), cy = rng.integer(0, H_ - 1);
      const int hw = std::max(1, static_cast<int>(W_ * rng.uniform(0.03, 0.1)));
      const int hh = std::max(1, static_cast<int>(H_ * rng.uniform(0.03, 0.1)));
      const int leaf = ids_.at(cx, cy);
      const int x0 = std::max(0, cx - hw), x1 = std::min(W_, cx + hw), y0 = std::max(0, cy - hh), y1 = std::min(H_, cy + hh);
      Detection d;
      d.mask = Mask{x0, y0, x1 - x0, y1 - y0, std::vector<std::uint8_t>(static_cast<std::size_t>(x1 - x0) * (y1 - y0), 0)};
      PixelBox b;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          if (ids_.at(x, y) == leaf) {
            d.mask.bits[static_cast<std::size_t>(y - y0) * d.mask.width + (x - x0)] = 1;
            b.add(x, y);
          }
      const std::string label = labels[static_cast<std::size_t>(rng.integer(0, static_cast<int>(labels.size()) - 1))];
      const Role role = static_cast<Role>(rng.integer(0, 2));
      const double score = clamp01(rng.normal(s_.fp_score_mean, s_.fp_score_sigma), 0.05, 1.0);
      if (static_cast<double>(d.mask.area()) < std::max(1.0, s_.min_pixels)) continue;
      d.box = Eigen::Vector4d(b.x0, b.y0, b.x1 + 1, b.y1 + 1);
      d.label = label;
      d.role = role;
      d.score = score;
      out.detections.push_back(std::move(d));
      out.source.push_back(-1);
      out.merged_with.push_back(-1);
    }
  }

  int gt_parent(int i) const { return i >= 0 ? inst_[static_cast<std::size_t>(i)].parent : -1; }

  void edge_scores(SimulatedDetections& out) const {
    const std::size_t n = out.detections.size();
    auto sources = [&](std::size_t k) { return std::pair{out.source[k], out.merged_with[k]}; };
    auto covers = [&](std::size_t k, int inst) {
      return inst >= 0 && (out.source[k] == inst || out.merged_with[k] == inst);
    };
    auto near = [&](const Eigen::Vector4d& a, const Eigen::Vector4d& b, double m) {
      return a[0] < b[2] + m && b[0] - m < a[2] && a[1] < b[3] + m && b[1] - m < a[3];
    };
    struct Pair {
      std::size_t parent, child;
      int kind;  // 0 true, 1 ancestor, 2 false
      double score;
    };
    std::vector<Pair> pairs;
    for (std::size_t c = 0; c < n; ++c) {
      const Detection& dc = out.detections[c];
      if (!dc.role) continue;
      const auto [cs, cm] = sources(c);
      const int true_parent = gt_parent(cs), true_parent2 = gt_parent(cm);
      const bool remote_child = cs >= 0 && inst_[static_cast<std::size_t>(cs)].kind == EdgeKind::Remote;
      for (std::size_t p = 0; p < n; ++p) {
        const Detection& dp = out.detections[p];
        if (p == c || !dp.role || level(*dp.role) >= level(*dc.role)) continue;
        const bool overlapping = near(dp.box, dc.box, s_.edge_margin_pixels);
        const bool remote_candidate = remote_child && *dp.role == Role::Object;
        if (!overlapping && !remote_candidate) continue;
        int kind = 2;
        if (covers(p, true_parent) || covers(p, true_parent2)) kind = 0;
        else if (covers(p, gt_parent(true_parent)) || covers(p, gt_parent(true_parent2))) kind = 1;
        const double mean = kind == 0 ? s_.edge_true_mean : kind == 1 ? s_.edge_ancestor_mean : s_.edge_false_mean;
        Rng rng(mix64(seed_, 5, p * 100003u + c));
        pairs.push_back({p, c, kind, clamp01(rng.normal(mean, s_.edge_sigma), 0.02, 0.98)});
      }
    }
    // Viewpoint-dependent flips for units at the junction of two carriers.
    const Eigen::Vector3d fwd = pose_.block<3, 1>(0, 2);
    const double yaw = std::atan2(fwd.y(), fwd.x());
    for (Pair& t : pairs) {
      if (t.kind != 0 || s_.junction_flip <= 0) continue;
      const Detection& dc = out.detections[t.child];
      if (*dc.role != Role::Unit || !out.detections[t.parent].role || *out.detections[t.parent].role != Role::Carrier) continue;
      for (Pair& f : pairs) {
        if (f.child != t.child || f.kind != 2 || !out.detections[f.parent].role ||
            *out.detections[f.parent].role != Role::Carrier)
          continue;
        if (!near(out.detections[f.parent].box, dc.box, s_.junction_pixels)) continue;
        const double phase = static_cast<double>(mix64(static_cast<std::uint64_t>(out.source[t.child]) + 17u) % 6283) / 1000.0;
        const double p_flip = s_.junction_flip * (0.5 + 0.5 * std::sin(3.0 * yaw + phase));
        Rng rng(mix64(seed_, 6, t.child * 100003u + f.parent));
        if (rng.chance(p_flip)) std::swap(t.score, f.score);
        break;
      }
    }
    for (const Pair& t : pairs)
      out.edge_scores.push_back({out.detections[t.parent].id, out.detections[t.child].id, t.score});
  }

  const Image<std::int32_t>& ids_;
  const DepthImage& depth_;
  const std::vector<InstanceInfo>& inst_;
  const DetectorSettings& s_;
  std::uint64_t seed_;
  Eigen::Matrix4d pose_;
  int W_{0}, H_{0};
  std::vector<std::vector<int>> pixels_;
  std::vector<PixelBox> boxes_;
};

}  // namespace

SimulatedDetections simulate_detections(const DetectorInput& in, const DetectorSettings& s, std::uint64_t seed) {
  return Simulator(in, s, seed).run();
}

}  // namespace fsg::sim
