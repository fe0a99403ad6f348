#include "ingest/pipeline/ingest_run.h"

#include "ingest/pipeline/frame_prefetcher.h"
#include "ingest/sequence/sequence_reader.h"

#ifdef FSG_HAVE_LABELS
#include "engine/labels/label_similarity.h"
#include "engine/stopwatch.h"
#endif

#include "io/file.h"
#include "io/json_reader.h"

#include <algorithm>
#include <future>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace fsg {
namespace {

// Where the reader's warnings go while the prefetch thread reads a frame: into
// that frame's item, emitted by the ingest thread when it takes the frame, so
// they come out in frame order between the progress lines, as without prefetch.
thread_local std::vector<std::string>* t_frame_warnings = nullptr;

}  // namespace

LabelSimilarityFn default_label_similarity() {
#ifdef FSG_HAVE_LABELS
  return [](const std::string& a, const std::string& b) { return LabelSimilarity::shared().similarity(a, b); };
#else
  return token_label_similarity;
#endif
}

EngineConfig read_engine_config(const std::string& path) {
  std::string text;
  try {
    text = io::read_file(path, "config file");
  } catch (const io::InputError& e) {
    throw std::runtime_error(e.what());
  }
  try {
    return EngineConfig::from_json(text, path);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

IngestSummary run_ingest(Store& store, const IngestRunOptions& o,
                         const std::function<void(const IngestProgress&)>& progress,
                         const std::function<void(const std::string&)>& warn) {
  const auto t0 = Clock::now();
  if (o.stride == 0) throw std::runtime_error("the stride must be at least 1");
#ifdef FSG_HAVE_LABELS
  // The engine's first label comparison loads WordNet (about 0.1 s): load it
  // on another thread while the sequence is opened and the first frames are
  // read, off the engine's path. The same instance either way (a function-
  // local static: the engine waits for it if it gets there first); the
  // future's destructor waits for the load on every way out.
  const std::future<void> labels_loaded = std::async(std::launch::async, [] { LabelSimilarity::shared(); });
#endif
  ReadOptions ro;
  ro.skip_bad_frames = o.skip_bad_frames;
  ro.detections_folder = o.detections_folder;
  const auto emit = [&](const std::string& m) {
    if (warn)
      warn(m);
    else
      std::cerr << "warning: " << m << "\n";
  };
  ro.warn = [&](const std::string& m) {
    if (t_frame_warnings)
      t_frame_warnings->push_back(m);
    else
      emit(m);
  };
  const auto reader = SequenceReader::open(o.sequence, ro);
  const SequenceInfo& info = reader->info();

  IngestOptions io;
  io.scene_name = o.scene.empty() ? info.name : o.scene;
  io.sequence_path = o.sequence;
  if (o.config) io.config = *o.config;
  if (!o.config_file.empty()) io.config = read_engine_config(o.config_file);
  if (o.ablation) io.config.ablation = *o.ablation;
  if (reader->interactability()) io.map.extend(*reader->interactability());
  io.similarity = default_label_similarity();
  io.batch_frames = o.batch_frames;
  io.resume = o.resume;
  IngestSession session(store, info, io);

  std::vector<std::size_t> schedule;
  for (std::size_t i = 0; i < info.frame_count; i += o.stride) schedule.push_back(i);
  if (o.max_frames > 0 && schedule.size() > o.max_frames) schedule.resize(o.max_frames);

  // The frames this run reads, in order; with prefetch_frames > 0 other
  // threads read them ahead while the engine works on the current one.
  std::vector<std::size_t> to_read;
  for (const std::size_t i : schedule)
    if (static_cast<FrameIndex>(i) > session.resume_after()) to_read.push_back(i);
  std::unique_ptr<FramePrefetcher> prefetch;
  if (o.prefetch_frames > 0 && to_read.size() > 1)
    prefetch = std::make_unique<FramePrefetcher>(
        [&reader](std::size_t i, std::vector<std::string>& warnings) {
          t_frame_warnings = &warnings;
          struct Reset {
            ~Reset() { t_frame_warnings = nullptr; }
          } reset;
          return reader->read_frame_or_skip(i);
        },
        to_read, o.prefetch_frames, std::max<std::size_t>(1, o.prefetch_threads));
  const auto read_next = [&](std::size_t i) -> std::optional<Frame> {
    if (!prefetch) return reader->read_frame_or_skip(i);
    FramePrefetcher::Item item = prefetch->next();
    for (const std::string& w : item.warnings) emit(w);
    if (item.error) std::rethrow_exception(item.error);
    return std::move(item.frame);
  };

  IngestSummary s;
  s.scene = io.scene_name;
  IngestProgress p;
  p.frames_total = schedule.size();
  // A failure after a commit leaves those frames in the database: say so, and how to go on.
  auto committed_note = [&]() -> std::string {
    const FrameIndex done = session.last_committed();
    if (done == kNoFrame) return "";
    return " (frames up to " + reader->frame_id(static_cast<std::size_t>(done)) +
           " are committed; `fsg ingest --resume` continues)";
  };
  try {
    for (std::size_t k = 0; k < schedule.size(); ++k) {
      const std::size_t i = schedule[k];
      p.frames_done = k + 1;
      if (static_cast<FrameIndex>(i) <= session.resume_after()) continue;
      std::optional<Frame> f = read_next(i);
      if (!f) {
        ++s.frames_skipped;
        continue;
      }
      f->index = static_cast<FrameIndex>(i);
      const std::string frame_id = f->frame_id;
      try {
        session.feed(std::move(*f));
      } catch (const SequenceError&) {
        throw;
      } catch (const std::exception& e) {
        // The engine or the store failed on this frame (or on the batch it
        // completed): name the sequence and the frame, as the readers do.
        throw std::runtime_error(o.sequence + ": frame " + frame_id + ": " + e.what());
      }
      ++s.frames_processed;
      if (progress && p.frames_done < p.frames_total) {  // the last line comes after finish()
        const double secs = seconds_since(t0);
        p.nodes = session.mapper().node_count();
        p.edges = session.mapper().edge_count();
        p.fps = secs > 0 ? double(s.frames_processed) / secs : 0;
        progress(p);
      }
    }
    try {
      session.finish();
    } catch (const std::exception& e) {
      throw std::runtime_error(o.sequence + ": last batch (frames up to " +
                               (schedule.empty() ? std::string("none") : reader->frame_id(schedule.back())) +
                               "): " + e.what());
    }
  } catch (const SequenceError& e) {
    throw SequenceError(e.what() + committed_note());
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what() + committed_note());
  }
  s.scene_id = session.scene_id();
  s.nodes = session.mapper().node_count();
  s.edges = session.edge_count();
  s.seconds = seconds_since(t0);
  s.stages = session.mapper().times();
  s.store_seconds = session.times().store;
  if (progress) {
    p.frames_done = p.frames_total;
    p.nodes = s.nodes;
    p.edges = s.edges;
    p.fps = s.seconds > 0 ? double(s.frames_processed) / s.seconds : 0;
    progress(p);
  }
  return s;
}

}  // namespace fsg
