#include "ingest/sim/sim_scene.h"

#include "ingest/sim/vocabulary.h"

#include <cmath>

namespace fsg::sim {

std::vector<std::vector<int>> SimScene::part_children() const {
  std::vector<std::vector<int>> c(instances.size());
  for (std::size_t i = 0; i < instances.size(); ++i)
    if (instances[i].parent >= 0 && instances[i].kind == EdgeKind::Part)
      c[static_cast<std::size_t>(instances[i].parent)].push_back(static_cast<int>(i));
  return c;
}

std::vector<int> SimScene::part_subtree(int instance) const {
  const auto children = part_children();
  std::vector<int> out{instance};
  for (std::size_t k = 0; k < out.size(); ++k)
    for (int c : children[static_cast<std::size_t>(out[k])]) out.push_back(c);
  return out;
}

Box3 SimScene::subtree_box(int instance) const {
  Box3 b;
  for (int i : part_subtree(instance))
    for (int p : instances[static_cast<std::size_t>(i)].primitives) b.extend(primitives[static_cast<std::size_t>(p)].bounds());
  return b;
}

int SceneBuilder::instance(const std::string& external_id, const std::string& label, Role role, int parent,
                           const std::string& relation, EdgeKind kind) {
  SimInstance in;
  in.external_id = external_id;
  in.label = label;
  in.role = role;
  in.parent = parent;
  in.relation = relation;
  in.kind = kind;
  s_.instances.push_back(std::move(in));
  return static_cast<int>(s_.instances.size()) - 1;
}

void SceneBuilder::box(int instance, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Rgb colour) {
  Primitive p;
  p.shape = Primitive::Shape::Box;
  p.center = 0.5 * (lo + hi);
  p.half = 0.5 * (hi - lo).cwiseAbs();
  p.colour = colour;
  p.instance = instance;
  if (instance >= 0) s_.instances[static_cast<std::size_t>(instance)].primitives.push_back(static_cast<int>(s_.primitives.size()));
  s_.primitives.push_back(p);
}

void SceneBuilder::cylinder(int instance, const Eigen::Vector3d& center, double radius, double half_length, int axis,
                            Rgb colour) {
  Primitive p;
  p.shape = Primitive::Shape::Cylinder;
  p.center = center;
  p.half = Eigen::Vector3d::Constant(radius);
  p.half[axis] = half_length;
  p.axis = axis;
  p.colour = colour;
  p.instance = instance;
  if (instance >= 0) s_.instances[static_cast<std::size_t>(instance)].primitives.push_back(static_cast<int>(s_.primitives.size()));
  s_.primitives.push_back(p);
}

void SceneBuilder::room(const Eigen::Vector3d& size, Rgb wall, Rgb floor) {
  const double t = 0.1;  // wall thickness
  box(-1, {-t, -t, -t}, {size.x() + t, size.y() + t, 0}, floor);
  box(-1, {-t, -t, size.z()}, {size.x() + t, size.y() + t, size.z() + t}, Rgb{235, 235, 230});
  box(-1, {-t, -t, 0}, {0, size.y() + t, size.z()}, wall);
  box(-1, {size.x(), -t, 0}, {size.x() + t, size.y() + t, size.z()}, wall);
  box(-1, {0, -t, 0}, {size.x(), 0, size.z()}, wall);
  box(-1, {0, size.y(), 0}, {size.x(), size.y() + t, size.z()}, wall);
}

namespace {

// Samples the primitive's surface on a grid of the given spacing.
void sample_surface(const Primitive& p, double spacing, PointCloud& out) {
  auto steps = [&](double len) { return std::max(1, static_cast<int>(std::ceil(len / spacing))); };
  auto push = [&](const Eigen::Vector3d& v) {
    out.xyz.emplace_back(v.cast<float>());
    out.rgb.push_back(p.colour);
  };
  if (p.shape == Primitive::Shape::Box) {
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const int nb = steps(2 * p.half[b]), nc = steps(2 * p.half[c]);
      for (int side : {-1, 1})
        for (int i = 0; i <= nb; ++i)
          for (int j = 0; j <= nc; ++j) {
            Eigen::Vector3d v = p.center;
            v[a] += side * p.half[a];
            v[b] += p.half[b] * (2.0 * i / nb - 1.0);
            v[c] += p.half[c] * (2.0 * j / nc - 1.0);
            push(v);
          }
    }
    return;
  }
  const int a = p.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  const double r = p.half[b];
  const int na = steps(2 * p.half[a]), nt = std::max(8, steps(2 * M_PI * r)), nr = steps(r);
  for (int i = 0; i <= na; ++i)
    for (int k = 0; k < nt; ++k) {
      const double th = 2 * M_PI * k / nt;
      Eigen::Vector3d v = p.center;
      v[a] += p.half[a] * (2.0 * i / na - 1.0);
      v[b] += r * std::cos(th);
      v[c] += r * std::sin(th);
      push(v);
    }
  for (int side : {-1, 1})
    for (int ir = 0; ir < nr; ++ir)
      for (int k = 0; k < nt; ++k) {
        const double rr = r * ir / nr, th = 2 * M_PI * k / nt;
        Eigen::Vector3d v = p.center;
        v[a] += side * p.half[a];
        v[b] += rr * std::cos(th);
        v[c] += rr * std::sin(th);
        push(v);
      }
}

}  // namespace

SceneGraph ground_truth(const SimScene& scene, const std::string& name, double spacing, std::size_t max_points) {
  SceneGraph g;
  g.scene.name = name;
  g.scene.up = Eigen::Vector3d(0, 0, 1);
  g.scene.source = "synth:" + scene.kind + ":seed=" + std::to_string(scene.seed);
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const SimInstance& in = scene.instances[i];
    Node n;
    n.id = static_cast<NodeId>(i + 1);
    n.external_id = in.external_id;
    n.role = in.role;
    n.label = in.truth_label.empty() ? ground_truth_label(in.label) : in.truth_label;
    n.score = 1.0;
    n.box = scene.subtree_box(static_cast<int>(i));
    PointCloud cloud;
    for (int k : scene.part_subtree(static_cast<int>(i)))
      for (int p : scene.instances[static_cast<std::size_t>(k)].primitives)
        sample_surface(scene.primitives[static_cast<std::size_t>(p)], spacing, cloud);
    if (cloud.xyz.size() > max_points) {  // deterministic thinning: every k-th point
      PointCloud thin;
      const double stride = static_cast<double>(cloud.xyz.size()) / static_cast<double>(max_points);
      for (std::size_t k = 0; k < max_points; ++k) {
        const auto src = static_cast<std::size_t>(static_cast<double>(k) * stride);
        thin.xyz.push_back(cloud.xyz[src]);
        thin.rgb.push_back(cloud.rgb[src]);
      }
      cloud = std::move(thin);
    }
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : cloud.xyz) c += p.cast<double>();
    n.centroid = cloud.xyz.empty() ? n.box.center() : Eigen::Vector3d(c / static_cast<double>(cloud.xyz.size()));
    n.point_count = static_cast<std::int64_t>(cloud.xyz.size());
    g.nodes.push_back(n);
    g.geometry.emplace_back(n.id, std::move(cloud));
  }
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const SimInstance& in = scene.instances[i];
    if (in.parent < 0) continue;
    Edge e;
    e.scene_id = 0;
    e.child_id = static_cast<NodeId>(i + 1);
    e.parent_id = static_cast<NodeId>(in.parent + 1);
    e.kind = in.kind;
    e.relation = in.relation;
    e.posterior = 1.0;
    e.status = EdgeStatus::Confirmed;
    g.edges.push_back(e);
  }
  return g;
}

}  // namespace fsg::sim
