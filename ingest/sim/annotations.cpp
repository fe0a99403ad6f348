#include "ingest/sim/annotations.h"

#include "io/file.h"
#include "io/json_reader.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace fsg::sim {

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

// The ground truth samples each box's surface every 2 cm: a box of a few
// kilometres would take all memory. No annotated part of a room is this big.
constexpr double kMaxHalfExtent = 50.0;  // m

Annotations read_document(const std::string& text, const std::string& path) {
  const io::Document doc = io::Document::parse(text, path);
  const io::Value root = doc.root();
  root.object();
  if (!root.has("format") || !root.at("format").is_string() || root.at("format").text() != "fsg-annotations")
    (root.has("format") ? root.at("format") : root).fail("expected \"fsg-annotations\"");
  if (root.at("version").integer() != 1) root.at("version").fail("expected 1");
  Annotations a;
  a.scene = root.get("scene") ? root.at("scene").nonempty_text() : std::string("annotated");
  const io::Value boxes = root.at("boxes");
  boxes.array();
  std::set<std::string> ids;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const io::Value j = boxes[i];
    j.object();
    AnnotatedBox b;
    b.id = j.at("id").text();
    if (!ids.insert(b.id).second) j.at("id").fail("duplicate id \"" + b.id + "\"");
    b.label = j.at("label").nonempty_text();
    const auto role = parse_role(j.get("role") ? j.at("role").text() : std::string());
    if (!role) (j.get("role") ? j.at("role") : j).fail("expected a role: object, carrier or unit");
    b.role = *role;
    if (auto p = j.get("parent")) b.parent = p->text();
    if (auto r = j.get("relation")) b.relation = r->text();
    const auto kind = parse_edge_kind(j.get("kind") ? j.at("kind").text() : std::string("part"));
    if (!kind) j.at("kind").fail("expected part or remote");
    b.kind = *kind;
    b.box.center = j.at("center").vec3();
    const io::Value he = j.at("half_extents");
    b.box.half_extents = he.vec3();
    if ((b.box.half_extents.array() <= 0).any()) he.fail("must be positive");
    if ((b.box.half_extents.array() > kMaxHalfExtent).any()) he.fail("must be at most 50 m");
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (auto ax = j.get("axes")) {
      if (!ax->is_array() || ax->size() != 3) ax->fail("expected 3 axis vectors");
      for (std::size_t k = 0; k < 3; ++k) {
        const Eigen::Vector3d axis = (*ax)[k].vec3();
        if (axis.norm() < 1e-9) (*ax)[k].fail("is the zero vector");
        r.col(static_cast<Eigen::Index>(k)) = axis.normalized();
      }
      if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 || r.determinant() < 0)
        ax->fail("must be orthonormal and right-handed");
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

}  // namespace

Annotations read_annotations(const std::string& path) {
  try {
    return read_document(io::read_file(path, "annotations"), path);
  } catch (const io::InputError& e) {
    throw std::runtime_error(e.what());
  }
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
