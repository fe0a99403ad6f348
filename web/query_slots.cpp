#include "web/query_slots.h"

#include <algorithm>

namespace fsg::web {

QuerySlots::QuerySlots(int slots, std::size_t memory_mb)
    : slots_(std::max(1, slots)), per_query_mb_(std::max<std::size_t>(1, memory_mb / static_cast<std::size_t>(std::max(1, slots)))) {}

QuerySlots::Slot QuerySlots::acquire(std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lock(mu_);
  if (!freed_.wait_for(lock, wait, [this] { return held_ < slots_; })) return Slot(nullptr);
  ++held_;
  return Slot(this);
}

void QuerySlots::release() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    --held_;
  }
  freed_.notify_one();
}

int QuerySlots::running() const {
  std::lock_guard<std::mutex> lock(mu_);
  return held_;
}

QuerySlots::Slot::~Slot() {
  if (owner_) owner_->release();
}

}  // namespace fsg::web
