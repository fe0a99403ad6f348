// The overhead of the Python module's db.query over the C++ call it wraps
// (fsg::ql::Connection::execute), for a 3-term chain with `near` on the
// synthetic kitchens at 10^5 nodes (bench/query/synthetic_kitchens.h). One
// process: the benchmark embeds python3 and imports the built module, and the
// C++ and Python calls alternate, so machine load hits both alike. Also
// timed: db.query plus reading every row's centroid, box and path (rows are
// converted lazily, so this is what a planner that reads them pays).
//
//   bench_python_query [--nodes N] [--reps R] [--dir DIR]
#include "bench/query/synthetic_kitchens.h"
#include "fsg/query.h"
#include "storage/store.h"

#include <pybind11/embed.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace pyb = pybind11;
using Clock = std::chrono::steady_clock;

namespace {

double p50(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const char* kPython = R"(
import sys, time
sys.path.insert(0, PYTHON_DIR)
import fsg
db = fsg.open(DB_PATH)

def query_once(text):
    t0 = time.perf_counter()
    r = db.query(text)
    return time.perf_counter() - t0, len(r)

def query_and_read_once(text):
    t0 = time.perf_counter()
    r = db.query(text)
    for row in r:
        row.centroid, row.box_min, row.box_max, [s.edge for s in row.path]
    return time.perf_counter() - t0, len(r)
)";

}  // namespace

int main(int argc, char** argv) {
  std::int64_t n = 100000;
  int reps = 300;
  std::string dir = std::filesystem::temp_directory_path().string();
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--nodes")) n = std::atoll(argv[i + 1]);
    if (!std::strcmp(argv[i], "--reps")) reps = std::max(3, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--dir")) dir = argv[i + 1];
  }
  const std::string path = dir + "/fsg_bench_python_query_" + std::to_string(n) + ".fsg";
  std::filesystem::remove(path);
  const fsg::SceneGraph g = fsg::bench::synthetic_kitchens(n);
  {
    fsg::OpenOptions o;
    o.mode = fsg::OpenOptions::Mode::Create;
    fsg::Store::open(path, o).write_scene_graph(g);
  }
  const std::string query = "handle <- drawer <- cabinet near kettle";

  fsg::ql::Connection conn = fsg::ql::Database::open(path).connect();
  const fsg::ql::Result first = conn.execute(query);  // loads the scene snapshot once
  if (!first.ok()) {
    std::fprintf(stderr, "%s\n", first.error().c_str());
    return 1;
  }

  pyb::scoped_interpreter python;
  pyb::dict scope = pyb::module_::import("__main__").attr("__dict__");
  scope["PYTHON_DIR"] = FSG_PYTHON_DIR;
  scope["DB_PATH"] = path;
  pyb::exec(kPython, scope);
  pyb::object query_once = scope["query_once"], query_and_read_once = scope["query_and_read_once"];
  query_once(query);  // the module's snapshot, loaded once too

  std::vector<double> cpp, py, py_read;
  std::size_t rows_cpp = 0, rows_py = 0;
  auto time_cpp = [&] {
    const auto t0 = Clock::now();
    const fsg::ql::Result result = conn.execute(query);
    cpp.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    rows_cpp = result.rows().size();  // destroyed after the clock stops, as the Python result is
  };
  auto time_python = [&] {
    auto [t, k] = query_once(query).cast<std::pair<double, std::size_t>>();
    py.push_back(t);
    rows_py = k;
    py_read.push_back(query_and_read_once(query).cast<std::pair<double, std::size_t>>().first);
  };
  for (int r = 0; r < reps; ++r) {  // alternate which goes first: neither gets the other's warm caches
    if (r % 2) time_cpp(), time_python();
    else time_python(), time_cpp();
  }
  if (rows_cpp != rows_py || rows_cpp != first.rows().size()) {
    std::fprintf(stderr, "MISMATCH: C++ %zu rows, Python %zu rows\n", rows_cpp, rows_py);
    return 1;
  }
  const double c = p50(cpp) * 1e3, p = p50(py) * 1e3, pr = p50(py_read) * 1e3;
  std::printf("%-8s %-40s %5s %11s %14s %8s %20s %8s\n", "nodes", "query", "rows", "C++ p50 ms", "db.query p50 ms",
              "ratio", "+ read rows p50 ms", "ratio");
  std::printf("%-8zu %-40s %5zu %11.3f %14.3f %7.2fx %20.3f %7.2fx\n", g.nodes.size(), query.c_str(), rows_cpp, c, p,
              p / c, pr, pr / c);
  std::filesystem::remove(path);
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
  return 0;
}
