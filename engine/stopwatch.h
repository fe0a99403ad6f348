// Wall-clock seconds for the stage and store timings ingest reports.
#pragma once

#include <chrono>

namespace fsg {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace fsg
