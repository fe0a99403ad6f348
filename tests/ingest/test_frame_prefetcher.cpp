// FramePrefetcher (ingest/pipeline/frame_prefetcher.h): frames come out in
// schedule order with their own warnings, whatever order the workers finish
// in; the first error is the last item, and nothing after it is claimed.
#include "ingest/pipeline/frame_prefetcher.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace fsg {
namespace {

// Later frames of each group of three are read faster, so with several
// workers they finish before earlier ones.
std::optional<Frame> slow_read(std::size_t index, std::vector<std::string>& warnings) {
  std::this_thread::sleep_for(std::chrono::milliseconds(2 * (3 - index % 3)));
  warnings.push_back("read " + std::to_string(index));
  if (index % 4 == 3) return std::nullopt;  // a skipped frame
  Frame f;
  f.index = static_cast<FrameIndex>(index);
  f.frame_id = "f" + std::to_string(index);
  return f;
}

TEST(FramePrefetcher, GivesTheFramesInScheduleOrderWithTheirWarnings) {
  const std::vector<std::size_t> schedule = {0, 2, 4, 5, 6, 7, 9, 10, 11, 15};
  for (const std::size_t workers : {1, 2, 3}) {
    FramePrefetcher p(slow_read, schedule, 3, workers);
    for (const std::size_t i : schedule) {
      FramePrefetcher::Item item = p.next();
      ASSERT_FALSE(item.error);
      ASSERT_EQ(item.warnings, std::vector<std::string>{"read " + std::to_string(i)}) << workers << " workers";
      if (i % 4 == 3) {
        EXPECT_FALSE(item.frame);
      } else {
        ASSERT_TRUE(item.frame);
        EXPECT_EQ(item.frame->frame_id, "f" + std::to_string(i));
      }
    }
    EXPECT_THROW(p.next(), std::logic_error);
  }
}

TEST(FramePrefetcher, StopsAtTheFirstErrorAndReadsNoFurtherThanItsDepth) {
  std::vector<std::size_t> schedule(40);
  for (std::size_t i = 0; i < schedule.size(); ++i) schedule[i] = i;
  std::atomic<std::size_t> highest{0}, reads{0};
  const auto read = [&](std::size_t i, std::vector<std::string>& warnings) -> std::optional<Frame> {
    ++reads;
    std::size_t h = highest.load();
    while (i > h && !highest.compare_exchange_weak(h, i)) {
    }
    warnings.push_back("w" + std::to_string(i));
    if (i == 5) throw std::runtime_error("frame 5 is broken");
    return Frame{};
  };
  const std::size_t depth = 2, workers = 3;
  {
    FramePrefetcher p(read, schedule, depth, workers);
    for (int i = 0; i < 5; ++i) EXPECT_FALSE(p.next().error);
    FramePrefetcher::Item bad = p.next();
    ASSERT_TRUE(bad.error);
    EXPECT_EQ(bad.warnings, std::vector<std::string>{"w5"});
    try {
      std::rethrow_exception(bad.error);
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "frame 5 is broken");
    }
    EXPECT_THROW(p.next(), std::logic_error);
  }  // joins the workers
  // Claimed at most `depth` ahead of the consumer (positions below
  // taken + depth). The consumer took 0..5 (5 the error), so 7 at the most: a
  // worker may claim one more position before it sees the error another
  // worker hit (this bound was 6 and failed once under load in the final
  // run of 2026-12-18).
  EXPECT_LE(highest.load(), 5 + depth);
  EXPECT_LE(reads.load(), 6 + depth);
}

TEST(FramePrefetcher, RefusesZeroDepthOrWorkers) {
  EXPECT_THROW(FramePrefetcher(slow_read, {0}, 0, 1), std::invalid_argument);
  EXPECT_THROW(FramePrefetcher(slow_read, {0}, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace fsg
