// `fsg ingest` without the terminal: reads a sequence folder (any layout the
// readers know), builds the engine config (defaults, --config file, --ablation),
// merges the sequence's own interactability map into the default one, and
// feeds every K-th frame to an IngestSession, resuming when asked.
#pragma once

#include "engine/config.h"
#include "ingest/pipeline/ingest_session.h"
#include "storage/store.h"

#include <functional>
#include <optional>
#include <string>

namespace fsg {

struct IngestRunOptions {
  std::string sequence;            // folder
  std::string scene;               // default: the sequence's name
  std::string config_file;         // JSON over the defaults ("" = defaults)
  std::optional<EngineConfig> config;  // instead of the defaults, when config_file is empty (embedders, benchmarks)
  std::optional<Ablation> ablation;
  std::size_t stride{1};
  std::size_t batch_frames{20};
  bool resume{false};
  bool skip_bad_frames{false};
  std::string detections_folder;   // 7-Scenes layout: per-frame detection files
  std::size_t max_frames{0};       // 0: all (for tests and benchmarks)
  // Frames read and decoded ahead of the engine (0: read on the calling
  // thread), by prefetch_threads threads (decoding a frame costs more than the
  // engine's work on it, so two readers keep one engine busy). The graph is
  // the same either way.
  std::size_t prefetch_frames{4};
  std::size_t prefetch_threads{2};
};

struct IngestProgress {
  std::size_t frames_done{0};      // frames of this run's schedule handled so far (resumed ones included)
  std::size_t frames_total{0};
  std::size_t nodes{0};
  std::size_t edges{0};
  double fps{0};                   // frames processed per second in this run
};

struct IngestSummary {
  SceneId scene_id{0};
  std::string scene;
  std::size_t frames_processed{0};  // by this run
  std::size_t frames_skipped{0};    // bad frames skipped
  std::size_t nodes{0};
  std::size_t edges{0};
  double seconds{0};
  StageTimes stages;
  double store_seconds{0};
};

// Throws std::runtime_error (or the reader's SequenceError) with a message naming what failed.
IngestSummary run_ingest(Store& store, const IngestRunOptions& options,
                         const std::function<void(const IngestProgress&)>& progress = {},
                         const std::function<void(const std::string&)>& warn = {});

// An engine config file (JSON over the defaults, as `fsg ingest --config`);
// throws std::runtime_error naming the file.
EngineConfig read_engine_config(const std::string& path);

// J as used by ingest: the project's label similarity when built with it.
LabelSimilarityFn default_label_similarity();

}  // namespace fsg
