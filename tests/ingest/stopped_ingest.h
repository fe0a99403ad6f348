// An ingest process stopped at a frame the test chooses, for kill-and-resume
// tests: deterministic where polling the database for a committed frame and
// then killing raced the ingest (it could run on, even to its end, between the
// poll and the kill, on a loaded machine).
#pragma once

#include "engine/graph.h"

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace fsg::test {

// Forks a child that runs the ingest `fsg ingest DB SEQ --quiet --batch BATCH` runs
// (run_ingest, the store opened as the command opens it) and, right after it
// has fed frame `stop_after` (every batch before it committed, that frame's
// work in memory only), tells the parent through a pipe and waits to be
// killed. Returns the child's pid once it has stopped there; -1 (and a test
// failure naming why) when it ended or did not get there within
// `timeout_seconds`. `stop_after` must not complete a batch nor be the last frame.
pid_t start_ingest_stopped_after(const std::string& db, const std::string& seq, std::size_t batch,
                                 FrameIndex stop_after, int timeout_seconds = 120);

}  // namespace fsg::test
