// Reads and decodes the frames of an ingest schedule (colour, depth, masks) on
// a second thread, at most `depth` frames ahead of the engine, so reading
// overlaps the engine on a second core. The consumer gets the frames in
// schedule order, exactly as the reader would have returned them on the
// calling thread: the same frames, the same skip warnings (handed over with
// their frame, emitted by the consumer) and the same first error.
#pragma once

#include "engine/frame.h"
#include "ingest/sequence/sequence_reader.h"

#include <condition_variable>
#include <cstddef>
#include <deque>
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

  // `read(i)` is called on the worker thread for each index in order; it
  // returns the frame and appends the reader's warnings. depth >= 1.
  using ReadFn = std::function<std::optional<Frame>(std::size_t index, std::vector<std::string>& warnings)>;
  FramePrefetcher(ReadFn read, std::vector<std::size_t> indices, std::size_t depth);
  ~FramePrefetcher();  // stops the worker (it finishes the frame it reads) and joins it
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;

  // The next frame of the schedule, blocking until it is read; call it once
  // per index. An item with an error is the last one (the worker stops there,
  // as a single-threaded loop would): the caller emits its warnings, then
  // rethrows it.
  Item next();

 private:
  void work();
  ReadFn read_;
  std::vector<std::size_t> indices_;
  std::size_t depth_;
  std::mutex mu_;
  std::condition_variable ready_, space_;
  std::deque<Item> queue_;
  bool stop_{false};
  std::thread worker_;
};

}  // namespace fsg
