#include "python/src/database.h"
#include "planning/look.h"
#include "planning/look_camera.h"
#include "planning/look_json.h"
#include "storage/node_counts.h"
#include "storage/scene_ref.h"

#include "python/src/errors.h"
#include "python/src/model.h"
#include "python/src/repr_text.h"
#include "python/src/results.h"
#include "query/executor.h"
#include "storage/interchange/graph_json.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <thread>

namespace fsg::py {

namespace {
// The answer as `fsg look --json` writes it, from the one definition of its
// keys (planning/look_json.cpp), as Python objects. The view's position and
// look-at point become (x, y, z) tuples, as Database.look has always given
// them (docs/python.md), where JSON has lists; in_view stays a list of ids.
pybind11::object look_dict(const LookAnswer& a) {
  pybind11::object out = python_of(look_answer_json(a));
  pybind11::object view = out["view"];
  if (!view.is_none())
    for (const char* key : {"position", "look_at"}) view[key] = pybind11::tuple(pybind11::object(view[key]));
  return out;
}
}  // namespace

namespace {

namespace pyb = pybind11;
using pyb::arg;

Store open_store(const std::string& path, OpenOptions::Mode mode) {
  OpenOptions o;
  o.mode = mode;
  return Store::open(path, o);
}

std::string scene_list(const std::vector<Scene>& scenes) {
  std::string names;
  for (const Scene& s : scenes) names += (names.empty() ? "" : ", ") + s.name;
  return names;
}

// Iterates a scene's nodes without their geometry (fsg.NodeIterator).
struct NodeIterator {
  DatabasePtr db;
  std::vector<Node> nodes;
  std::size_t next{0};
};

}  // namespace

Database::Database(std::string path, bool readonly, bool create) : path_(std::move(path)), readonly_(readonly) {
  if (!readonly) open_store(path_, create ? OpenOptions::Mode::Create : OpenOptions::Mode::ReadWrite);
  engine_ = std::make_unique<ql::Engine>(open_store(path_, OpenOptions::Mode::ReadOnly));
  data_version_ = engine_->store().data_version();
}

void Database::close() {
  pyb::gil_scoped_release unlocked;
  std::lock_guard<std::mutex> lock(mutex_);
  engine_.reset();
}

ql::Engine& Database::engine() {
  if (!engine_) throw StoreError(StoreError::Kind::Io, "database '" + path_ + "' is closed");
  const std::int64_t v = engine_->store().data_version();
  if (v != data_version_) {
    engine_->refresh();  // another connection committed: the scene snapshots are stale
    data_version_ = v;
  }
  return *engine_;
}

ql::Result Database::run_query(const std::string& text, const ql::QueryOptions& options) {
  std::optional<ql::Result> result;
  std::exception_ptr failure;
  std::optional<pyb::error_already_set> signalled;  // what a signal handler raised
  {
    pyb::gil_scoped_release unlocked;
    std::lock_guard<std::mutex> lock(mutex_);
    ql::Engine& e = engine();
    // A scene that does not exist raises, as db.nodes(scene) does: a typo must not read as "no answer".
    if (options.scene) (void)resolve_scene(e.store(), options.scene);
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::thread worker([&] {
      try {
        result.emplace(e.run(text, options));
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> g(m);
      done = true;
      cv.notify_one();
    });
    std::unique_lock<std::mutex> wait(m);
    while (!cv.wait_for(wait, std::chrono::milliseconds(50), [&] { return done; })) {
      wait.unlock();
      {
        pyb::gil_scoped_acquire gil;  // handlers run in the main thread, under the GIL
        if (PyErr_CheckSignals() != 0) signalled.emplace();  // takes the pending exception
      }
      wait.lock();
      if (signalled) {
        // run() clears the flag when it starts: set it until the worker ends.
        while (!cv.wait_for(wait, std::chrono::milliseconds(5), [&] { return done; })) e.interrupt();
        break;
      }
    }
    wait.unlock();
    worker.join();
  }
  if (signalled) throw std::move(*signalled);
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

Scene Database::resolve_scene(const Store& store, const std::optional<std::string>& ref) {
  if (ref) {
    return get_scene_by_name_or_id(store, *ref);  // throws NotFound with the list of scenes
  }
  const std::vector<Scene> all = store.scenes();
  if (all.size() == 1) return all.front();
  if (all.empty()) throw StoreError(StoreError::Kind::NotFound, "'" + store.path() + "' has no scenes");
  throw InputError("'" + store.path() + "' has " + std::to_string(all.size()) + " scenes; pick one with scene=... (" +
                   scene_list(all) + ")");
}

std::optional<std::string> scene_arg(const pyb::object& scene) {
  if (scene.is_none()) return std::nullopt;
  if (pyb::isinstance<pyb::bool_>(scene) || !(pyb::isinstance<pyb::str>(scene) || pyb::isinstance<pyb::int_>(scene)))
    throw InputError("scene: expected a scene name (str) or id (int), got " +
                     std::string(pyb::str(pyb::type::handle_of(scene).attr("__name__"))));
  // An int is an id, never a name: '#N' is the store's syntax for it.
  if (pyb::isinstance<pyb::int_>(scene)) return "#" + pyb::str(scene).cast<std::string>();
  return pyb::str(scene).cast<std::string>();
}

void register_database(pyb::module_& m) {
  pyb::class_<NodeIterator>(m, "NodeIterator", "Iterates a scene's nodes; geometry is read only when asked.")
      .def("__iter__", [](NodeIterator& it) -> NodeIterator& { return it; })
      .def("__len__", [](const NodeIterator& it) { return it.nodes.size() - it.next; })
      .def("__next__", [](NodeIterator& it) {
        if (it.next >= it.nodes.size()) throw pyb::stop_iteration();
        return std::make_shared<NodeHandle>(NodeHandle{std::move(it.nodes[it.next++]), it.db, std::nullopt});
      })
      .def("__repr__", [](const NodeIterator& it) {
        return "<fsg.NodeIterator: " + std::to_string(it.nodes.size() - it.next) + " of " +
               std::to_string(it.nodes.size()) + " nodes left>";
      });

  pyb::class_<ql::NodeFrame>(m, "NodeFrame",
                             "A node's horizontal frame as ordinals use it; a grasp approaches along -front.")
      .def_readonly("up", &ql::NodeFrame::up, "(3,) float64.")
      .def_readonly("front", &ql::NodeFrame::front, "(3,) float64: toward whoever operates the node.")
      .def_readonly("right", &ql::NodeFrame::right, "(3,) float64: up x front.")
      .def_readonly("source", &ql::NodeFrame::source,
                    "How front was found: 'cameras', 'part children', 'scene centroid', 'reference view'.")
      .def("__repr__", [](const ql::NodeFrame& f) {
        return "<fsg.NodeFrame front=" + vec3(f.front) + " right=" + vec3(f.right) + " up=" + vec3(f.up) +
               " from '" + f.source + "'>";
      });

  pyb::class_<Database, DatabasePtr>(m, "Database", "An open fsg store (see fsg.open).")
      .def_property_readonly("path", &Database::path)
      .def_property_readonly("readonly", &Database::readonly,
                             "True: no IngestSession may write through this handle.")
      .def_property_readonly("closed", &Database::closed)
      .def("close", &Database::close, "Closes the store handle; later calls raise DatabaseError.")
      .def("__enter__", [](DatabasePtr db) { return db; })
      .def("__exit__", [](Database& db, const pyb::args&) { db.close(); })
      .def(
          "scenes", [](Database& db) { return db.with_store([](const Store& s) { return s.scenes(); }); },
          "The scenes of the store (list of Scene).")
      .def(
          "query",
          [](Database& db, const std::string& text, const pyb::object& scene, std::optional<std::size_t> limit,
             bool tentative, bool all_scenes, double min_p) {
            ql::QueryOptions o;
            if (!(min_p >= 0.0 && min_p <= 1.0)) throw InputError("query: min_p must be in [0, 1]");
            o.min_p = min_p;
            o.scene = scene_arg(scene);
            if (all_scenes && o.scene) throw InputError("query: scene and all_scenes=True contradict each other");
            o.limit = limit;  // None: every row; 0: none
            o.include_tentative = tentative;
            o.tentative_hint = "tentative=True";  // what an empty answer's note tells the caller to pass
            o.all_scenes = all_scenes;
            return std::make_shared<ql::Result>(db.run_query(text, o));
          },
          arg("text"), arg("scene") = pyb::none(), arg("limit") = pyb::none(), arg("tentative") = false,
          arg("all_scenes") = false, arg("min_p") = 0.5,
          "Runs one FSGQL statement (find, count, explain, show, path; docs/query-language.md) and returns a "
          "Result whose rows have the fields of `fsg query --json`. scene: name or id, used when the "
          "statement has no `in scene`. limit: at most this many rows (Result.count keeps the total). "
          "tentative: also answer nodes whose existence is still below threshold (`fsg query --tentative`). "
          "all_scenes: run it in every scene of the database (as `in all scenes`; each Row.scene names its own). "
          "min_p: the edge cut (`fsg query --min-p`): links follow edges confirmed or with posterior >= min_p; "
          "Result.near_misses lists a short answer's chains below it. "
          "Raises QueryError (with the caret text) or DatabaseError. The GIL is released while it runs.")
      .def(
          "look",
          [](Database& db, const std::string& text, const pyb::object& scene, double decided,
             std::optional<std::uint32_t> random, std::optional<std::string> camera) {
            if (!(decided > 0.0 && decided <= 1.0)) throw InputError("look: decided must be in (0, 1]");
            ql::QueryOptions o;
            o.scene = scene_arg(scene);
            LookSettings settings;
            settings.decided_probability = decided;
            settings.random_seed = random;
            if (camera) {
              try {
                set_look_camera(settings.views, *camera, "look: camera");
              } catch (const LookError& e) {
                throw InputError(e.what());
              }
            }
            LookAnswer a;
            {
              pyb::gil_scoped_release unlocked;
              try {
                a = look(db.path(), text, o, settings);
              } catch (const LookError& e) {
                throw InputError(e.what());
              }
            }
            return look_dict(a);
          },
          arg("text"), arg("scene") = pyb::none(), arg("decided") = kDefaultDecidedProbability, arg("random") = pyb::none(),
          arg("camera") = pyb::none(),
          "`fsg look`: the nodes of the query's answer the map is unsure about (an edge or a node below "
          "`decided`) and a camera pose (scene frame, +z up) from which to see them well; random=SEED: a "
          "random feasible pose at the best one's distance (the baseline); camera='WxH' or 'WxH@FOCAL': the camera "
          "that will take the view, in pixels (`fsg look --camera`; default 640x480@525). A dict with the keys of "
          "`fsg look --json`: decided, rows, undecided_rows, tentative_rows, used_tentative, targets [{id, label, why}], "
          "view {frame, position, look_at, distance, score, front_alignment, novelty, visible_fraction, in_view} or "
          "None, reason (docs/planning.md). Raises InputError for a query, scene or database it refuses.")
      .def(
          "node_counts",
          [](Database& db, const pyb::object& scene) {
            const auto ref = scene_arg(scene);
            const NodeCounts s =
                db.with_store([&](const Store& st) { return node_counts(st, Database::resolve_scene(st, ref).id); });
            pyb::dict out;
            out["nodes"] = s.nodes;
            out["active"] = s.active;
            out["tentative"] = s.tentative;
            out["retired"] = s.retired;
            return out;
          },
          arg("scene") = pyb::none(),
          "The scene's node counts as `fsg scenes` gives them: {'nodes', 'active', 'tentative', 'retired'}; "
          "nodes = active + tentative + retired. Queries answer the active nodes (`count *`), tentative=True "
          "adds the tentative ones; retired nodes were merged into another.")
      .def(
          "node",
          [](const DatabasePtr& db, NodeId id) {
            Node n = db->with_store([&](const Store& s) { return s.get_node(id); });
            return std::make_shared<NodeHandle>(NodeHandle{std::move(n), db, std::nullopt});
          },
          arg("id"),
          "The node with this store id: its row, and on access its points and colours (N x 3 arrays), "
          "candidate parents with posteriors, history, edges and observations. DatabaseError (kind "
          "'not_found') when there is none.")
      .def(
          "nodes",
          [](const DatabasePtr& db, const pyb::object& scene) {
            const auto ref = scene_arg(scene);
            std::vector<Node> nodes =
                db->with_store([&](const Store& s) { return s.nodes(Database::resolve_scene(s, ref).id); });
            return NodeIterator{db, std::move(nodes), 0};
          },
          arg("scene") = pyb::none(),
          "Iterates the nodes of a scene (None: the only scene) without reading their geometry.")
      .def(
          "edges",
          [](Database& db, const pyb::object& scene) {
            const auto ref = scene_arg(scene);
            return db.with_store([&](const Store& s) { return s.edges(Database::resolve_scene(s, ref).id); });
          },
          arg("scene") = pyb::none(), "The edges of a scene (list of Edge).")
      .def(
          "graph",
          [](const DatabasePtr& db, const pyb::object& scene, bool points) {
            const auto ref = scene_arg(scene);
            SceneGraph g = db->with_store(
                [&](const Store& s) { return s.read_scene_graph(Database::resolve_scene(s, ref).id, points); });
            Graph out{g.scene, {}, std::move(g.edges), std::move(g.candidates)};
            std::map<NodeId, PointCloud> clouds;
            for (auto& [id, pc] : g.geometry) clouds[id] = std::move(pc);
            for (Node& n : g.nodes) {
              auto h = std::make_shared<NodeHandle>(NodeHandle{std::move(n), db, std::nullopt});
              if (points) {
                auto it = clouds.find(h->node.id);
                h->cloud = it == clouds.end() ? PointCloud{} : std::move(it->second);
              }
              out.nodes.push_back(std::move(h));
            }
            return out;
          },
          arg("scene") = pyb::none(), arg("points") = false,
          "A whole scene as Python objects (Graph: scene, nodes, edges, candidates). points=True reads "
          "every node's points now instead of on first access.")
      .def(
          "frame",
          [](Database& db, NodeId id) -> std::optional<ql::NodeFrame> {
            return db.with_engine([&](ql::Engine& e) { return e.approach_of(id); });
          },
          arg("id"),
          "The node's approach frame (up, front, right, source), the same as a row's `approach`; a "
          "gripper approaches along -front. None when there is no such node.")
      .def(
          "export",
          [](Database& db, const pyb::object& scene, bool geometry) {
            const auto ref = scene_arg(scene);
            return db.with_store([&](const Store& s) {
              return write_graph_json({s.read_scene_graph(Database::resolve_scene(s, ref).id, geometry)}, geometry);
            });
          },
          arg("scene") = pyb::none(), arg("geometry") = false,
          "The scene in the fsg-graph JSON interchange format, as `fsg export --format json` writes it "
          "(geometry=True: with node points, as --geometry).")
      .def("__repr__", [](const Database& db) {
        return std::string("<fsg.Database '") + db.path() + "'" + (db.readonly() ? " read-only" : "") +
               (db.closed() ? " closed" : "") + ">";
      });

  m.def(
      "open",
      [](const std::string& path, bool readonly, bool create) {
        // As Python's open(): a NUL would end the C path early ('a.fsg\0.txt' would open 'a.fsg').
        if (path.find('\0') != std::string::npos) throw pyb::value_error("fsg.open: embedded null character in path");
        if (create && readonly) throw InputError("fsg.open: create=True needs readonly=False");
        pyb::gil_scoped_release unlocked;
        return std::make_shared<Database>(path, readonly, create);
      },
      arg("path"), arg("readonly") = true, arg("create") = false,
      "Opens an fsg database. readonly=False lets IngestSession write to it (and migrates an older "
      "schema); create=True (with readonly=False) creates the file when missing. Raises DatabaseError "
      "with the CLI's message (no such file, not an fsg database, newer schema, truncated, corrupt).");
}

}  // namespace fsg::py
