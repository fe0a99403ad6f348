#include "storage/interchange/hhofg_map.h"

#include "storage/interchange/graph_json.h"

#include "io/file.h"
#include "io/json_reader.h"
#include "io/npy.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace fsg {
namespace {

namespace fs = std::filesystem;
using io::NpyArray;
using io::NpyDtype;
using io::Value;

constexpr const char* kNodesJson = "map_nodes.json";
constexpr const char* kNodesNpz = "map_nodes.npz";
constexpr const char* kFinalGraph = "final_hierarchical_graph.json";
constexpr const char* kRemoteGraph = "remote_relation_graph.json";

std::optional<Role> role_of_letter(const std::string& s) {
  if (s == "O") return Role::Object;
  if (s == "C") return Role::Carrier;
  if (s == "U") return Role::Unit;
  return std::nullopt;
}

const char* letter(Role r) { return r == Role::Object ? "O" : r == Role::Carrier ? "C" : "U"; }

io::Document parse_file(const std::string& path) {
  return io::Document::parse(io::read_file(path), path);
}

struct MapNode {
  std::string id;
  Role role{Role::Object};
  std::string label;
  double confidence{1.0};
  std::int64_t observations{0};
  FrameIndex first{kNoFrame}, last{kNoFrame};
};

// The nodes of map_nodes.json in node_ids order (the order of the NPZ rows).
std::vector<MapNode> read_map_nodes(const std::string& path) {
  const io::Document doc = parse_file(path);
  const Value root = doc.root();
  root.object();
  const Value ids = root.at("node_ids");
  ids.array();
  std::map<std::string, std::size_t> row;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string id = ids[i].nonempty_text();
    if (!row.emplace(id, i).second) ids[i].fail("duplicate node id \"" + id + "\"");
  }
  std::vector<MapNode> out(ids.size());
  std::vector<bool> seen(ids.size(), false);
  const Value nodes = root.at("nodes");
  nodes.array();
  if (nodes.size() != ids.size())
    nodes.fail(std::to_string(nodes.size()) + " nodes, but node_ids lists " + std::to_string(ids.size()));
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Value n = nodes[k];
    n.object();
    const Value idv = n.at("node_id");
    const std::string id = idv.nonempty_text();
    const auto it = row.find(id);
    if (it == row.end()) idv.fail("\"" + id + "\" is not in node_ids");
    if (seen[it->second]) idv.fail("duplicate node \"" + id + "\"");
    seen[it->second] = true;
    MapNode& m = out[it->second];
    m.id = id;
    const Value role = n.at("role");
    const auto r = role_of_letter(role.text());
    if (!r) role.fail("unknown role \"" + role.text() + "\" (expected O, C or U)");
    m.role = *r;
    m.label = n.at("top_label").nonempty_text();
    if (auto c = n.get("graph_node_confidence")) {
      const double v = c->number();
      if (v < 0.0 || v > 1.0) c->fail(io::format_number(v) + " is outside [0, 1]");
      if (v > 0.0) m.confidence = v;  // 0: never evaluated
    }
    if (auto c = n.get("obs_count")) m.observations = c->integer(0);
    if (auto f = n.get("first_seen_frame")) m.first = f->integer(kNoFrame);
    if (auto f = n.get("last_seen_frame")) m.last = f->integer(kNoFrame);
  }
  return out;
}

struct Arrays {
  std::vector<std::int64_t> offsets;
  NpyArray points, colours, centroids, bbox_min, bbox_max;
  std::optional<NpyArray> features;
};

Arrays read_arrays(const std::string& path, std::size_t n) {
  const io::NpzArchive z = io::NpzArchive::open_file(path);
  Arrays a;
  const NpyArray off = z.read("point_offsets");
  off.expect_dtype({NpyDtype::Int64, NpyDtype::Int32});
  off.expect_shape({static_cast<long long>(n + 1)});
  a.points = z.read("points_world");
  a.points.expect_dtype({NpyDtype::Float32, NpyDtype::Float64});
  a.points.expect_shape({-1, 3});
  a.colours = z.read("colors_rgb");
  a.colours.expect_dtype({NpyDtype::Float32, NpyDtype::Float64, NpyDtype::UInt8});
  a.colours.expect_shape({static_cast<long long>(a.points.dim(0)), 3});
  const std::size_t total = a.points.dim(0);
  for (std::size_t i = 0; i <= n; ++i) {
    const std::int64_t v = off.integer(i);
    const std::int64_t prev = i ? a.offsets.back() : 0;
    if ((i == 0 && v != 0) || v < prev || static_cast<std::uint64_t>(v) > total)
      off.fail("element " + std::to_string(i),
               std::to_string(v) + (i == 0 ? " (the first offset must be 0)"
                                           : " is not between the previous offset " + std::to_string(prev) +
                                                 " and the " + std::to_string(total) + " rows of points_world"));
    a.offsets.push_back(v);
  }
  if (static_cast<std::size_t>(a.offsets.back()) != total)
    off.fail("element " + std::to_string(n), "the last offset " + std::to_string(a.offsets.back()) +
                                                 " does not match the " + std::to_string(total) +
                                                 " rows of points_world");
  for (auto* arr : {&a.centroids, &a.bbox_min, &a.bbox_max}) {
    const char* name = arr == &a.centroids ? "centroids" : arr == &a.bbox_min ? "bbox_min" : "bbox_max";
    *arr = z.read(name);
    arr->expect_dtype({NpyDtype::Float32, NpyDtype::Float64});
    arr->expect_shape({static_cast<long long>(n), 3});
  }
  if (z.has("semantic_features")) {
    a.features = z.read("semantic_features");
    a.features->expect_dtype({NpyDtype::Float32, NpyDtype::Float64});
    if (n > 0) a.features->expect_shape({static_cast<long long>(n), -1});
  }
  return a;
}

Eigen::Vector3d row3(const NpyArray& a, std::size_t i, const std::string& what) {
  const Eigen::Vector3d v(a.number(3 * i), a.number(3 * i + 1), a.number(3 * i + 2));
  if (!v.allFinite()) a.fail("row " + std::to_string(i), what + " is not finite");
  return v;
}

// The ids of a graph stage's "nodes" list: strings, or objects with node_id.
std::vector<std::pair<std::string, Value>> stage_node_ids(const Value& nodes) {
  nodes.array();
  std::vector<std::pair<std::string, Value>> out;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Value n = nodes[i];
    if (n.is_string()) out.emplace_back(n.nonempty_text(), n);
    else out.emplace_back(n.at("node_id").nonempty_text(), n.at("node_id"));
  }
  return out;
}

struct Reader {
  std::string dir;
  std::vector<MapNode> map;
  std::map<std::string, std::size_t> row_of;  // map node id -> row
  SceneGraph g;
  std::map<std::string, NodeId> id_of;  // graph node id -> scene node id
  std::set<std::tuple<NodeId, NodeId, EdgeKind, std::string>> seen;

  std::string file(const char* name) const { return (fs::path(dir) / name).string(); }

  void add_edges(const Value& edges, bool remote_only) {
    edges.array();
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const Value e = edges[i];
      e.object();
      const Value type = e.at("edge_type");
      const std::string t = type.text();
      const bool remote = t == "remote";
      if (!remote && t != "O-C" && t != "C-U" && t != "O-U")
        type.fail("unknown edge_type \"" + t + "\" (expected O-C, C-U, O-U or remote)");
      if (remote_only && !remote) type.fail("\"" + t + "\" in the remote stage (expected remote)");
      const auto endpoint = [&](const char* key) {
        const Value v = e.at(key);
        const std::string id = v.nonempty_text();
        const auto it = id_of.find(id);
        if (it == id_of.end())
          v.fail("\"" + id + "\" is not a node of " + std::string(kFinalGraph) + " with geometry in " + kNodesJson);
        return std::pair{it->second, v};
      };
      const auto [child, cv] = endpoint("child_node_id");
      const auto [parent, pv] = endpoint("parent_node_id");
      if (child == parent) e.fail("a node cannot be its own parent");
      const Node& cn = g.nodes[static_cast<std::size_t>(child - 1)];
      const Node& pn = g.nodes[static_cast<std::size_t>(parent - 1)];
      if (!remote && (letter(pn.role) + std::string("-") + letter(cn.role)) != t)
        type.fail("\"" + t + "\" joins a " + to_string(pn.role) + " parent and a " + to_string(cn.role) + " child");
      Edge edge;
      edge.child_id = child;
      edge.parent_id = parent;
      edge.kind = remote ? EdgeKind::Remote : EdgeKind::Part;
      if (auto r = e.get("relation_text")) edge.relation = r->text();
      // The confidence of the decision that chose the edge, where the stage has one.
      edge.posterior = 1.0;
      for (const char* k : {"posterior", "hierarchy_score", "remote_score"})
        if (auto v = e.get(k)) {
          edge.posterior = v->number();
          if (edge.posterior < 0.0 || edge.posterior > 1.0)
            v->fail(io::format_number(edge.posterior) + " is outside [0, 1]");
          break;
        }
      if (auto v = e.get("log_odds")) edge.log_odds = v->number();
      if (auto v = e.get("lambda_score")) edge.decision = v->number();
      bool provisional = false;
      if (auto s = e.get("status")) {
        const std::string st = s->text();
        if (st != "confirmed" && st != "provisional") s->fail("unknown status \"" + st + "\" (expected confirmed or provisional)");
        provisional = st == "provisional";
      }
      if (auto p = e.get("provisional")) provisional = provisional || p->boolean();
      if (auto f = e.get("functional_status")) {
        const std::string fst = f->text();
        if (fst != "complete" && fst != "pending") f->fail("unknown functional_status \"" + fst + "\" (expected complete or pending)");
        provisional = provisional || fst == "pending";  // no relation text yet
      }
      edge.status = provisional ? EdgeStatus::Provisional : EdgeStatus::Confirmed;
      // A remote edge of the final graph is also in the remote stage: once is enough.
      if (!seen.emplace(child, parent, edge.kind, edge.relation).second) {
        if (remote_only) continue;
        e.fail("duplicate edge " + cv.text() + " -> " + pv.text());
      }
      g.edges.push_back(edge);
    }
  }

  void read() {
    map = read_map_nodes(file(kNodesJson));
    for (std::size_t i = 0; i < map.size(); ++i) row_of[map[i].id] = i;
    const Arrays a = read_arrays(file(kNodesNpz), map.size());
    const io::Document graph = parse_file(file(kFinalGraph));
    const Value root = graph.root();
    root.object();
    for (const auto& [id, where] : stage_node_ids(root.at("nodes"))) {
      const auto it = row_of.find(id);
      if (it == row_of.end()) where.fail("\"" + id + "\" has no geometry in " + std::string(kNodesJson));
      if (id_of.count(id)) where.fail("duplicate node \"" + id + "\"");
      const MapNode& m = map[it->second];
      const std::size_t r = it->second;
      Node n;
      n.id = static_cast<NodeId>(g.nodes.size() + 1);
      n.external_id = id;
      n.role = m.role;
      n.label = m.label;
      n.score = m.confidence;
      n.observation_count = m.observations;
      n.first_frame = m.first;
      n.last_frame = m.last;
      n.box = Box3::from_min_max(row3(a.bbox_min, r, "bbox_min"), row3(a.bbox_max, r, "bbox_max"));
      if (n.box.is_empty()) a.bbox_min.fail("row " + std::to_string(r), "bbox_min exceeds bbox_max");
      n.centroid = row3(a.centroids, r, "centroid");
      PointCloud pc;
      for (auto k = static_cast<std::size_t>(a.offsets[r]); k < static_cast<std::size_t>(a.offsets[r + 1]); ++k) {
        const Eigen::Vector3d p = row3(a.points, k, "point");
        pc.xyz.emplace_back(p.cast<float>());
        std::array<std::uint8_t, 3> c{};
        for (std::size_t ch = 0; ch < 3; ++ch) {
          const double v = a.colours.number(3 * k + ch);
          if (!std::isfinite(v)) a.colours.fail("row " + std::to_string(k), "colour is not finite");
          c[ch] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
        }
        pc.rgb.push_back(c);
      }
      n.point_count = static_cast<std::int64_t>(pc.xyz.size());
      id_of[id] = n.id;
      g.nodes.push_back(n);
      if (!pc.xyz.empty()) g.geometry.emplace_back(n.id, std::move(pc));
    }
    add_edges(root.at("edges"), false);
    if (fs::exists(file(kRemoteGraph))) {
      const io::Document remote = parse_file(file(kRemoteGraph));
      add_edges(remote.root().at("edges"), true);
    }
    if (auto cycle = find_parent_cycle(g.nodes, g.edges)) {
      std::string loop;
      for (NodeId n : cycle->nodes)
        loop += (loop.empty() ? "" : " -> ") + g.nodes[static_cast<std::size_t>(n - 1)].external_id;
      throw FormatError(file(kFinalGraph) + ": edges: close a cycle of parent edges (" + loop + ")");
    }
  }
};

std::string scene_name_of(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p.filename() == "map" && !p.parent_path().filename().empty()) return p.parent_path().filename().string();
  return p.filename().string();
}

}  // namespace

bool is_hhofg_map(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && fs::exists(fs::path(path) / kNodesJson, ec);
}

SceneGraph read_hhofg_map(const std::string& map_dir) {
  if (!is_hhofg_map(map_dir))
    throw FormatError(map_dir + ": not a reference map folder (it has no " + std::string(kNodesJson) + ")");
  Reader r;
  r.dir = map_dir;
  try {
    r.read();
  } catch (const io::InputError& e) {
    throw FormatError(e.what());
  }
  r.g.scene.name = scene_name_of(map_dir);
  r.g.scene.up = {0.0, 0.0, 1.0};
  r.g.scene.source = "hhofg:" + map_dir;
  return std::move(r.g);
}

std::vector<std::pair<std::string, std::vector<float>>> read_hhofg_label_embeddings(const std::string& map_dir) {
  Reader r;
  r.dir = map_dir;
  std::map<std::string, std::vector<double>> sum;
  try {
    r.map = read_map_nodes(r.file(kNodesJson));
    const Arrays a = read_arrays(r.file(kNodesNpz), r.map.size());
    if (!a.features || r.map.empty()) return {};
    const std::size_t dim = a.features->dim(1);
    if (dim == 0) return {};
    const io::Document graph = parse_file(r.file(kFinalGraph));
    std::set<std::string> in_graph;
    for (const auto& [id, where] : stage_node_ids(graph.root().at("nodes"))) in_graph.insert(id);
    for (std::size_t i = 0; i < r.map.size(); ++i) {
      if (!in_graph.count(r.map[i].id)) continue;
      double norm = 0;
      for (std::size_t k = 0; k < dim; ++k) norm += std::pow(a.features->number(i * dim + k), 2);
      norm = std::sqrt(norm);
      if (!std::isfinite(norm))
        a.features->fail("row " + std::to_string(i), "the feature is not finite");
      if (norm == 0) continue;  // a node without a feature
      auto& s = sum[r.map[i].label];
      s.resize(dim, 0.0);
      for (std::size_t k = 0; k < dim; ++k) s[k] += a.features->number(i * dim + k) / norm;
    }
  } catch (const io::InputError& e) {
    throw FormatError(e.what());
  }
  std::vector<std::pair<std::string, std::vector<float>>> out;
  for (const auto& [label, s] : sum) {
    double norm = 0;
    for (double v : s) norm += v * v;
    if (norm == 0) continue;
    std::vector<float> v;
    for (double x : s) v.push_back(static_cast<float>(x / std::sqrt(norm)));
    out.emplace_back(label, std::move(v));
  }
  return out;
}

}  // namespace fsg
