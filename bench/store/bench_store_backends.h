// bench_store --server: both backends in one run (bench_store_backends.cpp).
#pragma once

#include <cstdint>
#include <string>

namespace fsg::bench {

// Options of the --server run, read from bench_store's arguments:
//   --pg-index cube|postgis|both   the server's spatial index layout(s) to measure (default cube;
//                                  storage/postgres/pg_spatial_index.h; postgis needs a superuser)
//   --sqlite side|no               side: SQLite only side by side with the server (not bench_store's
//                                  own figures first); no: the server alone, for sizes where a
//                                  SQLite run would double the time (default: both)
// (Every option takes a value, as bench_store reads its arguments in pairs.)
//   --min N                        the first N (default 10^5), then x10 up to --max
//   --teardown delete|keep         delete: each server scene is deleted after its look-ups (default);
//                                  keep: left in place, for a throwaway database the caller then drops
//                                  (deleting a 3*10^6-node scene cascades for ~12 minutes)
// True when --sqlite says to skip bench_store's own SQLite figures.
bool skip_sqlite_figures(int argc, char** argv);

// Bulk insert at --min .. max_n nodes and the three look-ups on a fresh SQLite
// file in `dir` and on the server database `server` in each chosen layout (a
// scene per N, deleted after); prints times, p50s, size on the server and
// server/SQLite ratios. 1 when the answers differ or an option is bad.
int compare_backends(const std::string& server, std::int64_t max_n, int points, int queries, const std::string& dir,
                     int argc, char** argv);

}  // namespace fsg::bench
