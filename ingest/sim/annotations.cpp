#include "ingest/sim/annotations.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fsg::sim {

using nlohmann::json;

bool AnnotatedBox::contains(const Eigen::Vector3d& p, double margin) const {
  const Eigen::Vector3d q = box.rotation.conjugate() * (p - box.center);
  return (q.cwiseAbs().array() <= box.half_extents.array() + margin).all();
}

Box3 AnnotatedBox::aabb() const {
  Box3 b;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    b.extend(box.center + box.rotation * s.cwiseProduct(box.half_extents));
  }
  return b;
}

int Annotations::index_of(const std::string& id) const {
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (boxes[i].id == id) return static_cast<int>(i);
  return -1;
}

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& field, const std::string& what) {
  throw std::runtime_error(path + ": " + field + ": " + what);
}

Eigen::Vector3d vec3(const json& j, const std::string& path, const std::string& field) {
  if (!j.is_array() || j.size() != 3) fail(path, field, "expected [x, y, z]");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    if (!j[static_cast<std::size_t>(k)].is_number()) fail(path, field, "expected numbers");
    v[k] = j[static_cast<std::size_t>(k)].get<double>();
  }
  if (!v.allFinite()) fail(path, field, "not finite");
  return v;
}

}  // namespace

Annotations read_annotations(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "(file)", "cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  json doc;
  try {
    doc = json::parse(ss.str());
  } catch (const json::parse_error& e) {
    fail(path, "(document)", std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.value("format", std::string()) != "fsg-annotations")
    fail(path, "format", "expected \"fsg-annotations\"");
  if (doc.value("version", 0) != 1) fail(path, "version", "expected 1");
  Annotations a;
  a.scene = doc.value("scene", std::string("annotated"));
  if (!doc.contains("boxes") || !doc["boxes"].is_array()) fail(path, "boxes", "expected an array");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < doc["boxes"].size(); ++i) {
    const json& j = doc["boxes"][i];
    const std::string f = "boxes[" + std::to_string(i) + "]";
    if (!j.is_object()) fail(path, f, "expected an object");
    AnnotatedBox b;
    if (!j.contains("id") || !j["id"].is_string()) fail(path, f + ".id", "expected a string");
    b.id = j["id"].get<std::string>();
    if (!ids.insert(b.id).second) fail(path, f + ".id", "duplicate id \"" + b.id + "\"");
    if (!j.contains("label") || !j["label"].is_string() || j["label"].get<std::string>().empty())
      fail(path, f + ".label", "expected a non-empty string");
    b.label = j["label"].get<std::string>();
    const auto role = parse_role(j.value("role", std::string()));
    if (!role) fail(path, f + ".role", "expected object, carrier or unit");
    b.role = *role;
    if (j.contains("parent") && !j["parent"].is_null()) {
      if (!j["parent"].is_string()) fail(path, f + ".parent", "expected a box id or null");
      b.parent = j["parent"].get<std::string>();
    }
    b.relation = j.value("relation", std::string());
    const auto kind = parse_edge_kind(j.value("kind", std::string("part")));
    if (!kind) fail(path, f + ".kind", "expected part or remote");
    b.kind = *kind;
    if (!j.contains("center")) fail(path, f + ".center", "missing");
    if (!j.contains("half_extents")) fail(path, f + ".half_extents", "missing");
    b.box.center = vec3(j["center"], path, f + ".center");
    b.box.half_extents = vec3(j["half_extents"], path, f + ".half_extents");
    if ((b.box.half_extents.array() <= 0).any()) fail(path, f + ".half_extents", "must be positive");
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (j.contains("axes")) {
      const json& ax = j["axes"];
      if (!ax.is_array() || ax.size() != 3) fail(path, f + ".axes", "expected 3 axis vectors");
      for (int k = 0; k < 3; ++k) r.col(k) = vec3(ax[static_cast<std::size_t>(k)], path, f + ".axes").normalized();
      if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 || r.determinant() < 0)
        fail(path, f + ".axes", "must be orthonormal and right-handed");
      // Re-orthonormalise what was given to 3 decimals.
      Eigen::Quaterniond q(r);
      b.box.rotation = q.normalized();
    }
    a.boxes.push_back(std::move(b));
  }
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    const AnnotatedBox& b = a.boxes[i];
    if (!b.parent.empty() && a.index_of(b.parent) < 0)
      fail(path, "boxes[" + std::to_string(i) + "].parent", "\"" + b.parent + "\" is not a box id");
    // Parent chains must end (no cycles).
    int steps = 0;
    for (int p = static_cast<int>(i); p >= 0 && !a.boxes[static_cast<std::size_t>(p)].parent.empty();
         p = a.index_of(a.boxes[static_cast<std::size_t>(p)].parent))
      if (++steps > static_cast<int>(a.boxes.size()))
        fail(path, "boxes[" + std::to_string(i) + "].parent", "parent links form a cycle");
  }
  return a;
}

SceneGraph annotations_ground_truth(const Annotations& a, const Eigen::Vector3d& up) {
  SceneGraph g;
  g.scene.name = a.scene;
  g.scene.up = up;
  g.scene.source = "annotations";
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    const AnnotatedBox& b = a.boxes[i];
    Node n;
    n.id = static_cast<NodeId>(i + 1);
    n.external_id = b.id;
    n.role = b.role;
    n.label = b.label;
    n.box = b.aabb();
    n.centroid = b.box.center;
    n.oriented_box = b.box;
    PointCloud pc;  // the box surface every 2 cm
    const Eigen::Vector3d& h = b.box.half_extents;
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = std::max(1, static_cast<int>(std::ceil(2 * h[u] / 0.02)));
      const int nv = std::max(1, static_cast<int>(std::ceil(2 * h[v] / 0.02)));
      for (int side : {-1, 1})
        for (int iu = 0; iu <= nu; ++iu)
          for (int iv = 0; iv <= nv; ++iv) {
            Eigen::Vector3d q;
            q[axis] = side * h[axis];
            q[u] = h[u] * (2.0 * iu / nu - 1.0);
            q[v] = h[v] * (2.0 * iv / nv - 1.0);
            pc.xyz.emplace_back((b.box.center + b.box.rotation * q).cast<float>());
          }
    }
    n.point_count = static_cast<std::int64_t>(pc.xyz.size());
    g.nodes.push_back(n);
    g.geometry.emplace_back(n.id, std::move(pc));
  }
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    const AnnotatedBox& b = a.boxes[i];
    if (b.parent.empty()) continue;
    Edge e;
    e.child_id = static_cast<NodeId>(i + 1);
    e.parent_id = static_cast<NodeId>(a.index_of(b.parent) + 1);
    e.kind = b.kind;
    e.relation = b.relation;
    g.edges.push_back(e);
  }
  return g;
}

}  // namespace fsg::sim
