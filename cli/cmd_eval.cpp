// `fsg eval DB --gt GT.json [--scene S] [--json]`: the paper's retrieval protocol
// (docs/evaluation.md) for a stored scene against a ground-truth graph.
#include "cli/command.h"
#include "cli/common.h"
#include "engine/eval/evaluation.h"
#include "engine/labels/label_similarity.h"
#include "storage/interchange/graph_json.h"
#include "storage/scene_frame.h"

#include <cstdio>
#include <iostream>

namespace fsg::cli {
namespace {

// Every rate in --json is a percentage, named so in its key (null when there is nothing to count).
nlohmann::json percent_or_null(std::size_t total, double percent) {
  return total ? nlohmann::json(percent) : nlohmann::json(nullptr);
}
nlohmann::json recall_json(const eval::Recall& r) {
  return {{"recall_percent", percent_or_null(r.total, r.percent())}, {"hits", r.hits}, {"total", r.total}};
}

std::string row(const std::string& name, const eval::Recall& r) {
  char buf[128];
  if (r.total == 0) std::snprintf(buf, sizeof buf, "  %-22s      -   %5zu / %zu\n", name.c_str(), r.hits, r.total);
  else std::snprintf(buf, sizeof buf, "  %-22s %5.1f%%   %5zu / %zu\n", name.c_str(), r.percent(), r.hits, r.total);
  return buf;
}

SceneGraph pick_ground_truth(const std::string& path, const std::string& scene_name) {
  std::vector<SceneGraph> graphs = read_graph_json_file(path);
  if (graphs.size() == 1) return std::move(graphs.front());
  for (SceneGraph& g : graphs)
    if (g.scene.name == scene_name) return std::move(g);
  throw FormatError(path + ": holds " + std::to_string(graphs.size()) + " scenes and none is named '" + scene_name + "'");
}

}  // namespace

Command eval_command() {
  CommandSpec spec{"eval",
                   "DB --gt GT.json [--scene S] [--json] [--confirmed-only]",
                   "Evaluate a stored scene against a ground-truth graph with the paper's retrieval\n"
                   "protocol: node recall (objects, carriers, units, tabletop, overall) and triplet\n"
                   "recall (hierarchical, tabletop, overall), one-to-one Hungarian matching; plus\n"
                   "false nodes and the wrong-parent rate of matched units. See docs/evaluation.md.",
                   {{"gt", "FILE", "ground truth (fsg-graph JSON, e.g. a synthetic sequence's gt.json)", 0, true},
                    {"scene", "NAME|ID", "the stored scene (default: the only one)"},
                    {"json", "", "print a JSON object instead of the table (rates in percent)"},
                    {"confirmed-only", "", "count only confirmed predicted edges"}},
                   1,
                   1};
  return {spec, [](const Args& a) {
            const auto gt_path = a.value("gt");  // required: Args::parse checked it
            Store store = open_store_for_reading(a.positional(0));
            const Scene scene = resolve_scene(store, a.value("scene"));
            SceneGraph predicted = store.read_scene_graph(scene.id, false);
            SceneGraph truth = pick_ground_truth(*gt_path, scene.name);
            // Both in their gravity-aligned frame (a no-op for ingested scenes and
            // for `synth project` ground truth; older tilted files are rotated).
            align_to_gravity(predicted);
            align_to_gravity(truth);
            eval::EvalSettings settings;
            settings.confirmed_edges_only = a.has("confirmed-only");
            const LabelSimilarity& labels = LabelSimilarity::shared();
            const eval::EvalReport r = eval::evaluate(predicted, truth, labels, settings);
            if (a.has("json")) {
              nlohmann::json j = {
                  {"scene", scene.name},
                  {"ground_truth", *gt_path},
                  {"label_similarity", r.label_similarity},
                  {"relation_similarity", r.relation_similarity},
                  {"nodes",
                   {{"objects", recall_json(r.objects)},
                    {"carriers", recall_json(r.carriers)},
                    {"units", recall_json(r.units)},
                    {"tabletop", recall_json(r.tabletop_nodes)},
                    {"overall", recall_json(r.nodes_overall)}}},
                  {"triplets",
                   {{"hierarchical", recall_json(r.hierarchical)},
                    {"tabletop", recall_json(r.tabletop_triplets)},
                    {"overall", recall_json(r.triplets_overall)}}},
                  {"diagnostics",
                   {{"predicted_nodes", r.predicted_nodes},
                    {"false_nodes", r.false_nodes},
                    {"predicted_triplets", r.predicted_triplets},
                    {"matched_units", r.matched_units},
                    {"wrong_parent_units", r.wrong_parent_units},
                    {"wrong_parent_percent", percent_or_null(r.matched_units, 100.0 * r.wrong_parent_rate())},
                    {"matched_triplets", recall_json(r.matched_triplets)}}}};
              print_json(j);
              return kExitOk;
            }
            std::cout << "scene '" << scene.name << "' against " << *gt_path << "\n"
                      << "label similarity: " << r.label_similarity << "\n"
                      << "relation similarity: " << r.relation_similarity << "\n\n"
                      << "  " << std::string(22, ' ') << " recall    hits / total\n"
                      << "node recall\n"
                      << row("objects", r.objects) << row("carriers", r.carriers) << row("units", r.units)
                      << row("tabletop", r.tabletop_nodes) << row("overall", r.nodes_overall) << "triplet recall\n"
                      << row("hierarchical", r.hierarchical) << row("tabletop", r.tabletop_triplets)
                      << row("overall", r.triplets_overall) << "diagnostics\n"
                      << "  false nodes            " << r.false_nodes << " of " << r.predicted_nodes << " predicted\n"
                      << "  wrong parent (units)   " << r.wrong_parent_units << " of " << r.matched_units
                      << " matched units\n"
                      << "  matched triplets       " << r.matched_triplets.hits << " of " << r.matched_triplets.total
                      << " (matched child under the matched parent)\n";
            return kExitOk;
          }};
}

}  // namespace fsg::cli
