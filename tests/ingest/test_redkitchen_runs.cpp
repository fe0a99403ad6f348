// RedKitchen with the run-level annotation (examples/redkitchen-runs-annotations.json:
// each run of base cabinets one cabinet with all its doors, the table with its
// objects), realistic profile, detector seed 7: on main at a7247d5 cabinet run
// 2 was two nodes (the larger thinned to 40 mm voxels, so only half of the
// other's points lay within the 2 cm point radius) and the table two (a view
// whose mask bled onto a chair failed the growth test). Each is one node now
// (docs/method.md, "Reconciliation": reconcile.overlap_voxels, stray_quantile,
// and absorbed detections not counted as sightings).
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace fsg {
namespace {

// Is p inside the ground-truth node's box (scene frame, as gt.json is) grown by `pad`?
bool centroid_inside(const nlohmann::json& p, const nlohmann::json& gt_node, double pad) {
  for (std::size_t k = 0; k < 3; ++k)
    if (p[k].get<double>() < gt_node["box_min"][k].get<double>() - pad ||
        p[k].get<double>() > gt_node["box_max"][k].get<double>() + pad)
      return false;
  return true;
}

TEST(IngestRedKitchenRuns, CabinetRunAndTableOnceSplitAreOneNodeEach) {
  FSG_REQUIRE_SHARED(rk, "redkitchen");
  const std::string ann = test::source_path("examples/redkitchen-runs-annotations.json");
  ASSERT_TRUE(std::filesystem::exists(ann)) << ann;
  test::TempDir dir;
  // As scripts/make-bench-suite.sh --profile realistic writes redkitchen-s7.
  const auto proj = test::run_fsg("synth project " + rk + " --annotations " + ann + " --out " + dir.path("seq") +
                                  " --seed 7 --profile realistic");
  ASSERT_EQ(proj.exit_code, 0) << proj.err;
  const std::string db = dir.path("g.fsg");
  const auto r = test::run_fsg("ingest " + db + " " + dir.path("seq") + " --quiet --scene rk");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const auto gt = nlohmann::json::parse(test::read_text(dir.path("seq/gt.json")));
  const auto& scene = gt.contains("scenes") ? gt["scenes"][0] : gt;
  // The non-tentative rows answering the run's or the table's label whose
  // centroid lies inside its annotated box (5 cm margin), as
  // scripts/redkitchen-run-targets.py counts them.
  const auto nodes_in = [&](const std::string& external_id, const std::string& label) {
    const nlohmann::json* box = nullptr;
    for (const auto& n : scene["nodes"])
      if (n["external_id"] == external_id) box = &n;
    EXPECT_TRUE(box) << "no " << external_id << " in gt.json";
    std::vector<long long> out;
    if (!box) return out;
    const auto answer = nlohmann::json::parse(test::fsg_out("query " + db + " --json " + label));
    for (const auto& row : answer["rows"])
      if (centroid_inside(row["centroid"], *box, 0.05)) out.push_back(row["id"].get<long long>());
    return out;
  };
  EXPECT_EQ(nodes_in("cabinet-1", "cabinet").size(), 1u);
  EXPECT_EQ(nodes_in("cabinet-2", "cabinet").size(), 1u) << "cabinet run 2 (split in two at a7247d5)";
  EXPECT_EQ(nodes_in("table", "table").size(), 1u) << "the table (split in two at a7247d5)";
}

}  // namespace
}  // namespace fsg
