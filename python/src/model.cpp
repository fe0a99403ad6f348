#include "python/src/model.h"
#include "python/src/repr_text.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <map>

namespace fsg::py {
namespace {

namespace pyb = pybind11;
using pyb::arg;

// The null parent (kNoNode) is None in Python.
pyb::object parent_or_none(NodeId id) { return id == kNoNode ? pyb::none() : pyb::object(pyb::int_(id)); }

pyb::array_t<float> points_array(const PointCloud& pc) {
  pyb::array_t<float> a({static_cast<pyb::ssize_t>(pc.xyz.size()), pyb::ssize_t{3}});
  if (!pc.xyz.empty()) std::memcpy(a.mutable_data(), pc.xyz.data(), pc.xyz.size() * sizeof(Eigen::Vector3f));
  return a;
}

pyb::array_t<std::uint8_t> colors_array(const PointCloud& pc) {
  pyb::array_t<std::uint8_t> a({static_cast<pyb::ssize_t>(pc.rgb.size()), pyb::ssize_t{3}});
  if (!pc.rgb.empty()) std::memcpy(a.mutable_data(), pc.rgb.data(), pc.rgb.size() * 3);
  return a;
}

// A property that reads one per-node list from the store on access.
template <class T>
auto node_read(std::vector<T> (Store::*read)(NodeId) const) {
  return [read](NodeHandle& n) { return n.db->with_store([&](const Store& s) { return (s.*read)(n.node.id); }); };
}

std::string parent_text(NodeId id) { return id == kNoNode ? "no parent" : "#" + std::to_string(id); }

pyb::list list3(const Eigen::Vector3d& v) {
  pyb::list out;
  for (int k = 0; k < 3; ++k) out.append(v[k]);
  return out;
}

std::string node_repr(const Node& n) {
  return "<fsg.Node #" + std::to_string(n.id) + (n.external_id.empty() ? "" : " (" + n.external_id + ")") + " '" +
         n.label + "' " + to_string(n.role) + ">";
}

}  // namespace

// The node's stored row as plain Python values (json.dumps takes it); what is
// read on access (points, candidates, edges, ...) stays out.
pyb::dict node_dict(const Node& n) {
  pyb::dict d;
  d["id"] = n.id;
  d["scene_id"] = n.scene_id;
  d["external_id"] = n.external_id;
  d["label"] = n.label;
  d["role"] = to_string(n.role);
  d["score"] = n.score;
  d["centroid"] = list3(n.centroid);
  d["box_min"] = list3(n.box.min);
  d["box_max"] = list3(n.box.max);
  d["point_count"] = n.point_count;
  d["observation_count"] = n.observation_count;
  d["first_frame"] = n.first_frame;
  d["last_frame"] = n.last_frame;
  d["status"] = to_string(n.status);
  d["existence"] = n.existence ? pyb::object(pyb::float_(*n.existence)) : pyb::none();
  d["tentative"] = n.tentative;
  return d;
}

const PointCloud& NodeHandle::points() {
  if (!cloud) {
    const NodeId id = node.id;
    std::optional<PointCloud> pc = db->with_store([&](const Store& s) { return s.geometry(id); });
    // Another thread may have loaded it while the GIL was released: keep the
    // first cloud, so references handed out earlier stay valid.
    if (!cloud) cloud = pc ? std::move(*pc) : PointCloud{};
  }
  return *cloud;
}

void register_model(pyb::module_& m) {
  pyb::class_<Scene>(m, "Scene", "A scene of the store: name, up axis, where it came from.")
      .def_readonly("id", &Scene::id, "Store id.")
      .def_readonly("name", &Scene::name, "Unique name (what `in scene \"...\"` and scene= take).")
      .def_readonly("up", &Scene::up, "Up axis (3,) float64.")
      .def_readonly("source", &Scene::source, "Where it came from: 'ingest:<path>', 'scenefun3d:<id>', ...")
      .def_readonly("config_json", &Scene::config_json, "The configuration an ingest used ('' when imported).")
      .def("__repr__", [](const Scene& s) { return "<fsg.Scene #" + std::to_string(s.id) + " '" + s.name + "'>"; });

  pyb::class_<Edge>(m, "Edge", "A functional edge child -> parent with its posterior and status.")
      .def_readonly("id", &Edge::id)
      .def_readonly("scene_id", &Edge::scene_id)
      .def_readonly("child_id", &Edge::child_id)
      .def_readonly("parent_id", &Edge::parent_id)
      .def_property_readonly("kind", [](const Edge& e) { return to_string(e.kind); }, "'part' or 'remote'.")
      .def_readonly("relation", &Edge::relation, "Free text, e.g. 'pull to open or close a drawer'.")
      .def_readonly("posterior", &Edge::posterior, "z of the chosen parent.")
      .def_readonly("log_odds", &Edge::log_odds, "Accumulated evidence L.")
      .def_readonly("decision", &Edge::decision, "Lambda = L + log z, with the model's own z before calibration.")
      .def_property_readonly("status", [](const Edge& e) { return to_string(e.status); },
                             "'provisional' or 'confirmed'.")
      .def("__repr__", [](const Edge& e) {
        return "<fsg.Edge #" + std::to_string(e.child_id) + " <- #" + std::to_string(e.parent_id) + " " +
               to_string(e.kind) + " p=" + std::to_string(e.posterior) + ">";
      });

  pyb::class_<Candidate>(m, "Candidate", "One entry of a child's candidate-parent distribution.")
      .def_readonly("child_id", &Candidate::child_id)
      .def_property_readonly("parent_id", [](const Candidate& c) { return parent_or_none(c.parent_id); },
                             "The candidate parent's id; None for the null parent ('no parent').")
      .def_readonly("probability", &Candidate::probability, "Posterior z_o.")
      .def_readonly("log_odds", &Candidate::log_odds, "L_o.")
      .def_readonly("observations", &Candidate::observations, "Frames in which the pair was seen in 2D.")
      .def_readonly("decision", &Candidate::decision, "Lambda_o.")
      .def("__repr__", [](const Candidate& c) {
        return "<fsg.Candidate #" + std::to_string(c.child_id) + " <- " + parent_text(c.parent_id) +
               " p=" + fixed(c.probability, 3) + " L=" + fixed(c.log_odds, 2) + " seen " +
               std::to_string(c.observations) + ">";
      });

  pyb::class_<CandidateSnapshot>(m, "CandidateSnapshot", "A candidate's posterior at one frame (history).")
      .def_readonly("child_id", &CandidateSnapshot::child_id)
      .def_readonly("frame", &CandidateSnapshot::frame)
      .def_property_readonly("parent_id", [](const CandidateSnapshot& c) { return parent_or_none(c.parent_id); },
                             "None for the null parent.")
      .def_readonly("probability", &CandidateSnapshot::probability)
      .def_readonly("log_odds", &CandidateSnapshot::log_odds)
      .def("__repr__", [](const CandidateSnapshot& c) {
        return "<fsg.CandidateSnapshot #" + std::to_string(c.child_id) + " <- " + parent_text(c.parent_id) +
               " at frame " + std::to_string(c.frame) + " p=" + fixed(c.probability, 3) + ">";
      });

  pyb::class_<Observation>(m, "Observation", "One sighting of a node in one frame.")
      .def_readonly("node_id", &Observation::node_id)
      .def_readonly("frame", &Observation::frame)
      .def_readonly("box2d", &Observation::box2d, "x0 y0 x1 y1 in pixels, (4,) float64.")
      .def_readonly("score", &Observation::score)
      .def_readonly("camera_position", &Observation::camera_position, "(3,) float64, scene frame.")
      .def_readonly("view_direction", &Observation::view_direction, "(3,) float64, unit, camera -> node.")
      .def("__repr__", [](const Observation& o) {
        return "<fsg.Observation #" + std::to_string(o.node_id) + " in frame " + std::to_string(o.frame) +
               " score=" + fixed(o.score, 3) + ">";
      });

  pyb::class_<NodeHandle, NodePtr>(m, "Node",
                                   "A stored node. Scalars are its row; points, colors, candidates, history, "
                                   "parents, children and observations are read on first access.")
      .def_property_readonly("id", [](const NodeHandle& n) { return n.node.id; })
      .def_property_readonly("scene_id", [](const NodeHandle& n) { return n.node.scene_id; })
      .def_property_readonly("external_id", [](const NodeHandle& n) { return n.node.external_id; },
                             "Id in the dataset it came from ('' when none).")
      .def_property_readonly("label", [](const NodeHandle& n) { return n.node.label; })
      .def_property_readonly("role", [](const NodeHandle& n) { return to_string(n.node.role); },
                             "'object', 'carrier' or 'unit'.")
      .def_property_readonly("score", [](const NodeHandle& n) { return n.node.score; }, "Detection score.")
      .def_property_readonly("centroid", [](const NodeHandle& n) { return n.node.centroid; },
                             "(3,) float64, metres in the scene frame (gravity-aligned, as stored).")
      .def_property_readonly("box_min", [](const NodeHandle& n) { return n.node.box.min; }, "(3,) float64, scene frame.")
      .def_property_readonly("box_max", [](const NodeHandle& n) { return n.node.box.max; }, "(3,) float64, scene frame.")
      .def_property_readonly("point_count", [](const NodeHandle& n) { return n.node.point_count; })
      .def_property_readonly("observation_count", [](const NodeHandle& n) { return n.node.observation_count; })
      .def_property_readonly("first_frame", [](const NodeHandle& n) { return n.node.first_frame; }, "-1: none.")
      .def_property_readonly("last_frame", [](const NodeHandle& n) { return n.node.last_frame; }, "-1: none.")
      .def_property_readonly("status", [](const NodeHandle& n) { return to_string(n.node.status); },
                             "'active', or 'retired' (merged into another node by reconciliation).")
      .def_property_readonly("existence", [](const NodeHandle& n) { return n.node.existence; },
                             "P(the node exists); None for imported graphs.")
      .def_property_readonly("tentative", [](const NodeHandle& n) { return n.node.tentative; },
                             "Existence still below its threshold: queries leave it out unless asked.")
      .def_property_readonly("points", [](NodeHandle& n) { return points_array(n.points()); },
                             "Fused points, (N, 3) float32, metres in the scene frame (gravity-aligned, as stored; a copy, "
                             "loaded once).")
      .def_property_readonly("colors", [](NodeHandle& n) { return colors_array(n.points()); },
                             "Point colours, (N, 3) uint8 RGB ((0, 3) when the node has none).")
      .def_property_readonly("candidates", node_read(&Store::candidates),
          "Candidate parents with their posteriors (list of Candidate).")
      .def_property_readonly("history", node_read(&Store::candidate_history),
          "The candidate distribution over frames (list of CandidateSnapshot).")
      .def_property_readonly("parents", node_read(&Store::parent_edges),
          "Edges to its parents (list of Edge).")
      .def_property_readonly("children", node_read(&Store::child_edges),
          "Edges from its children (list of Edge).")
      .def_property_readonly("observations", node_read(&Store::observations),
          "Its sightings (list of Observation).")
      .def("to_dict", [](const NodeHandle& n) { return node_dict(n.node); },
           "The node's row as a dict of plain values (json.dumps takes it): id, scene_id, external_id, "
           "label, role, score, centroid, box_min, box_max (lists of 3 floats, scene frame), point_count, "
           "observation_count, first_frame, last_frame, status, existence (None for imported graphs), "
           "tentative. Points, candidates, edges and observations stay out (read them as attributes).")
      .def("__repr__", [](const NodeHandle& n) { return node_repr(n.node); });

  pyb::class_<Graph>(m, "Graph", "A whole scene as Python objects: scene, nodes, edges, candidates.")
      .def_readonly("scene", &Graph::scene)
      .def_readonly("nodes", &Graph::nodes, "list of Node, by id.")
      .def_readonly("edges", &Graph::edges, "list of Edge.")
      .def_readonly("candidates", &Graph::candidates, "list of Candidate (every child's distribution).")
      .def(
          "node",
          [](const Graph& g, NodeId id) -> NodePtr {
            for (const NodePtr& n : g.nodes)
              if (n->node.id == id) return n;
            throw pyb::key_error("no node " + std::to_string(id) + " in scene '" + g.scene.name + "'");
          },
          arg("id"), "The node with this store id (KeyError when absent).")
      .def("__repr__", [](const Graph& g) {
        return "<fsg.Graph '" + g.scene.name + "': " + std::to_string(g.nodes.size()) + " nodes, " +
               std::to_string(g.edges.size()) + " edges>";
      });
}

}  // namespace fsg::py
