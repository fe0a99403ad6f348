#include "engine/node_fusion.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>

namespace fsg {

namespace {

std::uint64_t voxel_key(const Eigen::Vector3f& p, double voxel) {
  // 21 bits per axis (+-1 048 576 voxels: +-5 km at 5 mm).
  auto q = [&](float x) {
    const auto k = static_cast<std::int64_t>(std::floor(double(x) / voxel)) + (1 << 20);
    return static_cast<std::uint64_t>(k) & 0x1FFFFFu;
  };
  return (q(p.x()) << 42) | (q(p.y()) << 21) | q(p.z());
}

void add_points(MapNode& n, const std::vector<Eigen::Vector3f>& points, const std::vector<Rgb>& colors) {
  const bool colour = !colors.empty() && (n.points.empty() || !n.colors.empty());
  if (!colour) n.colors.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!n.voxel_keys.insert(voxel_key(points[i], n.voxel))) continue;
    n.points.push_back(points[i]);
    if (colour) n.colors.push_back(colors[i]);
  }
}

void cap_points(MapNode& n, const FusionConfig& c) {
  while (static_cast<int>(n.points.size()) > c.max_points) {
    n.voxel *= 2.0;
    std::vector<Eigen::Vector3f> pts;
    std::vector<Rgb> cols;
    pts.swap(n.points);
    cols.swap(n.colors);
    n.voxel_keys.clear();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!n.voxel_keys.insert(voxel_key(pts[i], n.voxel))) continue;
      n.points.push_back(pts[i]);
      if (!cols.empty()) n.colors.push_back(cols[i]);
    }
  }
}

void refresh_geometry(MapNode& n) {
  n.centroid = median_point(n.points);
  n.box = Box3{};
  for (const auto& p : n.points) n.box.extend(p.cast<double>());
  n.geometry_current = true;
}

// After points were only appended from index `first` on (no re-voxelisation):
// the same centroid and box as refresh_geometry, without recomputing what the
// unchanged points give (the box extended over the new points in the same
// order is the box of all of them; no new point leaves the median as it was).
void refresh_after_append(MapNode& n, std::size_t first) {
  if (!n.geometry_current) return refresh_geometry(n);
  if (first == n.points.size()) return;
  n.centroid = median_point(n.points);
  for (std::size_t i = first; i < n.points.size(); ++i) n.box.extend(n.points[i].cast<double>());
}

void pick_label(MapNode& n) {
  double best = -1;
  for (const auto& [l, v] : n.label_votes)
    if (v > best) {  // map order breaks ties: the alphabetically first label
      best = v;
      n.label = l;
    }
}

}  // namespace

std::string choose_label(const std::map<std::string, double>& votes,
                         const std::function<std::string(const std::string&)>& key, double known_share,
                         const std::function<double(const std::string&, const std::string&)>& J,
                         double pool_similarity,
                         const std::function<std::set<std::string>(const std::string&)>& part_word_names) {
  if (votes.size() == 1) return votes.begin()->first;  // every rule below gives it (most nodes, most frames)
  struct Group {
    double total{0};
    std::string best;
    double best_votes{-1};
    bool known{false};
    std::vector<std::string> labels;
  };
  std::map<std::string, Group> by_key;  // by key (unknown labels: "?" + label)
  double total = 0;
  for (const auto& [l, v] : votes) {  // alphabetical: the first of tied labels stays best
    const std::string k = key ? key(l) : std::string();
    Group& g = by_key[k.empty() ? "?" + l : k];
    g.known = !k.empty();
    g.total += v;
    g.labels.push_back(l);
    if (v > g.best_votes) {
      g.best_votes = v;
      g.best = l;
    }
    total += v;
  }
  // A part word ("hardware": a handle or a knob) names no type: its votes go
  // to the most voted group of a type it names, when there is one.
  if (part_word_names)
    for (auto it = by_key.begin(); it != by_key.end();) {
      Group& g = it->second;
      Group* target = nullptr;
      if (!g.known && g.labels.size() == 1)
        for (const std::string& type : part_word_names(g.labels.front())) {
          const auto t = by_key.find(type);
          if (t != by_key.end() && t->second.known && (!target || t->second.total > target->total))
            target = &t->second;
        }
      if (!target) {
        ++it;
        continue;
      }
      target->total += g.total;
      it = by_key.erase(it);
    }
  std::vector<Group> groups;
  groups.reserve(by_key.size());
  for (auto& [k, g] : by_key) groups.push_back(std::move(g));
  const std::size_t n = groups.size();
  if (n == 0) return std::string();

  // Which groups name one thing: some label of each within pool_similarity.
  // Only the kMaxPooledGroups most voted groups take part (a node a front end
  // named in many ways costs at most that many squared J tests per fusion;
  // the hard suite's nodes have at most 7 labels).
  constexpr std::size_t kMaxPooledGroups = 16;
  std::vector<char> pooled(n, 1);
  if (n > kMaxPooledGroups) {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return groups[a].total > groups[b].total; });
    for (std::size_t r = kMaxPooledGroups; r < n; ++r) pooled[order[r]] = 0;
  }
  std::vector<std::vector<char>> link(n, std::vector<char>(n, 0));
  if (J && pool_similarity > 0)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n && pooled[i]; ++j) {
        if (!pooled[j]) continue;
        for (const auto& x : groups[i].labels) {
          for (const auto& y : groups[j].labels)
            if (J(x, y) > pool_similarity) {
              link[i][j] = link[j][i] = 1;
              break;
            }
          if (link[i][j]) break;
        }
      }
  // A generic name (a hypernym: "furniture" near both "cabinet" and
  // "dresser", which are not near each other) links to nobody: it would chain
  // different things. Without it every link's ends share all their
  // neighbours, so the linked groups fall into cliques: clusters.
  std::vector<char> generic(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = 0; a < n && !generic[i]; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        if (link[i][a] && link[i][b] && !link[a][b]) {
          generic[i] = 1;
          break;
        }
  std::vector<std::size_t> cluster(n);
  for (std::size_t i = 0; i < n; ++i) {
    cluster[i] = i;
    if (generic[i]) continue;
    for (std::size_t j = 0; j < i; ++j)
      if (link[i][j] && !generic[j]) {
        cluster[i] = cluster[j];
        break;
      }
  }
  // Per cluster: total votes, the best group, the best known group.
  struct Cluster {
    double total{0};
    const Group* best{nullptr};
    const Group* best_known{nullptr};
  };
  std::vector<Cluster> clusters(n);
  for (std::size_t i = 0; i < n; ++i) {
    Cluster& c = clusters[cluster[i]];
    const Group& g = groups[i];
    c.total += g.total;
    if (!c.best || g.total > c.best->total) c.best = &g;
    if (g.known && (!c.best_known || g.total > c.best_known->total)) c.best_known = &g;
  }
  // A cluster whose best known group holds known_share of all votes may be
  // chosen for it (a label the map can reason about), else the largest.
  const Cluster* chosen = nullptr;
  const Cluster* chosen_known = nullptr;
  for (const auto& c : clusters) {
    if (!c.best) continue;
    if (!chosen || c.total > chosen->total) chosen = &c;
    if (c.best_known && c.best_known->total >= known_share * total &&
        (!chosen_known || c.total > chosen_known->total))
      chosen_known = &c;
  }
  return chosen_known ? chosen_known->best_known->best : chosen->best->best;
}

void set_existence(MapNode& n, FrameIndex frame, double evidence) {
  auto [it, fresh] = n.existence.emplace(frame, evidence);
  if (!fresh) {
    n.existence_sum -= it->second;
    it->second = evidence;
  }
  n.existence_sum += evidence;
}

void MapNode::reindex() {
  voxel_keys.clear();
  for (const auto& p : points) voxel_keys.insert(voxel_key(p, voxel));
}

MapNode make_node(NodeId id, Role role, const std::string& label, double score, const LiftedMask& lifted,
                  FrameIndex frame, const FusionConfig& config) {
  MapNode n;
  n.id = id;
  n.role = role;
  n.voxel = config.voxel_size;
  n.first_frame = frame;
  fuse(n, label, score, lifted, frame, config);
  return n;
}

void fuse(MapNode& n, const std::string& label, double score, const LiftedMask& lifted, FrameIndex frame,
          const FusionConfig& config) {
  const std::size_t before = n.points.size();
  const double voxel = n.voxel;
  add_points(n, lifted.points, lifted.colors);
  cap_points(n, config);
  if (n.voxel == voxel) refresh_after_append(n, before);
  else refresh_geometry(n);
  if (!lifted.histogram.empty()) {
    if (n.histogram.empty()) {
      n.histogram = lifted.histogram;
    } else {
      double n2 = 0;
      for (std::size_t i = 0; i < n.histogram.size() && i < lifted.histogram.size(); ++i) {
        n.histogram[i] = static_cast<float>(config.histogram_keep * n.histogram[i] +
                                            (1.0 - config.histogram_keep) * lifted.histogram[i]);
        n2 += double(n.histogram[i]) * n.histogram[i];
      }
      if (n2 > 0)
        for (float& x : n.histogram) x = static_cast<float>(x / std::sqrt(n2));
    }
  }
  n.label_votes[label] += score;
  pick_label(n);
  n.score_sum += score;
  n.observations += 1;
  n.last_frame = frame;
  if (n.frames.empty() || n.frames.back() < frame) n.frames.push_back(frame);
}

Eigen::Vector4d box2d_union(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return Eigen::Vector4d(std::min(a[0], b[0]), std::min(a[1], b[1]), std::max(a[2], b[2]), std::max(a[3], b[3]));
}

void absorb(MapNode& s, MapNode& o, const FusionConfig& config, bool sightings) {
  // The coarser voxel of the two, so the survivor's cloud stays within its cap.
  if (o.voxel > s.voxel) {
    s.voxel = o.voxel;
    s.reindex();
  }
  add_points(s, o.points, o.colors);
  cap_points(s, config);
  refresh_geometry(s);
  if (s.histogram.empty()) {
    s.histogram = o.histogram;
  } else if (!o.histogram.empty() && o.histogram.size() == s.histogram.size()) {
    const double ws = double(s.observations), wo = double(o.observations);
    double n2 = 0;
    for (std::size_t i = 0; i < s.histogram.size(); ++i) {
      s.histogram[i] = static_cast<float>((ws * s.histogram[i] + wo * o.histogram[i]) / std::max(1.0, ws + wo));
      n2 += double(s.histogram[i]) * s.histogram[i];
    }
    if (n2 > 0)
      for (float& x : s.histogram) x = static_cast<float>(x / std::sqrt(n2));
  }
  for (const auto& [l, v] : o.label_votes) s.label_votes[l] += v;
  pick_label(s);
  s.score_sum += o.score_sum;
  s.observations += o.observations;
  s.first_frame = std::min(s.first_frame, o.first_frame);
  s.last_frame = std::max(s.last_frame, o.last_frame);
  std::vector<FrameIndex> frames;
  std::set_union(s.frames.begin(), s.frames.end(), o.frames.begin(), o.frames.end(), std::back_inserter(frames));
  s.frames = std::move(frames);
  // Per frame, the union of the two nodes' boxes.
  const auto unite = [](std::map<FrameIndex, Eigen::Vector4d>& to, const std::map<FrameIndex, Eigen::Vector4d>& from) {
    for (const auto& [f, b] : from) {
      auto [it, fresh] = to.emplace(f, b);
      if (!fresh) it->second = box2d_union(it->second, b);
    }
  };
  unite(sightings ? s.frame_boxes : s.absorbed_boxes, o.frame_boxes);
  unite(s.absorbed_boxes, o.absorbed_boxes);
  merge_evidence(s.existence, o.existence);
  for (const auto& [f, a] : o.mask_sizes) {
    auto [it, fresh] = s.mask_sizes.emplace(f, a);
    if (!fresh) it->second = std::max(it->second, a);
  }
  s.existence_sum = 0;
  for (const auto& [frame, w] : s.existence) s.existence_sum += w;
  o.merged_into = s.id;
  o.points.clear();
  o.points.shrink_to_fit();
  o.colors.clear();
  o.colors.shrink_to_fit();
  o.voxel_keys.release();
}

std::size_t split_points(MapNode& from, MapNode& to, const std::function<bool(const Eigen::Vector3f&)>& moves,
                         const FusionConfig& config) {
  std::vector<Eigen::Vector3f> keep, go;
  std::vector<Rgb> keep_rgb, go_rgb;
  const bool colour = from.colors.size() == from.points.size() && !from.colors.empty();
  for (std::size_t i = 0; i < from.points.size(); ++i) {
    const bool m = moves(from.points[i]);
    (m ? go : keep).push_back(from.points[i]);
    if (colour) (m ? go_rgb : keep_rgb).push_back(from.colors[i]);
  }
  if (go.empty()) return 0;
  from.points = std::move(keep);
  from.colors = std::move(keep_rgb);
  from.reindex();
  refresh_geometry(from);
  add_points(to, go, go_rgb);
  cap_points(to, config);
  refresh_geometry(to);
  return go.size();
}

}  // namespace fsg
