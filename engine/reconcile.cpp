#include "engine/reconcile.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace fsg {

namespace {

GridCell cell_of(const Eigen::Vector3f& p, double r) {
  return {static_cast<std::int64_t>(std::floor(double(p.x()) / r)), static_cast<std::int64_t>(std::floor(double(p.y()) / r)),
          static_cast<std::int64_t>(std::floor(double(p.z()) / r))};
}

double volume_or_floor(const Box3& b) {
  // Flat nodes (a door seen from the front) have almost no volume; a 1 mm
  // floor per axis keeps the growth ratio meaningful.
  const Eigen::Vector3d e = b.extent().cwiseMax(Eigen::Vector3d::Constant(0.001));
  return e.x() * e.y() * e.z();
}

// The surface a fused cloud covers: one point per voxel, voxel^2 each.
double surface_estimate(const MapNode& n) { return double(n.points.size()) * n.voxel * n.voxel; }

}  // namespace

double point_overlap(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b, double radius,
                     int max_points) {
  if (a.empty() || b.empty() || !(radius > 0)) return 0.0;
  // b's points by grid cell (radius wide) in a flat table: the cells hashed
  // into buckets, the points stored bucket by bucket (a counting sort), each
  // with its cell so a look-up takes exactly that cell's points. No hash map
  // of vectors (an allocation per cell: this was reconciliation's hot spot).
  // A point within the radius lies in one of the 27 cells around a's.
  struct Entry {
    GridCell cell;
    std::size_t index;
  };
  std::size_t buckets = 64;
  while (buckets < 2 * b.size()) buckets *= 2;
  const GridCellHash hash;
  thread_local std::vector<std::size_t> start;  // bucket h's entries: [start[h], start[h + 1])
  thread_local std::vector<Entry> entries;
  thread_local std::vector<GridCell> cells;
  start.assign(buckets + 1, 0);
  cells.resize(b.size());
  for (std::size_t j = 0; j < b.size(); ++j) {
    cells[j] = cell_of(b[j], radius);
    ++start[(hash(cells[j]) & (buckets - 1)) + 1];
  }
  for (std::size_t h = 0; h < buckets; ++h) start[h + 1] += start[h];
  entries.resize(b.size());
  {
    thread_local std::vector<std::size_t> fill;
    fill.assign(start.begin(), start.end() - 1);
    for (std::size_t j = 0; j < b.size(); ++j) entries[fill[hash(cells[j]) & (buckets - 1)]++] = {cells[j], j};
  }
  const std::size_t step = std::max<std::size_t>(1, a.size() / static_cast<std::size_t>(std::max(1, max_points)));
  const float r2 = static_cast<float>(radius * radius);
  std::size_t tested = 0, near = 0;
  for (std::size_t i = 0; i < a.size(); i += step) {
    ++tested;
    const GridCell k = cell_of(a[i], radius);
    bool found = false;
    for (int dx = -1; dx <= 1 && !found; ++dx)
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dz = -1; dz <= 1 && !found; ++dz) {
          const GridCell c{k.x + dx, k.y + dy, k.z + dz};
          const std::size_t h = hash(c) & (buckets - 1);
          for (std::size_t e = start[h]; e < start[h + 1] && !found; ++e)
            found = entries[e].cell == c && (a[i] - b[entries[e].index]).squaredNorm() <= r2;
        }
    near += found;
  }
  return double(near) / double(tested);
}

bool share_a_frame(const std::vector<FrameIndex>& a, const std::vector<FrameIndex>& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i] == b[j]) return true;
    if (a[i] < b[j]) ++i;
    else ++j;
  }
  return false;
}

double nested_fraction(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const double area_a = std::max(0.0, a[2] - a[0]) * std::max(0.0, a[3] - a[1]);
  const double area_b = std::max(0.0, b[2] - b[0]) * std::max(0.0, b[3] - b[1]);
  const double smaller = std::min(area_a, area_b);
  if (!(smaller > 0)) return 0.0;
  const double iw = std::min(a[2], b[2]) - std::max(a[0], b[0]);
  const double ih = std::min(a[3], b[3]) - std::max(a[1], b[1]);
  return iw > 0 && ih > 0 ? iw * ih / smaller : 0.0;
}

namespace {

// A node's 2D box in a frame it was matched in (directly or through a node it
// absorbed): its own detection's; else, with count_absorbed, the absorbed
// ones' union.
enum class Sighting { Own, AbsorbedOnly, Unknown };
Sighting box_in_frame(const MapNode& n, FrameIndex f, bool count_absorbed, Eigen::Vector4d& box) {
  const auto own = n.frame_boxes.find(f);
  const auto taken = n.absorbed_boxes.find(f);
  if (own != n.frame_boxes.end()) {
    box = own->second;
    if (count_absorbed && taken != n.absorbed_boxes.end()) box = box2d_union(box, taken->second);
    return Sighting::Own;
  }
  if (taken == n.absorbed_boxes.end()) return Sighting::Unknown;
  box = taken->second;
  return count_absorbed ? Sighting::Own : Sighting::AbsorbedOnly;
}

}  // namespace

SharedFrames shared_frames(const MapNode& a, const MapNode& b, double nested_share, bool count_absorbed) {
  SharedFrames out = SharedFrames::None;
  std::size_t i = 0, j = 0;
  while (i < a.frames.size() && j < b.frames.size()) {
    if (a.frames[i] < b.frames[j]) {
      ++i;
    } else if (b.frames[j] < a.frames[i]) {
      ++j;
    } else {
      const FrameIndex f = a.frames[i];
      ++i;
      ++j;
      Eigen::Vector4d ba, bb;
      const Sighting sa = box_in_frame(a, f, count_absorbed, ba);
      const Sighting sb = box_in_frame(b, f, count_absorbed, bb);
      // Only a detection it was matched to is a sighting of a node: a node
      // that took in a false positive seen beside the other's detection in
      // that frame did not see itself there (RedKitchen seed 4: a "kettle"
      // on cabinet run 2, absorbed by one of the run's nodes, kept it apart
      // from the other for good).
      if (sa == Sighting::AbsorbedOnly || sb == Sighting::AbsorbedOnly) continue;
      if (!(nested_share > 0) || sa == Sighting::Unknown || sb == Sighting::Unknown ||
          !(nested_fraction(ba, bb) >= nested_share))
        return SharedFrames::Apart;
      out = SharedFrames::Nested;
    }
  }
  return out;
}

Box3 quantile_box(const std::vector<Eigen::Vector3f>& points, double q, int max_points) {
  Box3 box;
  if (points.empty()) return box;
  if (!(q > 0)) {
    for (const auto& p : points) box.extend(p.cast<double>());
    return box;
  }
  const std::size_t step = std::max<std::size_t>(1, points.size() / static_cast<std::size_t>(std::max(1, max_points)));
  std::vector<float> v;
  v.reserve(points.size() / step + 1);
  const std::size_t n = (points.size() + step - 1) / step;
  const std::size_t lo = std::min(n - 1, static_cast<std::size_t>(std::floor(std::min(q, 0.5) * double(n - 1))));
  const std::size_t hi = n - 1 - lo;
  for (int axis = 0; axis < 3; ++axis) {
    v.clear();
    for (std::size_t i = 0; i < points.size(); i += step) v.push_back(points[i][axis]);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
    box.min[axis] = v[lo];
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(hi), v.end());
    box.max[axis] = v[hi];
  }
  return box;
}

double label_compatibility(const MapNode& a, const MapNode& b,
                           const std::function<double(const std::string&, const std::string&)>& J, double vote_share) {
  auto strong = [vote_share](const MapNode& n) {
    double total = 0;
    for (const auto& [l, v] : n.label_votes) total += v;
    std::vector<std::string> out;
    for (const auto& [l, v] : n.label_votes)
      if (total > 0 && v >= vote_share * total) out.push_back(l);
    if (out.empty()) out.push_back(n.label);
    return out;
  };
  double best = 0;
  for (const std::string& la : strong(a))
    for (const std::string& lb : strong(b)) best = std::max(best, la == lb ? 1.0 : J(la, lb));
  return best;
}

MergeEvidence merge_evidence(const MapNode& a, const MapNode& b,
                             const std::function<double(const std::string&, const std::string&)>& J,
                             const ReconcileConfig& c) {
  MergeEvidence e;
  e.same_role = a.role == b.role;
  // A carrier and a unit may be one part the front end named both ways (a
  // jar's lid seen as "lid" and as "cover"); objects stay objects.
  const bool cross = !e.same_role && c.cross_role && a.role != Role::Object && b.role != Role::Object;
  const SharedFrames shared = shared_frames(a, b, c.nested_share, c.count_absorbed_sightings);
  e.covisible = shared == SharedFrames::Apart;
  e.nested = shared == SharedFrames::Nested;
  if ((!e.same_role && !cross) || e.covisible) return e;
  e.label = label_compatibility(a, b, J, c.label_vote_share);
  if (e.label < c.min_label_similarity) return e;
  // Seen nested in one frame: one node may have taken a detection of the
  // thing around it (a door taken by a second node of its cabinet run), or
  // the two are a small thing on a large one (a mug on the table, its
  // points on the table's). Only a pair that may be one thing goes on to
  // the point tests: their own labels agree closely (not just some votes)
  // and their sizes are alike (a mug is far smaller than its table).
  if (e.nested) {
    if (!(a.label == b.label || J(a.label, b.label) >= c.nested_min_label_similarity)) return e;
    const double da = a.box.diagonal(), db = b.box.diagonal();
    if (!(std::min(da, db) >= c.nested_min_size_ratio * std::max(da, db))) return e;
  }
  // The smaller node is the one whose fused cloud covers less surface. The
  // point count alone says that only at equal voxels: a node whose cloud
  // outgrew fusion.max_points was re-voxelised coarser, and a whole table at
  // 10 mm holds fewer points than a close-up slice of it at 5 mm (the slice
  // then counted as "larger", its box as the growth reference, and the pair
  // failed the growth test unexamined).
  const double sa = surface_estimate(a), sb = surface_estimate(b);
  const bool a_smaller = sa < sb || (sa == sb && a.id > b.id);
  const MapNode& small = a_smaller ? a : b;
  const MapNode& large = a_smaller ? b : a;
  // Quantile boxes: a few points bled onto a chair under the table or across
  // a depth edge make a full box that no longer says where the thing is.
  // (Off, the nodes' own boxes: the same full boxes, without a pass over the points.)
  const bool quantiles = c.growth_quantile > 0;
  const int sample = 2 * std::max(1, c.max_points);
  const Box3 large_box = quantiles ? quantile_box(large.points, c.growth_quantile, sample) : large.box;
  Box3 u = large_box;
  u.extend(quantiles ? quantile_box(small.points, c.growth_quantile, sample) : small.box);
  e.growth = volume_or_floor(u) / volume_or_floor(large_box);
  // Stray points of the smaller node: a partial view whose mask bled onto a
  // chair under the table keeps nearly all its points on the table, yet a
  // few of them make its box reach 0.7 m down. Its box between the per-axis
  // stray_quantile tails says where the view is; the larger node's box, the
  // reference, stays as measured. (Only when the full boxes fail: the
  // quantile box lies inside the full one, so it can only lower the growth.)
  if (!quantiles && c.stray_quantile > 0 && e.growth > std::min(c.max_growth, c.max_mutual_growth)) {
    Box3 v = large_box;
    v.extend(quantile_box(small.points, c.stray_quantile, sample));
    e.growth = volume_or_floor(v) / volume_or_floor(large_box);
  }
  if (e.growth > std::max(c.max_growth, c.max_mutual_growth)) return e;
  // A thinned cloud keeps one point per voxel: a point lying on its surface
  // can be a voxel or more from the nearest one kept.
  const double radius = std::max(c.overlap_radius, c.overlap_voxels * std::max(small.voxel, large.voxel));
  e.containment = point_overlap(small.points, large.points, radius, c.max_points);
  e.reverse = point_overlap(large.points, small.points, radius, c.max_points);
  const bool mutual = e.containment >= c.min_mutual_overlap && e.reverse >= c.min_mutual_overlap;
  e.merge = cross ? mutual && e.growth <= c.max_growth
                  : (e.containment >= c.min_containment && e.growth <= c.max_growth) ||
                        (mutual && e.growth <= c.max_mutual_growth);
  return e;
}

bool views_of_one_thing(const MapNode& survivor, const MapNode& other,
                        const std::function<double(const std::string&, const std::string&)>& J,
                        const ReconcileConfig& c) {
  if (c.count_absorbed_sightings || survivor.label == other.label) return true;
  return J(survivor.label, other.label) >= c.sighting_min_label_similarity;
}

void order_merge_candidates(std::vector<MergeCandidate>& pairs) {
  std::sort(pairs.begin(), pairs.end(), [](const MergeCandidate& x, const MergeCandidate& y) {
    return x.strength != y.strength ? x.strength > y.strength : std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
}

bool first_survives(const MapNode& a, const MapNode& b) {
  return a.observations != b.observations ? a.observations > b.observations : a.id < b.id;
}

// ---- spatial hash ----

std::size_t GridCellHash::operator()(const GridCell& k) const {
  return std::hash<std::int64_t>()(k.x * 73856093 ^ k.y * 19349663 ^ k.z * 83492791);
}

std::int64_t SpatialHash::cell_count(const Box3& box) const {
  if (box.is_empty()) return 0;
  const auto lo = (box.min / cell_).array().floor().cast<std::int64_t>();
  const auto hi = (box.max / cell_).array().floor().cast<std::int64_t>();
  const auto n = (hi - lo + 1).cast<double>();
  return n.prod() > double(kMaxCells) ? kMaxCells + 1 : static_cast<std::int64_t>(n.prod());
}

template <class F>
void SpatialHash::cells(const Box3& box, F&& f) const {
  if (box.is_empty()) return;
  const auto lo = (box.min / cell_).array().floor().cast<std::int64_t>();
  const auto hi = (box.max / cell_).array().floor().cast<std::int64_t>();
  for (std::int64_t x = lo.x(); x <= hi.x(); ++x)
    for (std::int64_t y = lo.y(); y <= hi.y(); ++y)
      for (std::int64_t z = lo.z(); z <= hi.z(); ++z) f(GridCell{x, y, z});
}

void SpatialHash::set(NodeId id, const Box3& box) {
  erase(id);
  boxes_[id] = box;
  if (cell_count(box) > kMaxCells) large_.push_back(id);
  else cells(box, [&](const GridCell& k) { grid_[k].push_back(id); });
}

void SpatialHash::erase(NodeId id) {
  const auto it = boxes_.find(id);
  if (it == boxes_.end()) return;
  const auto large = std::find(large_.begin(), large_.end(), id);
  if (large != large_.end()) {
    large_.erase(large);
    boxes_.erase(it);
    return;
  }
  cells(it->second, [&](const GridCell& k) {
    auto g = grid_.find(k);
    if (g == grid_.end()) return;
    auto& v = g->second;
    v.erase(std::remove(v.begin(), v.end(), id), v.end());
    if (v.empty()) grid_.erase(g);
  });
  boxes_.erase(it);
}

std::vector<NodeId> SpatialHash::near(const Box3& box, double margin) const {
  std::vector<NodeId> out;
  if (box.is_empty()) return out;
  Box3 grown = box;
  grown.min.array() -= margin;
  grown.max.array() += margin;
  const auto look = [&](NodeId id) {
    if (boxes_overlap(boxes_.at(id), grown)) out.push_back(id);
  };
  if (cell_count(grown) > kMaxCells) {  // a huge query box: every node is a candidate
    for (const auto& [id, b] : boxes_) look(id);
  } else {
    cells(grown, [&](const GridCell& k) {
      const auto g = grid_.find(k);
      if (g != grid_.end())
        for (NodeId id : g->second) look(id);
    });
    for (NodeId id : large_) look(id);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void SpatialHash::clear() {
  grid_.clear();
  boxes_.clear();
  large_.clear();
}

}  // namespace fsg
