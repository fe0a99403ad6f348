#include "ingest/pipeline/ingest_session.h"

#include "engine/state_codec.h"
#include "engine/stopwatch.h"
#include "storage/scene_frame.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace fsg {

namespace {
}  // namespace

std::string ingest_config_json(const EngineConfig& config, const InteractabilityMap& map) {
  nlohmann::json j;
  j["engine"] = nlohmann::json::parse(config.to_json());
  j["interactability"] = nlohmann::json::parse(map.to_json());
  return j.dump(2);
}

IngestSession::IngestSession(Store& store, const SequenceInfo& info, IngestOptions options)
    : store_(store),
      options_(std::move(options)),
      mapper_(options_.config, options_.map, info.intrinsics, options_.similarity),
      world_to_scene_(gravity_alignment(info.up)) {
  const IngestOptions::Wording& say = options_.wording;
  // The CLI prefixes its own `fsg ingest: `; a library caller (Python) names itself.
  const auto fail = [](const std::string& who, const std::string& what) {
    return std::runtime_error(who.empty() ? what : who + ": " + what);
  };
  if (options_.scene_name.empty()) throw fail(say.command, "the scene needs a name");
  if (options_.batch_frames == 0) options_.batch_frames = 1;
  config_json_ = ingest_config_json(options_.config, options_.map);
  const std::string& config_json = config_json_;
  const auto existing = store_.find_scene(options_.scene_name);
  if (options_.resume) {
    if (!existing) throw fail(say.resume, "cannot resume scene '" + options_.scene_name + "': it does not exist");
    const auto state = store_.ingest_state(existing->id);
    if (!state) throw fail(say.resume, "cannot resume scene '" + options_.scene_name + "': it has no interrupted ingest");
    if (state->sequence_path != options_.sequence_path)
      throw fail(say.resume, "cannot resume scene '" + options_.scene_name + "': it was ingested from '" +
                               state->sequence_path + "', not '" + options_.sequence_path + "'");
    if (state->config_json != config_json)
      throw fail(say.resume, "cannot resume scene '" + options_.scene_name +
                               "': it was started with another configuration (see `fsg show` for the one stored)");
    if (state->engine_state.empty())
      throw fail(say.resume, "cannot resume scene '" + options_.scene_name + "': its ingest already finished");
    if ((existing->world_to_scene.coeffs() - world_to_scene_.coeffs()).norm() > 1e-12)
      throw fail(say.resume, "cannot resume scene '" + options_.scene_name +
                               "': it is stored in another frame than this fsg would use for the sequence (it was "
                               "started by an fsg without the gravity-aligned scene frame); ingest it again");
    scene_id_ = existing->id;
    has_reference_view_ = existing->reference_view.has_value();
    // Snapshot: [mapper bytes][id map].
    StateReader r(state->engine_state, "ingest state of scene '" + options_.scene_name + "'");
    const std::uint64_t n = r.count(1);
    std::vector<std::uint8_t> engine(static_cast<std::size_t>(n));
    r.bytes(engine.data(), engine.size());
    const std::uint64_t m = r.count(16);
    for (std::uint64_t i = 0; i < m; ++i) {
      const NodeId e = r.i64();
      ids_[e] = r.i64();
    }
    edge_count_ = static_cast<std::size_t>(r.u64());
    r.finish();
    mapper_.load_state(engine, [&](NodeId id) {
      const auto it = ids_.find(id);
      if (it == ids_.end()) throw std::invalid_argument("ingest state: node " + std::to_string(id) + " was never stored");
      auto pc = store_.geometry(it->second);
      return pc ? *pc : PointCloud{};
    });
    resume_after_ = state->last_committed_frame;
    last_committed_ = resume_after_;
    last_fed_ = resume_after_;
    return;
  }
  if (existing)
    throw fail(say.command, "scene '" + options_.scene_name + "' already exists (" + say.scene_taken + ")");
  // Nothing is written yet: the scene is created in the first batch's
  // transaction, so an ingest that fails before its first commit leaves the
  // database exactly as it was (and a plain re-run is not blocked).
  new_scene_.name = options_.scene_name;
  new_scene_.up = Eigen::Vector3d::UnitZ();
  new_scene_.world_to_scene = world_to_scene_;
  new_scene_.source = "ingest:" + options_.sequence_path;
  new_scene_.config_json = config_json;
}

IngestSession::~IngestSession() = default;

NodeId IngestSession::store_id(NodeId engine_id) const {
  const auto it = ids_.find(engine_id);
  return it == ids_.end() ? kNoNode : it->second;
}

std::vector<std::uint8_t> IngestSession::snapshot() const {
  StateWriter w;
  const auto engine = mapper_.save_state(false);
  w.u64(engine.size());
  w.bytes(engine.data(), engine.size());
  w.u64(ids_.size());
  for (const auto& [e, s] : ids_) {
    w.i64(e);
    w.i64(s);
  }
  w.u64(edge_count_);
  return w.take();
}

FrameReport IngestSession::feed(const Frame& frame) {
  if (world_to_scene_.coeffs() == Eigen::Quaterniond::Identity().coeffs()) return process(frame);
  Frame rotated = frame;
  return feed(std::move(rotated));
}

FrameReport IngestSession::feed(Frame&& frame) {
  // Both overloads leave a z-up sequence's poses bit for bit as given (an
  // identity product would still turn -0.0 into 0.0).
  if (world_to_scene_.coeffs() != Eigen::Quaterniond::Identity().coeffs())
    frame.camera_to_world = rotation_transform(world_to_scene_) * frame.camera_to_world;
  return process(frame);
}

FrameReport IngestSession::process(const Frame& frame) {
  const std::string& who = options_.wording.command;
  const std::string prefix = who.empty() ? "" : who + ": ";
  if (finished_) throw std::runtime_error(prefix + "frame fed after finish()");
  if (frame.index <= last_fed_)
    throw std::runtime_error(prefix + "frame " + std::to_string(frame.index) + " comes after frame " +
                             std::to_string(last_fed_) + " (frames must be fed in increasing order)");
  FrameReport r = mapper_.process(frame);
  last_fed_ = frame.index;
  if (!has_reference_view_) pending_reference_view_ = frame.camera_to_world, has_reference_view_ = true;
  if (++pending_frames_ >= options_.batch_frames) commit();
  return r;
}

// Replaces the stored edges of every fine node by its edges in `edges` (none
// when it has none now). Returns how many edges the scene now has: only fine
// nodes have edges, and all of them were rewritten.
std::size_t IngestSession::write_edges(const std::vector<Edge>& edges) {
  std::size_t written = 0;
  std::map<NodeId, std::vector<const Edge*>> by_child;  // a part edge and a remote edge at most
  for (const Edge& e : edges) by_child[e.child_id].push_back(&e);
  for (NodeId f : mapper_.fine_nodes()) by_child.try_emplace(f);
  for (const auto& [child, es] : by_child) {
    const NodeId c = store_id(child);
    if (c == kNoNode) continue;
    store_.delete_edges_of_child(c);
    for (const Edge* e : es) {
      const NodeId p = store_id(e->parent_id);
      if (p == kNoNode) continue;
      Edge s = *e;
      s.scene_id = scene_id_;
      s.child_id = c;
      s.parent_id = p;
      store_.add_edge(s);
      ++written;
    }
  }
  return written;
}

void IngestSession::commit() {
  const auto t0 = Clock::now();
  Store::Transaction tx(store_);
  if (scene_id_ == 0) scene_id_ = store_.add_scene(new_scene_);
  MapperDelta d = mapper_.take_delta();
  if (pending_reference_view_) {
    Scene scene = *store_.find_scene(scene_id_);
    ReferenceView v;
    v.kind = ReferenceView::Kind::CameraPose;
    v.camera_to_world = *pending_reference_view_;
    scene.reference_view = v;
    store_.update_scene(scene);
    pending_reference_view_.reset();
  }
  // Nodes first (also those merged away in this batch, so that every engine
  // node has a store row its provenance can name), then their sightings,
  // then the merges in the order they were made (each moves the old node's
  // sightings on to its survivor), then edges and distributions.
  for (NodeId id : d.nodes) {
    const MapNode* v = mapper_.node(id);
    Node n = mapper_.describe(*v);
    n.id = kNoNode;
    n.scene_id = scene_id_;
    n.external_id = "engine:" + std::to_string(id);
    n.status = NodeStatus::Active;  // merge_node retires it
    const auto it = ids_.find(id);
    if (it == ids_.end()) {
      ids_[id] = store_.add_node(n);
    } else {
      n.id = it->second;
      store_.update_node(n);
    }
    if (!v->alive()) continue;
    PointCloud pc;
    pc.xyz = v->points;
    pc.rgb.assign(v->colors.begin(), v->colors.end());
    store_.set_geometry(ids_[id], pc);
    // The score-weighted label votes, so a query can match a label the node
    // was also seen as (docs/query-language.md, "label score"); a vote of
    // detections that all scored 0 carries no weight and is left out.
    LabelVotes votes;
    for (const auto& [label, weight] : v->label_votes)
      if (std::isfinite(weight) && weight > 0) votes.emplace(label, weight);
    store_.set_label_votes(ids_[id], votes);
  }
  for (NodeId id : d.existence) {
    if (d.nodes.count(id)) continue;
    store_.set_existence(store_id(id), mapper_.existence(id), mapper_.tentative(id));
  }
  for (Observation o : d.observations) {
    o.node_id = store_id(o.node_id);
    store_.add_observation(o);
  }
  for (const NodeMerge& m : d.merges) store_.merge_node({store_id(m.old_id), store_id(m.survivor_id), m.frame});
  // Every child's edge: a decision changes with the child's evidence, with
  // its candidates' existence and with merges.
  edge_count_ = write_edges(mapper_.edges(false));
  for (NodeId f : d.children) {
    if (!mapper_.node(f)->alive()) continue;
    std::vector<Candidate> cs = mapper_.candidates(f);
    for (Candidate& c : cs) {
      c.child_id = store_id(f);
      c.parent_id = c.parent_id == kNoNode ? kNoNode : store_id(c.parent_id);
    }
    store_.set_candidates(store_id(f), cs);
  }
  std::vector<CandidateSnapshot> hist = std::move(d.history);
  for (auto& h : hist) {
    h.child_id = store_id(mapper_.current(h.child_id));
    h.parent_id = h.parent_id == kNoNode ? kNoNode : store_id(h.parent_id);
  }
  store_.add_candidate_history(hist);
  save_state(snapshot());
  tx.commit();
  pending_frames_ = 0;
  last_committed_ = last_fed_;
  times_.store += seconds_since(t0);
}

void IngestSession::save_state(std::vector<std::uint8_t> engine_state) {
  Store::IngestState st;
  st.scene_id = scene_id_;
  st.sequence_path = options_.sequence_path;
  st.config_json = config_json_;
  st.last_committed_frame = last_fed_;
  st.engine_state = std::move(engine_state);
  store_.save_ingest_state(st);
}

void IngestSession::finish() {
  if (finished_) return;
  mapper_.reconcile_all();  // the final reconciliation, written by this commit
  commit();
  const auto t0 = Clock::now();
  const std::vector<Edge> shaped = mapper_.edges(true);
  Store::Transaction tx(store_);
  edge_count_ = write_edges(shaped);
  save_state({});  // an empty snapshot marks the ingest as finished (nothing to resume)
  tx.commit();
  times_.store += seconds_since(t0);
  finished_ = true;
}

}  // namespace fsg
