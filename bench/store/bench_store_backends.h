// bench_store --server: both backends in one run (bench_store_backends.cpp).
#pragma once

#include <cstdint>
#include <string>

namespace fsg::bench {

// Bulk insert at 10^5 .. max_n nodes and the three look-ups on a fresh SQLite
// file in `dir` and on the server database `server` (a scene per N, deleted
// after); prints times and server/SQLite ratios. 1 when the answers differ.
int compare_backends(const std::string& server, std::int64_t max_n, int points, int queries, const std::string& dir);

}  // namespace fsg::bench
