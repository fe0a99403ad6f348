// Mapper: the exact engine snapshot (resume; docs/method.md, "Resume").
#include "engine/mapper.h"

#include "engine/state_codec.h"

#include <stdexcept>

namespace fsg {

namespace {
constexpr std::uint32_t kStateMagic = 0x46534745;  // "FSGE"
constexpr std::uint32_t kStateVersion = 6;  // 2: top-1 counts, remote posteriors; 3: existence, merges; 4: frame boxes; 5: absorbed boxes; 6: mask sizes

void write_posteriors(StateWriter& w, const std::map<NodeId, EdgePosterior>& posteriors) {
  w.u64(posteriors.size());
  for (const auto& [f, p] : posteriors) {
    w.i64(f);
    w.u64(p.candidates().size());
    for (const auto& c : p.candidates()) {
      w.i64(c.parent);
      w.f64(c.log_odds);
      w.i64(c.observations);
      w.i64(c.top1);
      w.f64(c.z);
      w.f64(c.log_z);
    }
  }
}

std::map<NodeId, EdgePosterior> read_posteriors(StateReader& r) {
  std::map<NodeId, EdgePosterior> out;
  const std::uint64_t n = r.count(16);
  for (std::uint64_t i = 0; i < n; ++i) {
    EdgePosterior& p = out[r.i64()];
    const std::uint64_t nc = r.count(48);
    for (std::uint64_t k = 0; k < nc; ++k) {
      CandidateState c;
      c.parent = r.i64();
      c.log_odds = r.f64();
      c.observations = r.i64();
      c.top1 = r.i64();
      c.z = r.f64();
      c.log_z = r.f64();
      p.mutable_candidates().push_back(c);
    }
  }
  return out;
}
}  // namespace

std::vector<std::uint8_t> Mapper::save_state(bool with_points) const {
  StateWriter w;
  w.u32(kStateMagic);
  w.u32(kStateVersion);
  w.u32(with_points ? 1 : 0);
  w.i64(frames_processed_);
  w.u64(nodes_.size());
  for (const MapNode& v : nodes_) {
    w.i64(v.id);
    w.i64(static_cast<std::int64_t>(v.role));
    w.u64(v.label_votes.size());
    for (const auto& [l, s] : v.label_votes) {
      w.str(l);
      w.f64(s);
    }
    w.str(v.label);
    w.f64(v.score_sum);
    if (with_points) {
      w.u64(v.points.size());
      for (const auto& p : v.points) {
        w.f32(p.x());
        w.f32(p.y());
        w.f32(p.z());
      }
      w.u64(v.colors.size());
      for (const auto& c : v.colors) w.bytes(c.data(), 3);
    }
    w.f64(v.voxel);
    for (int a = 0; a < 3; ++a) w.f64(v.centroid[a]);
    for (int a = 0; a < 3; ++a) w.f64(v.box.min[a]);
    for (int a = 0; a < 3; ++a) w.f64(v.box.max[a]);
    w.u64(v.histogram.size());
    for (float h : v.histogram) w.f32(h);
    w.i64(v.observations);
    w.i64(v.first_frame);
    w.i64(v.last_frame);
    w.u64(v.frames.size());
    for (FrameIndex f : v.frames) w.i64(f);
    for (const auto* boxes : {&v.frame_boxes, &v.absorbed_boxes}) {
      w.u64(boxes->size());
      for (const auto& [f, b] : *boxes) {
        w.i64(f);
        for (int k = 0; k < 4; ++k) w.f64(b[k]);
      }
    }
    w.u64(v.existence.size());
    for (const auto& [f, e] : v.existence) {
      w.i64(f);
      w.f64(e);
    }
    w.u64(v.mask_sizes.size());
    for (const auto& [f, s] : v.mask_sizes) {
      w.i64(f);
      w.f64(s);
    }
    w.i64(v.merged_into);
  }
  w.i64(last_frame_);
  w.u64(merges_.size());
  for (const NodeMerge& m : merges_) {
    w.i64(m.old_id);
    w.i64(m.survivor_id);
    w.i64(m.frame);
  }
  w.u64(touched_.size());
  for (NodeId id : touched_) w.i64(id);
  write_posteriors(w, posteriors_);
  write_posteriors(w, remote_posteriors_);
  w.u64(support_.size());
  for (const auto& [k, v] : support_) {
    w.i64(k.first);
    w.i64(k.second);
    w.i64(v);
  }
  w.u64(carrier_2d_.size());
  for (const auto& [u, c] : carrier_2d_) {
    w.i64(u);
    w.i64(c);
  }
  return w.take();
}

void Mapper::load_state(const std::vector<std::uint8_t>& bytes, const std::function<PointCloud(NodeId)>& points) {
  StateReader r(bytes, "engine state");
  if (r.u32() != kStateMagic) throw std::invalid_argument("engine state: not an fsg engine snapshot");
  if (r.u32() != kStateVersion)
    throw std::invalid_argument("engine state: snapshot from another fsg version (start the ingest again from the first frame)");
  const bool with_points = r.u32() != 0;
  if (!with_points && !points) throw std::invalid_argument("engine state: snapshot without points needs a point source");
  Mapper fresh(config_, map_, K_, J_);
  fresh.frames_processed_ = r.i64();
  const std::uint64_t nn = r.count(64);
  for (std::uint64_t i = 0; i < nn; ++i) {
    MapNode v;
    v.id = r.i64();
    if (v.id != static_cast<NodeId>(i + 1)) throw std::invalid_argument("engine state: node ids out of order");
    const auto role = r.i64();
    if (role < 0 || role > 2) throw std::invalid_argument("engine state: bad role");
    v.role = static_cast<Role>(role);
    const std::uint64_t nv = r.count(16);
    for (std::uint64_t k = 0; k < nv; ++k) {
      std::string l = r.str();
      v.label_votes[l] = r.f64();
    }
    v.label = r.str();
    v.score_sum = r.f64();
    if (with_points) {
      const std::uint64_t np = r.count(12);
      v.points.resize(np);
      for (auto& p : v.points) {
        p.x() = r.f32();
        p.y() = r.f32();
        p.z() = r.f32();
      }
      const std::uint64_t nc = r.count(3);
      v.colors.resize(nc);
      for (auto& c : v.colors) r.bytes(c.data(), 3);
    } else {
      PointCloud pc = points(v.id);
      v.points = std::move(pc.xyz);
      v.colors.assign(pc.rgb.begin(), pc.rgb.end());
    }
    v.voxel = r.f64();
    for (int a = 0; a < 3; ++a) v.centroid[a] = r.f64();
    for (int a = 0; a < 3; ++a) v.box.min[a] = r.f64();
    for (int a = 0; a < 3; ++a) v.box.max[a] = r.f64();
    const std::uint64_t nh = r.count(4);
    v.histogram.resize(nh);
    for (float& h : v.histogram) h = r.f32();
    v.observations = r.i64();
    v.first_frame = r.i64();
    v.last_frame = r.i64();
    const std::uint64_t nf = r.count(8);
    v.frames.resize(nf);
    for (FrameIndex& f : v.frames) f = r.i64();
    for (auto* boxes : {&v.frame_boxes, &v.absorbed_boxes}) {
      const std::uint64_t nb = r.count(40);
      for (std::uint64_t k = 0; k < nb; ++k) {
        const FrameIndex f = r.i64();
        Eigen::Vector4d& b = (*boxes)[f];
        for (int a = 0; a < 4; ++a) b[a] = r.f64();
      }
    }
    const std::uint64_t ne = r.count(16);
    for (std::uint64_t k = 0; k < ne; ++k) {
      const FrameIndex f = r.i64();
      set_existence(v, f, r.f64());
    }
    const std::uint64_t ns = r.count(16);
    for (std::uint64_t k = 0; k < ns; ++k) {
      const FrameIndex f = r.i64();
      v.mask_sizes[f] = r.f64();
    }
    v.merged_into = r.i64();
    if (v.merged_into < 0 || v.merged_into > static_cast<NodeId>(nn) || v.merged_into == v.id)
      throw std::invalid_argument("engine state: node " + std::to_string(v.id) + " merged into an unknown node");
    v.reindex();
    fresh.nodes_.push_back(std::move(v));
  }
  fresh.last_frame_ = r.i64();
  const std::uint64_t nm = r.count(24);
  for (std::uint64_t i = 0; i < nm; ++i) {
    NodeMerge m;
    m.old_id = r.i64();
    m.survivor_id = r.i64();
    m.frame = r.i64();
    fresh.merges_.push_back(m);
  }
  const std::uint64_t nt = r.count(8);
  for (std::uint64_t i = 0; i < nt; ++i) fresh.touched_.insert(r.i64());
  fresh.posteriors_ = read_posteriors(r);
  fresh.remote_posteriors_ = read_posteriors(r);
  const std::uint64_t ns = r.count(24);
  for (std::uint64_t i = 0; i < ns; ++i) {
    const NodeId c = r.i64(), u = r.i64();
    fresh.support_[{c, u}] = r.i64();
  }
  const std::uint64_t n2 = r.count(16);
  for (std::uint64_t i = 0; i < n2; ++i) {
    const NodeId u = r.i64();
    fresh.carrier_2d_[u] = r.i64();
  }
  r.finish();
  nodes_ = std::move(fresh.nodes_);
  last_frame_ = fresh.last_frame_;
  merges_ = std::move(fresh.merges_);
  touched_ = std::move(fresh.touched_);
  hash_.clear();
  for (const MapNode& v : nodes_)
    if (v.alive()) hash_.set(v.id, v.box);
  posteriors_ = std::move(fresh.posteriors_);
  remote_posteriors_ = std::move(fresh.remote_posteriors_);
  support_ = std::move(fresh.support_);
  carrier_2d_ = std::move(fresh.carrier_2d_);
  frames_processed_ = fresh.frames_processed_;
  delta_ = MapperDelta{};
}


}  // namespace fsg
