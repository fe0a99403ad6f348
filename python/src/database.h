// fsg.Database: one open store as Python sees it. Queries run through the
// query library's statement engine (ql::Engine, what ql::Connection wraps:
// its exceptions keep the error kind and position for fsg.QueryError); node
// details, candidates, history and whole graphs come from the Store API on
// the engine's own read-only handle.
//
// Threads: every call takes `mutex` with the GIL released, so a query or a
// node read never blocks other Python threads (a ROS callback, an ingest
// feeding in another thread). Snapshots follow commits made by any other
// connection (an IngestSession, another process) through PRAGMA data_version.
#pragma once

#include "query/engine.h"
#include "storage/store.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace fsg::py {

class Database {
 public:
  // readonly=false opens read-write once (creating the file when `create`,
  // migrating an older schema) so that ingest sessions may write to it.
  Database(std::string path, bool readonly, bool create);

  const std::string& path() const { return path_; }
  bool readonly() const { return readonly_; }
  bool closed() const { return !engine_; }
  void close();

  // Runs f(engine) holding the lock with the GIL released, after dropping
  // snapshots that another connection's commit made stale.
  template <class F>
  auto with_engine(F&& f) -> decltype(f(std::declval<ql::Engine&>())) {
    pybind11::gil_scoped_release unlocked;
    std::lock_guard<std::mutex> lock(mutex_);
    return f(engine());
  }
  // Same for Store reads.
  template <class F>
  auto with_store(F&& f) -> decltype(f(std::declval<const Store&>())) {
    return with_engine([&](ql::Engine& e) { return f(e.store()); });
  }

  // Runs one statement as with_engine does, on a worker thread, while this
  // thread polls PyErr_CheckSignals (with the GIL) every 50 ms: a Python
  // signal handler that raises (Ctrl-C's KeyboardInterrupt, an exception
  // from a signal.alarm handler) stops the statement through the engine's
  // interrupt flag, the one the REPL's Ctrl-C sets, and is re-raised here.
  ql::Result run_query(const std::string& text, const ql::QueryOptions& options);

  // scene=None: the only scene; else a scene name, or a numeric id.
  static Scene resolve_scene(const Store& store, const std::optional<std::string>& scene);

 private:
  ql::Engine& engine();  // throws DatabaseError when closed; refreshes stale snapshots

  std::string path_;
  bool readonly_{true};
  std::mutex mutex_;
  std::unique_ptr<ql::Engine> engine_;
  std::int64_t data_version_{0};
};

using DatabasePtr = std::shared_ptr<Database>;

// A Python scene argument (str name, or int id) as text; None stays empty.
std::optional<std::string> scene_arg(const pybind11::object& scene);

void register_database(pybind11::module_& m);

}  // namespace fsg::py
