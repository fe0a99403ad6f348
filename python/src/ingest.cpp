// fsg.IngestSession: the C++ online ingest (ingest/pipeline/ingest_session.h)
// fed from Python. The session owns its own read-write store handle (one
// writer connection); the heavy work (fusion, temporal optimisation, commits,
// finish) runs with the GIL released, so other Python threads (a ROS callback,
// a planner querying the same database) keep running.
#include "python/src/database.h"
#include "python/src/errors.h"
#include "python/src/frame_input.h"
#include "python/src/repr_text.h"

#include "engine/pose_check.h"
#include "ingest/pipeline/ingest_run.h"
#include "ingest/pipeline/ingest_session.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

namespace fsg::py {
namespace {

namespace pyb = pybind11;
using pyb::arg;

// Runs f, turning the session's std::runtime_errors (scene exists, frame
// order, nothing to resume, ...) into InputError; store errors stay DatabaseError.
template <class F>
auto input_errors(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const StoreError&) {
    throw;
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

// The path ("config.association.weights[2]") of the first NaN or infinity
// in a dict/list tree, "" when there is none. json.dumps would write them as
// NaN, which no JSON reader accepts, and the error would be about text the
// user never wrote.
std::string non_finite_number(const pyb::handle& o, const std::string& path) {
  if (pyb::isinstance<pyb::float_>(o)) return std::isfinite(o.cast<double>()) ? "" : path;
  if (pyb::isinstance<pyb::dict>(o)) {
    for (const auto& [k, v] : pyb::reinterpret_borrow<pyb::dict>(o)) {
      const std::string key = pyb::str(k).cast<std::string>();
      if (std::string where = non_finite_number(v, path + "." + key); !where.empty()) return where;
    }
  } else if (pyb::isinstance<pyb::list>(o) || pyb::isinstance<pyb::tuple>(o)) {
    std::size_t i = 0;
    for (const pyb::handle v : o) {
      if (std::string where = non_finite_number(v, path + "[" + std::to_string(i) + "]"); !where.empty()) return where;
      ++i;
    }
  }
  return "";
}

// A JSON object (dict) or a file path (str), as `fsg ingest --config FILE` reads it.
std::string json_text(const pyb::object& o, const char* what, bool& is_file) {
  is_file = pyb::isinstance<pyb::str>(o);
  if (is_file) return o.cast<std::string>();
  if (!pyb::isinstance<pyb::dict>(o))
    throw InputError(std::string(what) + ": expected a dict or a JSON file path, got " +
                     std::string(pyb::str(pyb::type::handle_of(o).attr("__name__"))));
  if (const std::string where = non_finite_number(o, what); !where.empty())
    throw InputError(where + ": is not a finite number (JSON has no NaN or infinity)");
  return pyb::module_::import("json").attr("dumps")(o).cast<std::string>();
}

std::string read_text_file(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(std::string("cannot read ") + what + " '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Session {
 public:
  Session(const DatabasePtr& db, const pyb::object& intrinsics, const Eigen::Vector3d& up, const std::string& scene,
          double depth_scale, const pyb::object& config, const std::optional<std::string>& ablation,
          const pyb::object& interactability, std::size_t batch_frames, const std::optional<std::string>& source,
          bool resume)
      : db_(db), scene_(scene), resumed_(resume) {
    if (db->closed()) throw StoreError(StoreError::Kind::Io, "database '" + db->path() + "' is closed");
    // As `fsg ingest --batch 0`: a batch of no frames would never commit.
    if (batch_frames == 0) throw InputError("batch_frames: must be at least 1");
    if (db->readonly())
      throw StoreError(StoreError::Kind::ReadOnly, "database '" + db->path() +
                                                       "' was opened read-only; open it with "
                                                       "fsg.open(path, readonly=False) to ingest");
    if (const std::string why = depth_scale_problem(depth_scale); !why.empty()) throw InputError("depth_scale: " + why);
    if (!(up.allFinite() && up.norm() > 0)) throw InputError("up: must be a non-zero finite 3-vector");
    geometry_.intrinsics = intrinsics_from_python(intrinsics);
    geometry_.depth_scale = depth_scale;
    IngestOptions o;
    o.scene_name = scene;
    o.sequence_path = source.value_or("python");
    o.batch_frames = batch_frames;
    o.resume = resume;
    o.similarity = default_label_similarity();  // what `fsg ingest` uses
    // Refusals name this class and its keyword arguments, not the CLI's flags.
    o.wording.command = "IngestSession";
    o.wording.resume = "IngestSession(resume=True)";
    o.wording.scene_taken = "choose another scene=..., or pass resume=True to continue an interrupted ingest";
    input_errors([&] {
      bool file = false;
      if (!config.is_none()) {
        const std::string t = json_text(config, "config", file);
        o.config = file ? read_engine_config(t) : EngineConfig::from_json(t);
      }
      if (ablation) o.config.ablation = parse_ablation(*ablation);
      if (!interactability.is_none()) {
        const std::string t = json_text(interactability, "interactability", file);
        o.map.extend(file ? InteractabilityMap::from_json(read_text_file(t, "interactability map"), t)
                          : InteractabilityMap::from_json(t, "interactability"));
      }
    });
    SequenceInfo info;
    info.name = scene;
    info.format = "python";
    info.intrinsics = geometry_.intrinsics;
    info.depth_scale = depth_scale;
    info.up = up.normalized();
    pyb::gil_scoped_release unlocked;
    OpenOptions so;
    so.mode = OpenOptions::Mode::ReadWrite;
    store_ = std::make_unique<Store>(Store::open(db->path(), so));
    session_ = input_errors([&] { return std::make_unique<IngestSession>(*store_, info, std::move(o)); });
  }

  pyb::dict feed(FrameIndex index, const pyb::object& rgb, const pyb::object& depth, const pyb::object& pose,
                 const pyb::object& detections, const pyb::object& edge_scores, double timestamp,
                 const std::optional<std::string>& frame_id) {
    // Conversion needs the GIL (it reads Python objects); the engine does not.
    Frame f;
    f.index = index;
    f.frame_id = frame_id.value_or(std::to_string(index));
    const std::string where = "IngestSession.feed: frame " + f.frame_id;
    if (index < 0) throw InputError(where + ": index: must be >= 0");
    if (!std::isfinite(timestamp)) throw InputError(where + ": timestamp: is not finite");
    f.timestamp = timestamp;
    f.rgb = rgb_from_array(rgb, geometry_, where + ": rgb");
    f.depth = depth_from_array(depth, geometry_, where + ": depth");
    f.camera_to_world = pose_from_array(pose, where + ": pose");
    detections_from_python(detections, edge_scores, geometry_, f.frame_id, f);
    // Frame ids name frames in every message and in `fsg show`: unique, as a manifest's must be.
    if (const auto seen = frame_ids_.find(f.frame_id); seen != frame_ids_.end())
      throw InputError(where + ": frame_id: duplicate frame id (also frame index " + std::to_string(seen->second) + ")");
    FrameReport r = locked([&](IngestSession& s) { return s.feed(f); });
    frame_ids_.emplace(f.frame_id, index);
    pyb::dict out;
    out["frame"] = r.frame;
    out["detections"] = r.detections;
    out["lifted"] = r.lifted;
    out["matched"] = r.matched;
    out["created"] = r.created;
    out["edge_candidates"] = r.edge_candidates;
    out["fallback_scores"] = r.fallback_scores;
    return out;
  }

  void commit() { locked([](IngestSession& s) { s.commit(); }); }
  void finish() {
    locked([](IngestSession& s) { s.finish(); });
    finished_ = true;
  }

  SceneId scene_id() const { return session_->scene_id(); }
  FrameIndex resume_after() const { return session_->resume_after(); }
  std::size_t node_count() { return locked([](IngestSession& s) { return s.mapper().node_count(); }); }
  std::size_t edge_count() { return locked([](IngestSession& s) { return s.edge_count(); }); }

  // <fsg.IngestSession 'kitchen' in 'live.fsg': 12 frames fed[, resumed after frame 5][, finished]>
  std::string repr() const {
    std::string out = "<fsg.IngestSession '" + scene_ + "' in '" + db_->path() + "': " +
                      std::to_string(frame_ids_.size()) + " frames fed";
    if (resumed_) out += ", resumed after frame " + std::to_string(session_->resume_after());
    if (finished_) out += ", finished";
    return out + ">";
  }

 private:
  template <class F>
  auto locked(F&& f) -> decltype(f(std::declval<IngestSession&>())) {
    pyb::gil_scoped_release unlocked;
    std::lock_guard<std::mutex> lock(mutex_);
    return input_errors([&] { return f(*session_); });
  }

  DatabasePtr db_;  // keeps the Python handle (and its path) alive with the session
  std::string scene_;
  bool resumed_{false};
  bool finished_{false};
  FrameGeometry geometry_;
  std::mutex mutex_;  // one feed at a time
  std::map<std::string, FrameIndex> frame_ids_;  // fed by this session
  std::unique_ptr<Store> store_;
  std::unique_ptr<IngestSession> session_;  // declared after store_: destroyed first
};

}  // namespace

void register_ingest(pyb::module_& m) {
  pyb::class_<CameraIntrinsics>(m, "Intrinsics", "Pinhole intrinsics of the images (pixels).")
      .def(pyb::init([](int width, int height, double fx, double fy, double cx, double cy) {
             return CameraIntrinsics{width, height, fx, fy, cx, cy};
           }),
           arg("width"), arg("height"), arg("fx"), arg("fy"), arg("cx"), arg("cy"))
      .def_readonly("width", &CameraIntrinsics::width)
      .def_readonly("height", &CameraIntrinsics::height)
      .def_readonly("fx", &CameraIntrinsics::fx)
      .def_readonly("fy", &CameraIntrinsics::fy)
      .def_readonly("cx", &CameraIntrinsics::cx)
      .def_readonly("cy", &CameraIntrinsics::cy)
      .def("__repr__", [](const CameraIntrinsics& k) {
        return "<fsg.Intrinsics " + std::to_string(k.width) + "x" + std::to_string(k.height) + " fx=" + number(k.fx) +
               " fy=" + number(k.fy) + " cx=" + number(k.cx) + " cy=" + number(k.cy) + ">";
      });

  pyb::class_<Session>(m, "IngestSession",
                       "Online ingest into a scene of a database opened with readonly=False: feed posed RGB-D "
                       "frames with their detections one at a time, then finish(). Every batch_frames frames "
                       "the changes are committed in one transaction, so the database can be queried between "
                       "frames (db.query sees each commit). The GIL is released during the heavy work.")
      .def(pyb::init<const DatabasePtr&, const pyb::object&, const Eigen::Vector3d&, const std::string&, double,
                     const pyb::object&, const std::optional<std::string>&, const pyb::object&, std::size_t,
                     const std::optional<std::string>&, bool>(),
           arg("db"), arg("intrinsics"), arg("up") = Eigen::Vector3d(0, 0, 1), pyb::kw_only(), arg("scene"),
           arg("depth_scale") = 1000.0, arg("config") = pyb::none(), arg("ablation") = pyb::none(),
           arg("interactability") = pyb::none(), arg("batch_frames") = 20, arg("source") = pyb::none(),
           arg("resume") = false,
           "intrinsics: dict {width, height, fx, fy, cx, cy} (a manifest's 'intrinsics') or Intrinsics. "
           "up: world up axis. scene: name of the new scene (or the one to resume). depth_scale: raw "
           "uint16 depth units per metre. config: engine config as a dict or a JSON file path (as "
           "`fsg ingest --config`). ablation: 'assoc-openfg', 'no-go-count' or '2d-hierarchy'. "
           "interactability: a map (dict or file path) extending the default one. source: recorded as "
           "the scene's source ('ingest:<source>') and checked on resume. resume: continue an "
           "interrupted ingest of `scene`.")
      .def("feed", &Session::feed, arg("index"), arg("rgb"), arg("depth"), arg("pose"), arg("detections"),
           pyb::kw_only(), arg("edge_scores") = pyb::none(), arg("timestamp") = 0.0, arg("frame_id") = pyb::none(),
           "Fuses one frame. index: position in the sequence (increasing). rgb: H x W x 3 uint8 or None. "
           "depth: H x W uint16 (depth_scale units, 0 = none) or float32 metres. pose: 4 x 4 "
           "camera-to-world (OpenCV axes). detections: list of dicts with label, score, box [x0, y0, x1, "
           "y1], mask (bool H x W array or COCO RLE {'size', 'counts'}), optional id (default: list "
           "index), role, embedding. edge_scores: list of {'parent', 'child', 'score'} (the VLM's 2D edge "
           "scores, detection ids). Returns the frame's report (dict). Raises InputError naming the field.")
      .def("commit", &Session::commit, "Writes what is pending now (one transaction).")
      .def("finish", &Session::finish, "Stage 4 (hierarchy shaping), final edges, commit.")
      .def_property_readonly("scene_id", &Session::scene_id)
      .def_property_readonly("resume_after", &Session::resume_after,
                             "Frames at or before this index were committed by an earlier run (-1: none).")
      .def_property_readonly("node_count", &Session::node_count, "Nodes the engine holds now: active and tentative (db.node_counts() after a commit splits them); "
                             "retired (merged) nodes are not counted.")
      .def_property_readonly("edge_count", &Session::edge_count, "Edges written by the last commit.")
      .def("__repr__", &Session::repr);
}

}  // namespace fsg::py
