// Ingest: runs the engine over frames and writes the graph to the store.
//
// IngestSession is the C++ API for online use (a robot maps while it works):
// feed frames one at a time; every `batch_frames` frames what changed (nodes,
// geometry, observations, edges, candidate distributions and their history)
// plus an engine snapshot is written in ONE transaction, so the store can be
// queried between frames and a killed ingest resumes from the last committed
// frame with exactly the state it had then. finish() applies stage 4 and
// writes the final edges.
//
// Frames are fed in the sequence's world frame; the session rotates each pose
// into the scene's gravity-aligned frame (storage/scene_frame.h: the smallest
// rotation taking SequenceInfo::up to +z) before the engine sees it, so every
// stored box, point and camera is in that frame, the scene's up is +z and it
// records the rotation (Scene::world_to_scene). The first frame's camera pose
// becomes the scene's reference view.
#pragma once

#include "engine/config.h"
#include "engine/frame.h"
#include "engine/interactability.h"
#include "engine/mapper.h"
#include "storage/store.h"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace fsg {

struct IngestOptions {
  std::string scene_name;          // new scene (or the one to resume)
  std::string sequence_path;       // recorded for resume and as the scene's source
  EngineConfig config;
  InteractabilityMap map{InteractabilityMap::default_map()};
  LabelSimilarityFn similarity;    // J; empty: token_label_similarity
  std::size_t batch_frames{20};    // frames per transaction
  bool resume{false};              // continue the scene's interrupted ingest
  // How the session's refusals name the caller and its arguments: the CLI's
  // command and flags by default; the Python module names its own.
  struct Wording {
    std::string command;  // prefix of a new ingest's refusals ("": none, the CLI prefixes `fsg ingest: `)
    std::string resume;   // prefix of a resume's refusals
    std::string scene_taken{"choose another --scene, or --resume an interrupted ingest"};
  } wording;
};

struct IngestTimes {
  double store{0};  // seconds spent writing
};

class IngestSession {
 public:
  // Prepares a new scene (fails when it exists, unless resuming; the scene is
  // written by the first commit), or with options.resume reloads the engine
  // from the last commit. Throws
  // std::runtime_error naming the scene on a mismatch (other sequence,
  // other config, nothing to resume, already finished).
  IngestSession(Store& store, const SequenceInfo& info, IngestOptions options);
  ~IngestSession();
  IngestSession(const IngestSession&) = delete;
  IngestSession& operator=(const IngestSession&) = delete;

  // Frames at or before this index were committed by an earlier run (kNoFrame: none).
  FrameIndex resume_after() const { return resume_after_; }
  // The last frame a commit (of this run or, resuming, an earlier one) wrote; kNoFrame: none.
  FrameIndex last_committed() const { return last_committed_; }

  FrameReport feed(const Frame& frame);  // commits when a batch is full
  FrameReport feed(Frame&& frame);       // the same, rotating the pose in place
  void commit();                         // writes what is pending now
  void finish();                         // stage 4, final edges, commit

  // 0 until the first commit creates the scene (or the resumed scene's id).
  SceneId scene_id() const { return scene_id_; }
  const Mapper& mapper() const { return mapper_; }
  const IngestTimes& times() const { return times_; }
  std::size_t edge_count() const { return edge_count_; }
  // Maps an engine node id to the store's (kNoNode when not written yet).
  NodeId store_id(NodeId engine_id) const;

 private:
  std::size_t write_edges(const std::vector<Edge>& edges);
  FrameReport process(const Frame& scene_frame_pose);
  std::vector<std::uint8_t> snapshot() const;
  void save_state(std::vector<std::uint8_t> engine_state);  // the resume record at last_fed_

  Store& store_;
  IngestOptions options_;
  Mapper mapper_;
  SceneId scene_id_{0};
  Scene new_scene_;  // written by the first commit (not resuming)
  std::string config_json_;  // ingest_config_json of the options, for every resume record
  FrameIndex resume_after_{kNoFrame};
  FrameIndex last_fed_{kNoFrame};
  FrameIndex last_committed_{kNoFrame};
  std::size_t pending_frames_{0};
  std::map<NodeId, NodeId> ids_;  // engine -> store
  std::size_t edge_count_{0};
  Eigen::Quaterniond world_to_scene_{Eigen::Quaterniond::Identity()};
  bool has_reference_view_{false};
  std::optional<Eigen::Matrix4d> pending_reference_view_;  // written with the next commit
  IngestTimes times_;
  bool finished_{false};
};

// The config as stored in the scene: the engine config and the map actually used.
std::string ingest_config_json(const EngineConfig& config, const InteractabilityMap& map);

}  // namespace fsg
