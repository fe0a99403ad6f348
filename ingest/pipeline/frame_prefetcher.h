// Reads and decodes the frames of an ingest schedule (colour, depth, masks) on
// `workers` threads, at most `depth` frames ahead of the engine, so reading
// overlaps the engine on the other cores. The consumer gets the frames in
// schedule order, exactly as the reader would have returned them on the
// calling thread: the same frames, the same skip warnings (handed over with
// their frame, emitted by the consumer) and the same first error. The
// reader's read_frame must be safe to call from several threads at once
// (SequenceReader's are: const, no shared mutable state).
#pragma once

#include "engine/frame.h"
#include "ingest/sequence/sequence_reader.h"

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace fsg {

class FramePrefetcher {
 public:
  struct Item {
    std::optional<Frame> frame;         // std::nullopt: a bad frame skipped (skip_bad_frames)
    std::vector<std::string> warnings;  // what the reader said while reading it
    std::exception_ptr error;           // the reader's exception, rethrown by next()
  };

  // `read(i)` is called on a worker thread once for each index, the indices
  // claimed in order; it returns the frame and appends the reader's
  // warnings. depth >= 1 (frames read but not yet taken, at most), workers >= 1.
  using ReadFn = std::function<std::optional<Frame>(std::size_t index, std::vector<std::string>& warnings)>;
  FramePrefetcher(ReadFn read, std::vector<std::size_t> indices, std::size_t depth, std::size_t workers = 1);
  ~FramePrefetcher();  // stops the workers (each finishes the frame it reads) and joins them
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;

  // The next frame of the schedule, blocking until it is read; call it once
  // per index. An item with an error is the last one (no index after it is
  // claimed any more, as a single-threaded loop would stop there): the caller
  // emits its warnings, then rethrows it.
  Item next();

 private:
  void work();
  ReadFn read_;
  std::vector<std::size_t> indices_;
  std::size_t depth_;
  std::mutex mu_;
  std::condition_variable ready_, space_;
  std::vector<std::optional<Item>> done_;  // by schedule position; filled by the workers
  std::size_t claimed_{0};                 // positions handed to a worker
  std::size_t taken_{0};                   // positions handed to the consumer
  bool failed_{false};                     // a read failed: claim nothing more
  bool error_taken_{false};                // the consumer has taken the failed item
  bool stop_{false};
  std::vector<std::thread> workers_;
};

}  // namespace fsg
