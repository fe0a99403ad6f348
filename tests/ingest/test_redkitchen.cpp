// Ingest on the real 7-Scenes RedKitchen frames with detections projected from
// 3D box annotations (`fsg synth project`, examples/redkitchen-annotations.json:
// the seven doors of the two runs of base cabinets, each with its bar handle):
// `handle <- door <- cabinet` answers each annotated handle exactly once, under
// its own door, and nothing else.
#include "tests/test_support.h"

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

namespace fsg {
namespace {

struct Annotated {
  std::string id, label, parent;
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
    for (int k = 0; k < 3; ++k) a.center[k] = b.at("center").at(k).get<double>();
    out.push_back(a);
  }
  return out;
}

Eigen::Vector3d vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// The annotated box of `label` whose centre is nearest to p.
const Annotated* nearest(const std::vector<Annotated>& boxes, const std::string& label, const Eigen::Vector3d& p) {
  const Annotated* best = nullptr;
  for (const auto& b : boxes)
    if (b.label == label && (!best || (b.center - p).norm() < (best->center - p).norm())) best = &b;
  return best;
}

TEST(IngestRedKitchen, EachHandleIsAnsweredOnceUnderItsOwnDoor) {
  FSG_REQUIRE_SHARED(rk, "redkitchen");
  const std::string ann = test::source_path("examples/redkitchen-annotations.json");
  test::TempDir dir;
  const auto proj = test::run_fsg("synth project " + rk + " --annotations " + ann + " --out " + dir.path("seq"));
  ASSERT_EQ(proj.exit_code, 0) << proj.err;
  const auto r = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("seq") + " --quiet --scene rk");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const auto boxes = read_annotations(ann);
  std::size_t handles = 0;
  for (const auto& b : boxes) handles += b.label == "handle";
  ASSERT_GE(handles, 7u);
  const auto rows = nlohmann::json::parse(
      test::fsg_out("query " + dir.path("g.fsg") + " --json 'handle <- door <- cabinet'"))["rows"];
  // One row per handle: each row lies on an annotated handle (within 6 cm of
  // its centre), no handle twice, and the door on the row's path is the
  // nearest annotated door to that handle's own door.
  EXPECT_EQ(rows.size(), handles) << rows.dump(1);
  std::map<std::string, int> answered;
  for (const auto& row : rows) {
    const Annotated* h = nearest(boxes, "handle", vec(row["centroid"]));
    ASSERT_TRUE(h);
    EXPECT_LT((h->center - vec(row["centroid"])).norm(), 0.06) << h->id << " " << row.dump();
    ++answered[h->id];
    ASSERT_EQ(row["path"].size(), 3u);
    const auto& door = row["path"][1];
    const auto d = nlohmann::json::parse(test::fsg_out("show " + dir.path("g.fsg") + " " +
                                                       std::to_string(door["id"].get<long long>()) + " --json"));
    const Annotated* own = nearest(boxes, "door", vec(d["centroid"]));
    ASSERT_TRUE(own);
    EXPECT_EQ(own->id, h->parent) << h->id << " hangs under a door nearest to " << own->id;
    EXPECT_FALSE(row["tentative"].get<bool>());
  }
  for (const auto& b : boxes)
    if (b.label == "handle") EXPECT_EQ(answered[b.id], 1) << b.id;
  // The scored view agrees: every annotated node is found and every
  // annotated edge holds between the matched nodes.
  const auto e = nlohmann::json::parse(test::fsg_out("eval " + dir.path("g.fsg") + " --gt " + dir.path("seq/gt.json") + " --json"));
  EXPECT_EQ(e["nodes"]["overall"]["hits"], e["nodes"]["overall"]["total"]);
  EXPECT_EQ(e["diagnostics"]["matched_triplets"]["hits"], e["diagnostics"]["matched_triplets"]["total"]);
}

}  // namespace
}  // namespace fsg
