// Ingest on the real 7-Scenes RedKitchen frames with detections projected from
// 3D box annotations (`fsg synth project`, examples/redkitchen-annotations.json):
// each annotated handle's node must hang under the node of its annotated door.
#include "tests/test_support.h"
#include "storage/store.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace fsg {
namespace {

struct Annotated {
  std::string id, label, parent;
  Role role{Role::Object};
  Eigen::Vector3d center{Eigen::Vector3d::Zero()};
};

std::vector<Annotated> read_annotations(const std::string& path) {
  const auto j = nlohmann::json::parse(test::read_text(path));
  std::vector<Annotated> out;
  for (const auto& b : j.at("boxes")) {
    Annotated a;
    a.id = b.at("id").get<std::string>();
    a.label = b.at("label").get<std::string>();
    if (b.contains("parent") && b["parent"].is_string()) a.parent = b["parent"].get<std::string>();
    a.role = *parse_role(b.at("role").get<std::string>());
    for (int k = 0; k < 3; ++k) a.center[k] = b.at("center").at(k).get<double>();
    out.push_back(a);
  }
  return out;
}

TEST(IngestRedKitchen, EachHandleHangsUnderItsDoor) {
  FSG_REQUIRE_SHARED(rk, "redkitchen");
  // The annotations are checked in and `fsg synth project` is built: a
  // missing one is a failure, never a skip (only ../shared may be absent).
  const std::string ann = test::source_path("examples/redkitchen-annotations.json");
  ASSERT_TRUE(std::filesystem::exists(ann)) << ann;
  test::TempDir dir;
  const auto proj = test::run_fsg("synth project " + rk + " --annotations " + ann + " --out " + dir.path("seq"));
  ASSERT_EQ(proj.exit_code, 0) << proj.err;
  const auto r = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("seq") + " --quiet --scene rk");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const auto boxes = read_annotations(ann);
  Store store = Store::open(dir.path("g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
  const auto nodes = store.nodes(store.get_scene("rk").id);
  auto nearest_box = [&](const Eigen::Vector3d& p, Role role) {
    const Annotated* best = nullptr;
    for (const auto& b : boxes)
      if (b.role == role && (!best || (b.center - p).norm() < (best->center - p).norm())) best = &b;
    return best;
  };
  int checked = 0;
  for (const auto& h : boxes) {
    if (h.role != Role::Unit || h.label != "handle") continue;
    // The handle node: the most observed unit node labelled handle within 10 cm of the box centre.
    const Node* node = nullptr;
    for (const Node& n : nodes)
      if (n.role == Role::Unit && n.label == "handle" && (n.centroid - h.center).norm() < 0.10 &&
          (!node || n.observation_count > node->observation_count))
        node = &n;
    ASSERT_TRUE(node) << "no handle node near " << h.id;
    const auto pe = store.parent_edges(node->id);
    ASSERT_EQ(pe.size(), 1u) << h.id;
    const Node parent = store.get_node(pe[0].parent_id);
    EXPECT_EQ(parent.role, Role::Carrier) << h.id << " hangs under " << parent.label;
    const Annotated* door = nearest_box(parent.centroid, Role::Carrier);
    ASSERT_TRUE(door);
    EXPECT_EQ(door->id, h.parent) << h.id << "'s parent node is nearest to " << door->id;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

}  // namespace
}  // namespace fsg
