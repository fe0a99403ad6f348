// fsg.to_open3d: a node's points as an open3d.geometry.PointCloud, and
// fsg.to_networkx: a graph or a query result as a networkx.MultiDiGraph, when
// the optional packages (Debian python3-open3d, python3-networkx) are importable.
#include "python/src/model.h"
#include "python/src/results.h"

#include <pybind11/numpy.h>

#include <set>
#include <tuple>

namespace fsg::py {
namespace {

namespace pyb = pybind11;

// The module, or ImportError saying which Debian package has it.
pyb::module_ import_optional(const char* module, const char* function, const char* package) {
  try {
    return pyb::module_::import(module);
  } catch (const pyb::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
    const std::string text = std::string("fsg.") + function + " needs the " + module +
                             " package (Debian: apt-get install " + package + ")";
    PyErr_SetString(PyExc_ImportError, text.c_str());
    throw pyb::error_already_set();
  }
}

// Edges point parent -> child, as the DOT export draws them (nx.descendants of
// an object are its parts); the key is the edge's kind, since a pair of nodes
// may hold both a part and a remote edge.
void add_edge(pyb::object& g, std::int64_t parent, std::int64_t child, const std::string& kind, pyb::dict attributes) {
  g.attr("add_edge")(parent, child, kind, **attributes);
}

pyb::object graph_to_networkx(const Graph& graph) {
  pyb::object g = import_optional("networkx", "to_networkx", "python3-networkx").attr("MultiDiGraph")();
  pyb::dict meta = g.attr("graph");
  meta["scene"] = graph.scene.name;
  meta["scene_id"] = graph.scene.id;
  meta["up"] = pyb::make_tuple(graph.scene.up.x(), graph.scene.up.y(), graph.scene.up.z());
  for (const NodePtr& n : graph.nodes) {
    pyb::dict a = node_dict(n->node);
    PyDict_DelItemString(a.ptr(), "id");  // the networkx node key
    g.attr("add_node")(n->node.id, **a);
  }
  for (const Edge& e : graph.edges) {
    pyb::dict a;
    a["id"] = e.id;
    a["child"] = e.child_id;
    a["parent"] = e.parent_id;
    a["kind"] = to_string(e.kind);
    a["relation"] = e.relation;
    a["posterior"] = e.posterior;
    a["log_odds"] = e.log_odds;
    a["decision"] = e.decision;
    a["status"] = to_string(e.status);
    add_edge(g, e.parent_id, e.child_id, to_string(e.kind), a);
  }
  return g;
}

pyb::object result_to_networkx(const ql::Result& result) {
  pyb::object g = import_optional("networkx", "to_networkx", "python3-networkx").attr("MultiDiGraph")();
  pyb::dict meta = g.attr("graph");
  meta["scene"] = result.scene();
  meta["count"] = result.total_rows();
  std::set<std::int64_t> answers;
  // Answers first, with their row's fields; rows are ranked, so a node that
  // answers twice keeps its best row.
  for (const ql::Row& row : result.rows()) {
    if (!answers.insert(row.id).second) continue;
    pyb::dict a = row_dict(row);
    PyDict_DelItemString(a.ptr(), "id");
    PyDict_DelItemString(a.ptr(), "path");
    a["answer"] = true;
    g.attr("add_node")(row.id, **a);
  }
  std::set<std::int64_t> steps;  // the other nodes of the chains, before any edge names them
  for (const ql::Row& row : result.rows())
    for (const ql::PathStep& s : row.path) {
      if (answers.count(s.id) || !steps.insert(s.id).second) continue;
      pyb::dict a;
      a["external_id"] = s.external_id;
      a["label"] = s.label;
      a["role"] = s.role;
      a["answer"] = false;
      g.attr("add_node")(s.id, **a);
    }
  std::set<std::tuple<std::int64_t, std::int64_t, std::string>> edges;
  for (const ql::Row& row : result.rows()) {
    for (std::size_t i = 0; i < row.path.size(); ++i) {
      const ql::PathStep& s = row.path[i];
      if (!s.posterior || i + 1 == row.path.size()) continue;
      const ql::PathStep& next = row.path[i + 1];
      // "<-": this step is the child of the next one; "->": its parent.
      const std::int64_t child = s.arrow == "->" ? next.id : s.id, parent = s.arrow == "->" ? s.id : next.id;
      if (!edges.emplace(parent, child, s.edge_kind).second) continue;
      pyb::dict a;
      a["child"] = child;
      a["parent"] = parent;
      a["kind"] = s.edge_kind;
      a["relation"] = s.relation;
      a["posterior"] = *s.posterior;
      add_edge(g, parent, child, s.edge_kind, a);
    }
  }
  return g;
}

}  // namespace

void register_interop(pyb::module_& m) {
  m.def(
      "to_open3d",
      [](const NodePtr& node) {
        pyb::module_ o3d = import_optional("open3d", "to_open3d", "python3-open3d");
        const PointCloud& pc = node->points();
        pyb::array_t<double> xyz({static_cast<pyb::ssize_t>(pc.xyz.size()), pyb::ssize_t{3}});
        auto x = xyz.mutable_unchecked<2>();
        for (std::size_t i = 0; i < pc.xyz.size(); ++i)
          for (int k = 0; k < 3; ++k) x(static_cast<pyb::ssize_t>(i), k) = pc.xyz[i][k];
        pyb::object cloud = o3d.attr("geometry").attr("PointCloud")();
        cloud.attr("points") = o3d.attr("utility").attr("Vector3dVector")(xyz);
        if (!pc.rgb.empty()) {
          pyb::array_t<double> rgb({static_cast<pyb::ssize_t>(pc.rgb.size()), pyb::ssize_t{3}});
          auto c = rgb.mutable_unchecked<2>();
          for (std::size_t i = 0; i < pc.rgb.size(); ++i)
            for (int k = 0; k < 3; ++k) c(static_cast<pyb::ssize_t>(i), k) = pc.rgb[i][k] / 255.0;
          cloud.attr("colors") = o3d.attr("utility").attr("Vector3dVector")(rgb);
        }
        return cloud;
      },
      pyb::arg("node"),
      "The node's points (and colours, scaled to [0, 1]) as an open3d.geometry.PointCloud, e.g. for "
      "open3d.visualization.draw_geometries([fsg.to_open3d(db.node(7))]). Raises ImportError when open3d "
      "is not installed (Debian: python3-open3d).");
  m.def("to_networkx", &graph_to_networkx, pyb::arg("graph"),
        "A Graph (db.graph(scene)) as a networkx.MultiDiGraph: one node per fsg node, keyed by its id, with "
        "the attributes of Node.to_dict(); one edge per fsg edge, pointing parent -> child (as the DOT "
        "export draws them), keyed by its kind ('part' or 'remote'), with attributes id, child, parent, "
        "kind, relation, posterior, log_odds, decision, status. G.graph holds scene, scene_id and up. "
        "Raises ImportError when networkx is not installed (Debian: python3-networkx).");
  m.def("to_networkx", &result_to_networkx, pyb::arg("result"),
        "A query Result as a networkx.MultiDiGraph of its rows' paths: the answer nodes (answer=True) with "
        "the fields of Row.to_dict() but path, the other nodes of their chains (answer=False) with "
        "external_id, label and role; the path edges parent -> child, keyed by kind, with child, parent, "
        "kind, relation and posterior. G.graph holds scene and count.");
}

}  // namespace fsg::py
