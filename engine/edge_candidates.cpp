#include "engine/edge_candidates.h"

#include <algorithm>
#include <map>
#include <vector>

namespace fsg {

double camc(const Mask& fine, const Mask& object, int dilation) {
  const std::size_t nf = fine.area();
  if (nf == 0) return 0.0;
  const int r = std::max(0, dilation / 2);
  if (fine.x0 + fine.width <= object.x0 - r || object.x0 + object.width + r <= fine.x0 ||
      fine.y0 + fine.height <= object.y0 - r || object.y0 + object.height + r <= fine.y0)
    return 0.0;  // windows apart: nothing of M_f can be inside
  // Dilate the object mask only over the fine mask's window (plus nothing
  // else is needed): separable max filter, rows then columns.
  const int W = fine.width, H = fine.height;
  // Row pass over the window widened by r rows above and below: a window
  // pixel is set when the object has a pixel within r columns of it on that
  // row, found from the row's running count of object pixels (one pass per
  // row instead of 2r+1 look-ups per pixel).
  const int H2 = H + 2 * r;
  thread_local std::vector<std::uint8_t> rows;
  thread_local std::vector<int> count;  // count[k]: object pixels among the row's first k columns
  rows.assign(static_cast<std::size_t>(W) * H2, 0);
  count.resize(static_cast<std::size_t>(W) + 2 * r + 1);
  const int cx0 = std::max(fine.x0 - r, object.x0), cx1 = std::min(fine.x0 + W + r, object.x0 + object.width);
  for (int j = 0; j < H2 && cx0 < cx1; ++j) {
    const int y = fine.y0 - r + j;
    if (y < object.y0 || y >= object.y0 + object.height) continue;
    const std::uint8_t* orow = object.bits.data() + static_cast<std::size_t>(y - object.y0) * object.width;
    int n = 0;
    count[0] = 0;
    for (int k = 0; k < W + 2 * r; ++k) {
      const int x = fine.x0 - r + k;
      n += x >= cx0 && x < cx1 && orow[x - object.x0] != 0;
      count[static_cast<std::size_t>(k) + 1] = n;
    }
    std::uint8_t* out = rows.data() + static_cast<std::size_t>(j) * W;
    for (int i = 0; i < W; ++i) out[i] = count[static_cast<std::size_t>(i) + 2 * r + 1] != count[static_cast<std::size_t>(i)];
  }
  std::size_t inside = 0;
  for (int j = 0; j < H; ++j) {
    for (int i = 0; i < W; ++i) {
      if (!fine.bits[static_cast<std::size_t>(j) * W + i]) continue;
      bool hit = false;
      for (int dy = 0; dy <= 2 * r && !hit; ++dy) hit = rows[static_cast<std::size_t>(j + dy) * W + i] != 0;
      inside += hit;
    }
  }
  return double(inside) / double(nf);
}

Mask silhouette(const Mask& container, int dilation) {
  const int r = std::max(0, dilation / 2);
  Mask out;
  if (container.width <= 0 || container.height <= 0) return out;
  out.x0 = container.x0 - r;
  out.y0 = container.y0 - r;
  out.width = container.width + 2 * r;
  out.height = container.height + 2 * r;
  const int W = out.width, H = out.height, cw = container.width, ch = container.height;
  // Dilation, separable: rows then columns, each from running counts (a
  // pixel is set when its row (column) window of 2r+1 holds a set pixel),
  // one pass per row and per column instead of 2r+1 look-ups per pixel.
  // Row pass: window row y + r is container row y, window column x covers
  // container columns x - 2r .. x.
  thread_local std::vector<std::uint8_t> rows;
  thread_local std::vector<int> count;
  rows.assign(static_cast<std::size_t>(W) * H, 0);
  count.assign(static_cast<std::size_t>(cw) + 1, 0);
  for (int y = 0; y < ch; ++y) {
    const std::uint8_t* crow = container.bits.data() + static_cast<std::size_t>(y) * cw;
    for (int x = 0; x < cw; ++x) count[static_cast<std::size_t>(x) + 1] = count[static_cast<std::size_t>(x)] + (crow[x] != 0);
    std::uint8_t* row = rows.data() + static_cast<std::size_t>(y + r) * W;
    for (int x = 0; x < W; ++x) {
      const int lo = std::max(0, x - 2 * r), hi = std::min(cw, x + 1);  // container columns [lo, hi)
      row[x] = lo < hi && count[static_cast<std::size_t>(hi)] != count[static_cast<std::size_t>(lo)];
    }
  }
  // Column pass: col[x] counts the set pixels of rows y - r .. y + r.
  out.bits.assign(static_cast<std::size_t>(W) * H, 0);
  std::vector<int>& col = count;
  col.assign(static_cast<std::size_t>(W), 0);
  for (int y = 0; y < std::min(r, H); ++y) {
    const std::uint8_t* row = rows.data() + static_cast<std::size_t>(y) * W;
    for (int x = 0; x < W; ++x) col[static_cast<std::size_t>(x)] += row[x];
  }
  for (int y = 0; y < H; ++y) {
    if (y + r < H) {
      const std::uint8_t* add = rows.data() + static_cast<std::size_t>(y + r) * W;
      for (int x = 0; x < W; ++x) col[static_cast<std::size_t>(x)] += add[x];
    }
    if (y - r - 1 >= 0) {
      const std::uint8_t* drop = rows.data() + static_cast<std::size_t>(y - r - 1) * W;
      for (int x = 0; x < W; ++x) col[static_cast<std::size_t>(x)] -= drop[x];
    }
    std::uint8_t* o = out.bits.data() + static_cast<std::size_t>(y) * W;
    for (int x = 0; x < W; ++x) o[x] = col[static_cast<std::size_t>(x)] != 0;
  }
  // Holes: pixels outside the dilated mask that the window's border cannot
  // reach through pixels outside it (4-connected). Everything else is inside.
  // Marked in place: 0 not yet reached, 1 dilated mask, 2 reached from the
  // border. A scanline fill: each seed fills its row's run of unreached
  // pixels, and seeds each unreached run of the rows above and below that
  // the filled run touches; the set reached does not depend on the order.
  std::uint8_t* b = out.bits.data();
  const std::size_t w = static_cast<std::size_t>(W), n = out.bits.size();
  thread_local std::vector<std::size_t> stack;
  stack.clear();
  for (std::size_t x = 0; x < w; ++x) {
    stack.push_back(x);
    stack.push_back(n - w + x);
  }
  for (std::size_t i = w; i + w < n; i += w) {
    stack.push_back(i);
    stack.push_back(i + w - 1);
  }
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    if (b[i] != 0) continue;
    const std::size_t row = i - i % w;
    std::size_t lo = i, hi = i;  // the run [lo, hi] of unreached pixels through i
    while (lo > row && b[lo - 1] == 0) --lo;
    while (hi + 1 < row + w && b[hi + 1] == 0) ++hi;
    std::fill(b + lo, b + hi + 1, std::uint8_t{2});
    const auto seed_runs = [&](std::size_t from) {  // the unreached runs of [from, from + hi - lo]
      bool in_run = false;
      for (std::size_t k = from; k <= from + (hi - lo); ++k) {
        if (b[k] == 0 && !in_run) stack.push_back(k);
        in_run = b[k] == 0;
      }
    };
    if (row > 0) seed_runs(lo - w);
    if (row + w < n) seed_runs(lo + w);
  }
  for (std::size_t i = 0; i < out.bits.size(); ++i) b[i] = b[i] != 2;
  return out;
}

Containment::Containment(const Frame& frame, const EdgeCandidateConfig& config)
    : frame_(frame), dilation_(config.dilation), fill_holes_(config.fill_holes),
      silhouettes_(frame.detections.size()) {}

double Containment::operator()(std::size_t fine, std::size_t container) {
  const auto& dets = frame_.detections;
  if (!fill_holes_) return camc(dets[fine].mask, dets[container].mask, dilation_);
  // camc against the silhouette is 0 for an M_f whose window misses the
  // silhouette's (the container's grown by r) and for an empty container:
  // no need to make it.
  const Mask& f = dets[fine].mask;
  const Mask& c = dets[container].mask;
  const int r = std::max(0, dilation_ / 2);
  if (c.width <= 0 || c.height <= 0 || f.x0 + f.width <= c.x0 - r || c.x0 + c.width + r <= f.x0 ||
      f.y0 + f.height <= c.y0 - r || c.y0 + c.height + r <= f.y0)
    return 0.0;
  auto& s = silhouettes_[container];
  if (!s) s = std::make_unique<Mask>(silhouette(c, dilation_));
  return camc(dets[fine].mask, *s, 1);  // the silhouette is dilated already
}

std::vector<Role> parts_inside_objects(const Frame& frame, std::vector<Role> roles, const InteractabilityMap& map,
                                       const EdgeCandidateConfig& config) {
  const auto& dets = frame.detections;
  const std::vector<Role> given = roles;  // containers are judged by the roles before this rule
  Containment inside(frame, config);
  for (std::size_t f = 0; f < dets.size(); ++f) {
    if (given[f] != Role::Object) continue;
    const bool carrier = map.may_take(dets[f].label, Role::Carrier), unit = map.may_take(dets[f].label, Role::Unit);
    if (!carrier && !unit) continue;
    for (std::size_t o = 0; o < dets.size(); ++o) {
      if (o == f || given[o] != Role::Object || !map.knows_object(dets[o].label)) continue;
      const Role part = carrier && map.carrier_feasible(dets[o].label, dets[f].label) ? Role::Carrier
                        : unit && map.unit_feasible(dets[o].label, dets[f].label)    ? Role::Unit
                                                                                     : Role::Object;
      if (part == Role::Object || !(std::min(dets[o].score, dets[f].score) > config.tau_det)) continue;
      if (!(inside(f, o) > config.tau_geo)) continue;
      roles[f] = part;
      break;
    }
  }
  return roles;
}

std::vector<EdgeCandidate2D> edge_candidates(const Frame& frame, const std::vector<Role>& roles,
                                             const InteractabilityMap& map, const EdgeCandidateConfig& config) {
  std::vector<EdgeCandidate2D> out;
  const auto& dets = frame.detections;
  std::map<std::pair<std::string, std::string>, double> scores;  // (parent id, child id)
  for (const EdgeScore& e : frame.edge_scores) scores[{e.parent_id, e.child_id}] = e.score;
  Containment inside(frame, config);
  for (std::size_t o = 0; o < dets.size(); ++o) {
    if (roles[o] != Role::Object) continue;
    const bool known = map.knows_object(dets[o].label);
    for (std::size_t f = 0; f < dets.size(); ++f) {
      if (f == o || roles[f] == Role::Object) continue;
      const double s_det = std::min(dets[o].score, dets[f].score);
      if (!(s_det > config.tau_det)) continue;
      const bool allowed = known ? map.allows(dets[o].label, dets[f].label, roles[f]) : config.allow_unknown_objects;
      const bool remote = roles[f] == Role::Unit && map.remote_allows(dets[o].label, dets[f].label);
      if (!allowed && !remote) continue;
      // Remote pairs need no containment (and no silhouette).
      const double g = allowed ? inside(f, o) : 0.0;
      const auto it = scores.find({dets[o].id, dets[f].id});
      EdgeCandidate2D c;
      c.object = o;
      c.fine = f;
      c.s_det = s_det;
      c.g_camc = g;
      if (!(allowed && g > config.tau_geo)) {
        if (!remote || it == scores.end()) continue;
        c.kind = EdgeKind::Remote;
        c.s2d = std::clamp(it->second, config.s2d_min, config.s2d_max);
        out.push_back(c);
        continue;
      }
      if (it != scores.end()) {
        c.s2d = std::clamp(it->second, config.s2d_min, config.s2d_max);
      } else if (config.fallback_score) {
        c.s2d = std::clamp(g * (known ? 1.0 : 0.5), config.s2d_min, config.s2d_max);
        c.fallback = true;
      } else {
        continue;
      }
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace fsg
