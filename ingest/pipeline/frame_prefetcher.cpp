#include "ingest/pipeline/frame_prefetcher.h"

#include <stdexcept>
#include <utility>

namespace fsg {

FramePrefetcher::FramePrefetcher(ReadFn read, std::vector<std::size_t> indices, std::size_t depth, std::size_t workers)
    : read_(std::move(read)), indices_(std::move(indices)), depth_(depth), done_(indices_.size()) {
  if (depth_ == 0) throw std::invalid_argument("FramePrefetcher: depth must be at least 1");
  if (workers == 0) throw std::invalid_argument("FramePrefetcher: workers must be at least 1");
  for (std::size_t w = 0; w < workers; ++w) workers_.emplace_back([this] { work(); });
}

FramePrefetcher::~FramePrefetcher() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  space_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void FramePrefetcher::work() {
  for (;;) {
    std::size_t pos = 0;
    {
      std::unique_lock<std::mutex> lock(mu_);
      // At most depth_ positions read (or being read) ahead of the consumer.
      space_.wait(lock, [&] { return stop_ || failed_ || claimed_ >= indices_.size() || claimed_ < taken_ + depth_; });
      if (stop_ || failed_ || claimed_ >= indices_.size()) return;
      pos = claimed_++;
    }
    Item item;
    try {
      item.frame = read_(indices_[pos], item.warnings);
    } catch (...) {
      item.error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      // As the single-threaded loop, read nothing after an error (positions
      // already claimed finish; the consumer stops at the first error).
      if (item.error) failed_ = true;
      done_[pos] = std::move(item);
    }
    ready_.notify_all();
    space_.notify_all();
  }
}

FramePrefetcher::Item FramePrefetcher::next() {
  Item item;
  {
    std::unique_lock<std::mutex> lock(mu_);
    // After the error item, even a frame a worker finished before it saw the
    // error (a later position claimed first) is not handed out.
    if (error_taken_) throw std::logic_error("FramePrefetcher::next: called after the item with the error");
    if (taken_ >= indices_.size()) throw std::logic_error("FramePrefetcher::next: every frame was taken");
    // Every position before the first failed one was claimed before it, so
    // the one waited for here is always filled.
    ready_.wait(lock, [&] { return done_[taken_].has_value() || (failed_ && taken_ >= claimed_); });
    if (!done_[taken_]) throw std::logic_error("FramePrefetcher::next: called after the item with the error");
    item = std::move(*done_[taken_]);
    done_[taken_].reset();
    ++taken_;
    error_taken_ = item.error != nullptr;
  }
  space_.notify_all();
  return item;
}

}  // namespace fsg
