#include "ingest/pipeline/frame_prefetcher.h"

#include <stdexcept>
#include <utility>

namespace fsg {

FramePrefetcher::FramePrefetcher(ReadFn read, std::vector<std::size_t> indices, std::size_t depth)
    : read_(std::move(read)), indices_(std::move(indices)), depth_(depth) {
  if (depth_ == 0) throw std::invalid_argument("FramePrefetcher: depth must be at least 1");
  worker_ = std::thread([this] { work(); });
}

FramePrefetcher::~FramePrefetcher() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  space_.notify_all();
  worker_.join();
}

void FramePrefetcher::work() {
  for (const std::size_t index : indices_) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      space_.wait(lock, [&] { return stop_ || queue_.size() < depth_; });
      if (stop_) return;
    }
    Item item;
    try {
      item.frame = read_(index, item.warnings);
    } catch (...) {
      item.error = std::current_exception();
    }
    const bool failed = item.error != nullptr;
    {
      std::lock_guard<std::mutex> lock(mu_);
      queue_.push_back(std::move(item));
    }
    ready_.notify_one();
    if (failed) return;  // as the single-threaded loop, read nothing after an error
  }
}

FramePrefetcher::Item FramePrefetcher::next() {
  Item item;
  {
    std::unique_lock<std::mutex> lock(mu_);
    ready_.wait(lock, [&] { return !queue_.empty(); });
    item = std::move(queue_.front());
    queue_.pop_front();
  }
  space_.notify_one();
  return item;
}

}  // namespace fsg
