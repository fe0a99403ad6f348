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
      : ids_(*in.instance), depth_(*in.depth), inst_(*in.instances), s_(s), seed_(seed), pose_(in.camera_to_world),
        k_(in.intrinsics), seq_(in.sequence_seed), frame_(in.frame) {
    W_ = ids_.width;
    H_ = ids_.height;
  }

  SimulatedDetections run() {
    collect_pixels();
    view_geometry();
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
        const double p = mask_rate(static_cast<int>(a), s_.merge_prob);
        if (s_.mask_frames > 1) {
          if (!block_rng(seq_, 20, a * n + b, frame_, s_.mask_frames).chance(p)) continue;
        } else {
          Rng rng(mix64(seed_, 2, a * n + b));
          if (!rng.chance(p)) continue;
        }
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
      out.phantom_of.push_back(-1);
    }
    false_positives(out);
    persistent_false_positives(out);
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

  // Per instance: the mean |cos| between the viewing ray and the surface
  // (normals from the depth of neighbouring pixels of the same leaf) and the
  // azimuth (degrees) of the direction from the camera to the centroid of its
  // visible points. Only when a mode needs them (v1 output does not change).
  void view_geometry() {
    const std::size_t n = inst_.size();
    cos_.assign(n, 1.0);
    azimuth_.assign(n, 0.0);
    const Eigen::Vector3d fwd = pose_.block<3, 1>(0, 2);
    const double yaw = std::atan2(fwd.y(), fwd.x()) * 180.0 / M_PI;
    std::fill(azimuth_.begin(), azimuth_.end(), yaw);
    const bool need_angle = s_.mask_grazing_gain > 0, need_view = s_.view_degrees > 0 || s_.part_object_confusion > 0;
    if (!k_ || (!need_angle && !need_view)) return;
    auto point = [&](int x, int y) {
      const double z = depth_.at(x, y);
      return Eigen::Vector3d((x - k_->cx) / k_->fx * z, (y - k_->cy) / k_->fy * z, z);
    };
    std::vector<double> cos_sum(n, 0), cos_n(n, 0);
    std::vector<Eigen::Vector3d> sum(n, Eigen::Vector3d::Zero());
    std::vector<double> count(n, 0);
    for (int y = 0; y < H_; ++y)
      for (int x = 0; x < W_; ++x) {
        const int leaf = ids_.at(x, y);
        if (leaf < 0 || static_cast<std::size_t>(leaf) >= n || depth_.at(x, y) <= 0) continue;
        const Eigen::Vector3d p = point(x, y);
        double c = -1;
        if (x + 1 < W_ && y + 1 < H_ && ids_.at(x + 1, y) == leaf && ids_.at(x, y + 1) == leaf && depth_.at(x + 1, y) > 0 &&
            depth_.at(x, y + 1) > 0 && std::abs(depth_.at(x + 1, y) - depth_.at(x, y)) < 0.05 &&
            std::abs(depth_.at(x, y + 1) - depth_.at(x, y)) < 0.05) {
          const Eigen::Vector3d nrm = (point(x + 1, y) - p).cross(point(x, y + 1) - p);
          if (nrm.norm() > 0) c = std::abs(nrm.normalized().dot(p.normalized()));
        }
        for (int g = leaf; g >= 0 && static_cast<std::size_t>(g) < n;
             g = inst_[static_cast<std::size_t>(g)].kind == EdgeKind::Part ? inst_[static_cast<std::size_t>(g)].parent : -1) {
          const auto gi = static_cast<std::size_t>(g);
          sum[gi] += p;
          count[gi] += 1;
          if (c >= 0) cos_sum[gi] += c, cos_n[gi] += 1;
        }
      }
    const Eigen::Matrix3d r = pose_.topLeftCorner<3, 3>();
    for (std::size_t i = 0; i < n; ++i) {
      if (cos_n[i] > 0) cos_[i] = cos_sum[i] / cos_n[i];
      if (count[i] > 0) {
        const Eigen::Vector3d d = r * (sum[i] / count[i]);  // camera -> centroid, in world axes
        azimuth_[i] = std::atan2(d.y(), d.x()) * 180.0 / M_PI;
      }
    }
  }

  // A segmenter error rate for instance i: higher for small and for grazing views.
  double mask_rate(int i, double p) const {
    if (p <= 0) return 0;
    const double area = static_cast<double>(pixels_[static_cast<std::size_t>(i)].size()) / (static_cast<double>(W_) * H_);
    double f = 1.0;
    if (s_.mask_small_gain > 0 && s_.small_area > 0) f *= 1.0 + s_.mask_small_gain * std::exp(-area / s_.small_area);
    if (s_.mask_grazing_gain > 0) f *= 1.0 + s_.mask_grazing_gain * (1.0 - cos_[static_cast<std::size_t>(i)]);
    return std::min(1.0, p * f);
  }

  // A segmenter decision for instance i: held for blocks of mask_frames frames
  // when that is > 1, else drawn from the frame's stream.
  bool mask_decision(std::uint64_t stream, int i, double p, Rng& frame_rng) const {
    if (s_.mask_frames > 1) return block_rng(seq_, stream, static_cast<std::uint64_t>(i), frame_, s_.mask_frames).chance(p);
    return frame_rng.chance(p);
  }

  // The instance's visible pixels split by occluders: its 4-connected pieces.
  std::vector<std::vector<int>> pieces(int i) const {
    const auto& px = pixels_[static_cast<std::size_t>(i)];
    std::map<int, int> index;  // pixel -> piece
    std::vector<std::vector<int>> out;
    std::vector<char> member(static_cast<std::size_t>(W_) * H_, 0);
    for (int p : px) member[static_cast<std::size_t>(p)] = 1;
    std::vector<char> seen(static_cast<std::size_t>(W_) * H_, 0);
    for (int p0 : px) {
      if (seen[static_cast<std::size_t>(p0)]) continue;
      std::vector<int> piece{p0};
      seen[static_cast<std::size_t>(p0)] = 1;
      for (std::size_t k = 0; k < piece.size(); ++k) {
        const int x = piece[k] % W_, y = piece[k] / W_;
        for (int d = 0; d < 4; ++d) {
          const int nx = x + kDx[d], ny = y + kDy[d];
          if (nx < 0 || ny < 0 || nx >= W_ || ny >= H_) continue;
          const int q = ny * W_ + nx;
          if (member[static_cast<std::size_t>(q)] && !seen[static_cast<std::size_t>(q)]) {
            seen[static_cast<std::size_t>(q)] = 1;
            piece.push_back(q);
          }
        }
      }
      out.push_back(std::move(piece));
    }
    return out;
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
    if (s_.bleed_prob > 0 && mask_decision(22, i, mask_rate(i, s_.bleed_prob), rng)) {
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

  // Partial masks at occlusions and carriers whose masks leave out their
  // units (realistic profile; each decision from its own stream).
  void segmenter_failures(int i, Region& r) const {
    Rng rng(mix64(seed_, 21, static_cast<std::uint64_t>(i)));
    if (s_.partial_occluded > 0) {
      auto ps = pieces(i);
      if (ps.size() >= 2 && mask_decision(23, i, mask_rate(i, s_.partial_occluded), rng)) {
        std::size_t best = 0;
        for (std::size_t k = 1; k < ps.size(); ++k)
          if (ps[k].size() > ps[best].size()) best = k;
        std::fill(r.bits.begin(), r.bits.end(), 0);
        for (int p : ps[best]) r.set(p % W_, p / W_, true);
      }
    }
    const Role role = inst_[static_cast<std::size_t>(i)].role;
    if (s_.unit_holes > 0 && role != Role::Unit && mask_decision(24, i, mask_rate(i, s_.unit_holes), rng)) {
      const Region before = r;
      for (int p : pixels_[static_cast<std::size_t>(i)]) {
        const int leaf = ids_.at(p % W_, p / W_);
        bool unit = false;  // the leaf is (part of) a unit below i
        for (int g = leaf; g >= 0 && g != i; g = inst_[static_cast<std::size_t>(g)].kind == EdgeKind::Part ? inst_[static_cast<std::size_t>(g)].parent : -1)
          unit |= inst_[static_cast<std::size_t>(g)].role == Role::Unit;
        if (unit) r.set(p % W_, p / W_, false);
      }
      if (r.area() == 0) r = before;  // only its units are in view: the mask is theirs
    }
  }

  // The open-vocabulary label of the realistic profile: one of the
  // instance's labels held for blocks of label_frames frames (a confusion, a
  // hypernym, a synonym or the canonical label), then per-frame flicker.
  std::string persistent_label(int i) const {
    const LabelInfo& li = label_info(inst_[static_cast<std::size_t>(i)].label);
    const std::string& hyper = hypernym_of(li.canonical);
    Rng b = block_rng(seq_, 25, static_cast<std::uint64_t>(i), frame_, s_.label_frames);
    const double u = b.uniform();
    std::string label = li.canonical;
    if (u < s_.label_confusion) {
      if (!li.confusions.empty())
        label = li.confusions[static_cast<std::size_t>(b.integer(0, static_cast<int>(li.confusions.size()) - 1))];
    } else if (u < s_.label_confusion + s_.label_hypernym) {
      if (!hyper.empty()) label = hyper;
    } else if (u < s_.label_confusion + s_.label_hypernym + s_.synonym_prob) {
      if (li.synonyms.size() > 1)
        label = li.synonyms[static_cast<std::size_t>(b.integer(1, static_cast<int>(li.synonyms.size()) - 1))];
    }
    if (s_.label_flicker > 0) {
      Rng f(mix64(seed_, 26, static_cast<std::uint64_t>(i)));
      if (f.chance(s_.label_flicker)) {
        std::vector<std::string> others;
        for (const auto& v : {li.synonyms, li.confusions, std::vector<std::string>{hyper}})
          for (const std::string& l : v)
            if (!l.empty() && l != label && std::find(others.begin(), others.end(), l) == others.end()) others.push_back(l);
        if (!others.empty()) label = others[static_cast<std::size_t>(f.integer(0, static_cast<int>(others.size()) - 1))];
      }
    }
    return label;
  }

  // A part reported as an object, from some viewing directions: held over
  // bins of view_degrees of the direction to it (per frame when 0).
  bool part_seen_as_object(int i) const {
    const InstanceInfo& info = inst_[static_cast<std::size_t>(i)];
    if (s_.part_object_confusion <= 0 || info.role != Role::Carrier || info.kind != EdgeKind::Part || info.parent < 0)
      return false;
    if (s_.view_degrees > 0)
      return block_rng(seq_, 28, static_cast<std::uint64_t>(i), azimuth_[static_cast<std::size_t>(i)], s_.view_degrees)
          .chance(s_.part_object_confusion);
    Rng rng(mix64(seed_, 28, static_cast<std::uint64_t>(i)));
    return rng.chance(s_.part_object_confusion);
  }

  bool make_detection(int i, int j, Detection& d) {
    Rng rng(mix64(seed_, 3, static_cast<std::uint64_t>(i)));
    const InstanceInfo& info = inst_[static_cast<std::size_t>(i)];
    Region r = region_of(i, j, static_cast<int>(s_.bleed_pixels) + 2);
    if (j < 0) segmenter_failures(i, r);
    const Region exact = r;
    mask_noise(i, r, rng);
    if (r.area() == 0) r = exact;
    PixelBox tight;
    for (int y = r.y0; y < r.y0 + r.h; ++y)
      for (int x = r.x0; x < r.x0 + r.w; ++x)
        if (r.get(x, y)) tight.add(x, y);
    if (tight.x1 < 0) return false;  // nothing left to detect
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
    if (s_.label_frames > 1)
      d.label = persistent_label(i);
    else if (!li.confusions.empty() && rng.chance(s_.label_confusion))
      d.label = li.confusions[static_cast<std::size_t>(rng.integer(0, static_cast<int>(li.confusions.size()) - 1))];
    else if (li.synonyms.size() > 1 && rng.chance(s_.synonym_prob))
      d.label = li.synonyms[static_cast<std::size_t>(rng.integer(1, static_cast<int>(li.synonyms.size()) - 1))];
    d.role = info.role;
    if (rng.chance(s_.role_unknown)) d.role.reset();
    else if (rng.chance(s_.role_wrong)) d.role = static_cast<Role>((level(info.role) + rng.integer(1, 2)) % 3);
    else if (part_seen_as_object(i)) d.role = Role::Object;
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
      push_false_positive(out, std::move(d), b, label, role, score, -1);
    }
  }

  // A phantom that stays: per instance and block of fp_frames frames, with
  // probability fp_persistent, a detection of a fixed piece of the instance's
  // visible box (relative coordinates, so it moves with the instance from
  // view to view) with one wrong label and role for the whole block.
  void persistent_false_positives(SimulatedDetections& out) const {
    if (s_.fp_persistent <= 0) return;
    const auto& labels = known_labels();
    for (std::size_t i = 0; i < inst_.size(); ++i) {
      if (pixels_[i].size() < std::max(1.0, s_.min_pixels)) continue;
      Rng rng = block_rng(seq_, 27, i, frame_, s_.fp_frames);
      if (!rng.chance(s_.fp_persistent)) continue;
      const double u0 = rng.uniform(0, 0.6), v0 = rng.uniform(0, 0.6);
      const double du = rng.uniform(0.25, 0.4), dv = rng.uniform(0.25, 0.4);
      auto li = static_cast<std::size_t>(rng.integer(0, static_cast<int>(labels.size()) - 1));
      if (labels[li] == inst_[i].label) li = (li + 1) % labels.size();  // a wrong label
      const std::string& label = labels[li];
      const Role role = static_cast<Role>(rng.integer(0, 2));
      const double score = clamp01(rng.normal(s_.fp_score_mean, s_.fp_score_sigma), 0.05, 1.0);
      const PixelBox& b = boxes_[i];
      const int bw = b.x1 - b.x0 + 1, bh = b.y1 - b.y0 + 1;
      const int x0 = b.x0 + static_cast<int>(u0 * bw), y0 = b.y0 + static_cast<int>(v0 * bh);
      const int x1 = std::min(b.x1 + 1, x0 + std::max(1, static_cast<int>(du * bw)));
      const int y1 = std::min(b.y1 + 1, y0 + std::max(1, static_cast<int>(dv * bh)));
      Detection d;
      d.mask = Mask{x0, y0, x1 - x0, y1 - y0, std::vector<std::uint8_t>(static_cast<std::size_t>(x1 - x0) * (y1 - y0), 0)};
      PixelBox pb;
      for (int p : pixels_[i]) {
        const int x = p % W_, y = p / W_;
        if (x < x0 || y < y0 || x >= x1 || y >= y1) continue;
        d.mask.bits[static_cast<std::size_t>(y - y0) * d.mask.width + (x - x0)] = 1;
        pb.add(x, y);
      }
      push_false_positive(out, std::move(d), pb, label, role, score, static_cast<int>(i));
    }
  }

  // A false positive's mask is filled; too small a one is dropped (the rng
  // draws before this are the same either way, so the sequence stays seeded).
  void push_false_positive(SimulatedDetections& out, Detection d, const PixelBox& b, const std::string& label,
                           Role role, double score, int phantom_of) const {
    if (static_cast<double>(d.mask.area()) < std::max(1.0, s_.min_pixels)) return;
    d.box = Eigen::Vector4d(b.x0, b.y0, b.x1 + 1, b.y1 + 1);
    d.label = label;
    d.role = role;
    d.score = score;
    out.detections.push_back(std::move(d));
    out.source.push_back(-1);
    out.merged_with.push_back(-1);
    out.phantom_of.push_back(phantom_of);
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
        bool flip = false;
        if (s_.view_degrees > 0) {  // held over bins of the direction to the unit
          const int unit = out.source[t.child];
          const std::uint64_t key = static_cast<std::uint64_t>(unit) * 100003u + static_cast<std::uint64_t>(out.source[f.parent] + 1);
          flip = block_rng(seq_, 29, key, unit >= 0 ? azimuth_[static_cast<std::size_t>(unit)] : 0.0, s_.view_degrees).chance(p_flip);
        } else {
          Rng rng(mix64(seed_, 6, t.child * 100003u + f.parent));
          flip = rng.chance(p_flip);
        }
        if (flip) std::swap(t.score, f.score);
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
  const CameraIntrinsics* k_;
  std::uint64_t seq_;
  int frame_;
  int W_{0}, H_{0};
  std::vector<double> cos_, azimuth_;
  std::vector<std::vector<int>> pixels_;
  std::vector<PixelBox> boxes_;
};

}  // namespace

SimulatedDetections simulate_detections(const DetectorInput& in, const DetectorSettings& s, std::uint64_t seed) {
  return Simulator(in, s, seed).run();
}

}  // namespace fsg::sim
