// The viewer's ceiling on FSGQL queries: at most `slots` run at once, each
// with an equal share of one memory budget for the whole server, so N
// concurrent heavy queries cannot take N times a query's memory. A query that
// finds every slot taken waits its turn, up to a bound, then is refused (503).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>

namespace fsg::web {

class QuerySlots {
 public:
  // `slots` >= 1 queries at once sharing `memory_mb` MiB (each gets
  // memory_mb / slots, at least 1 MiB).
  QuerySlots(int slots, std::size_t memory_mb);

  // A held slot; releases it on destruction.
  class Slot {
   public:
    explicit Slot(QuerySlots* owner) : owner_(owner) {}
    ~Slot();
    Slot(Slot&& o) noexcept : owner_(o.owner_) { o.owner_ = nullptr; }
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;
    Slot& operator=(Slot&&) = delete;
    explicit operator bool() const { return owner_ != nullptr; }

   private:
    QuerySlots* owner_;
  };

  // A slot, waiting at most `wait` for one; an empty Slot when none freed up.
  Slot acquire(std::chrono::milliseconds wait);
  std::size_t memory_mb_per_query() const { return per_query_mb_; }
  int running() const;  // slots held now

 private:
  void release();

  const int slots_;
  const std::size_t per_query_mb_;
  mutable std::mutex mu_;
  std::condition_variable freed_;
  int held_{0};
};

}  // namespace fsg::web
