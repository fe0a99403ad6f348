// `fsg eval DB --gt GT.json [--scene S] [--json]`: the paper's retrieval protocol
// (docs/evaluation.md) for a stored scene against a ground-truth graph.
#include "cli/command.h"
#include "cli/common.h"
#include "engine/eval/calibration.h"
#include "engine/eval/evaluation.h"
#include "engine/labels/label_similarity.h"
#include "fsg/query.h"
#include "query/eval/answer_samples.h"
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

// One view of the evaluation (with or without tentative nodes) as JSON.
nlohmann::json report_json(const eval::EvalReport& r) {
  nlohmann::json matches = nlohmann::json::array();
  for (const auto& [g, p] : r.node_matches) matches.push_back({{"ground_truth", g}, {"predicted", p}});
  return {{"node_matches", matches},
          {"headline",
           {{"node_precision_percent", percent_or_null(r.predicted_nodes, r.node_precision())},
            {"matched_triplets_percent", percent_or_null(r.matched_triplets.total, r.matched_triplets.percent())},
            {"triplet_recall_percent", percent_or_null(r.triplets_overall.total, r.triplets_overall.percent())},
            {"node_recall_percent", percent_or_null(r.nodes_overall.total, r.nodes_overall.percent())}}},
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
            {"node_precision_percent", percent_or_null(r.predicted_nodes, r.node_precision())},
            {"tentative_nodes", r.tentative_nodes},
            {"predicted_triplets", r.predicted_triplets},
            {"matched_units", r.matched_units},
            {"wrong_parent_units", r.wrong_parent_units},
            {"wrong_parent_percent", percent_or_null(r.matched_units, 100.0 * r.wrong_parent_rate())},
            {"matched_triplets", recall_json(r.matched_triplets)}}}};
}

nlohmann::json reliability_json(const eval::Reliability& r) {
  nlohmann::json bins = nlohmann::json::array();
  for (const eval::ReliabilityBin& b : r.bins)
    bins.push_back({{"lower", b.lower}, {"upper", b.upper}, {"samples", b.count},
                    {"mean_probability", b.count ? nlohmann::json(b.mean_probability) : nlohmann::json(nullptr)},
                    {"observed_fraction", b.count ? nlohmann::json(b.observed_fraction) : nlohmann::json(nullptr)}});
  return {{"samples", r.samples},
          {"expected_calibration_error", r.samples ? nlohmann::json(r.expected_calibration_error) : nlohmann::json(nullptr)},
          {"mean_probability", r.mean_probability},
          {"observed_fraction", r.observed_fraction},
          {"bins", bins}};
}

std::string ece_text(const eval::Reliability& r) {
  if (r.samples == 0) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f", r.expected_calibration_error);
  return buf;
}

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%5.1f%%", v);
  return buf;
}

}  // namespace

Command eval_command() {
  CommandSpec spec{"eval",
                   "DB --gt GT.json [--scene S] [--json] [--confirmed-only] [--reliability]",
                   "Evaluate a stored scene against a ground-truth graph. Headline: node precision\n"
                   "(1 - false / predicted nodes) and matched triplets (GT edges whose matched child\n"
                   "hangs under the matched parent), beside the paper's retrieval recalls: node recall\n"
                   "(objects, carriers, units, tabletop, overall) and triplet recall (hierarchical,\n"
                   "tabletop, overall). Tentative nodes are left out, as queries leave them out; the\n"
                   "view with them is printed too. Calibration: the expected calibration error of the\n"
                   "stored P(exists) and candidate-parent probabilities, and of the answer probability\n"
                   "of the rows of queries formed from the ground truth's labels, against the ground\n"
                   "truth (--reliability: the reliability diagrams). See docs/evaluation.md.",
                   {{"gt", "FILE", "ground truth (fsg-graph JSON, e.g. a synthetic sequence's gt.json)", 0, true},
                    {"scene", "NAME|ID", "the stored scene (default: the only one)"},
                    {"json", "", "print a JSON object instead of the table (rates in percent)"},
                    {"confirmed-only", "", "count only confirmed predicted edges"},
                    {"reliability", "", "also print the reliability diagrams (10 bins) of the calibration"}},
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
            settings.include_tentative = true;
            const eval::EvalReport all = eval::evaluate(predicted, truth, labels, settings);
            const eval::CalibrationSamples samples = eval::calibration_samples(predicted, truth, all);
            const eval::Reliability existence = eval::reliability(samples.existence);
            const eval::Reliability edges = eval::reliability(samples.edges);
            // Answer probabilities: the query library's own rows, on the same store.
            const ql::Database db = ql::Database::open(a.positional(0));
            if (!db.ok()) throw StoreError(StoreError::Kind::Io, db.error());
            ql::Connection connection = db.connect();
            const eval::AnswerSamples answer = eval::answer_samples(connection, scene.name, truth, all);
            for (const std::string& e : answer.errors) std::cerr << "warning: answer query " << e << "\n";
            const eval::Reliability answers = eval::reliability(answer.rows);
            if (a.has("json")) {
              nlohmann::json j = report_json(r);
              j["scene"] = scene.name;
              j["ground_truth"] = *gt_path;
              j["label_similarity"] = r.label_similarity;
              j["relation_similarity"] = r.relation_similarity;
              j["with_tentative"] = report_json(all);
              nlohmann::json answers_json = reliability_json(answers);
              answers_json["queries"] = answer.queries;
              for (const auto& [shape, rows] : answer.by_shape) {
                nlohmann::json one = reliability_json(eval::reliability(rows));
                one.erase("bins");
                answers_json["by_shape"][shape] = one;
              }
              j["calibration"] = {{"existence", reliability_json(existence)},
                                  {"edges", reliability_json(edges)},
                                  {"answers", answers_json}};
              print_json(j);
              return kExitOk;
            }
            std::cout << "scene '" << scene.name << "' against " << *gt_path << "\n"
                      << "label similarity: " << r.label_similarity << "\n"
                      << "relation similarity: " << r.relation_similarity << "\n\n"
                      << "headline                 without tentative   with tentative\n"
                      << "  node precision           " << percent(r.node_precision()) << "            "
                      << percent(all.node_precision()) << "\n"
                      << "  matched triplets         " << percent(r.matched_triplets.percent()) << "            "
                      << percent(all.matched_triplets.percent()) << "\n"
                      << "  triplet recall (paper)   " << percent(r.triplets_overall.percent()) << "            "
                      << percent(all.triplets_overall.percent()) << "\n"
                      << "  node recall (paper)      " << percent(r.nodes_overall.percent()) << "            "
                      << percent(all.nodes_overall.percent()) << "\n\n"
                      << "without tentative nodes  recall    hits / total\n"
                      << "node recall\n"
                      << row("objects", r.objects) << row("carriers", r.carriers) << row("units", r.units)
                      << row("tabletop", r.tabletop_nodes) << row("overall", r.nodes_overall) << "triplet recall\n"
                      << row("hierarchical", r.hierarchical) << row("tabletop", r.tabletop_triplets)
                      << row("overall", r.triplets_overall) << "diagnostics\n"
                      << "  false nodes            " << r.false_nodes << " of " << r.predicted_nodes << " predicted ("
                      << r.tentative_nodes << " tentative left out)\n"
                      << "  wrong parent (units)   " << r.wrong_parent_units << " of " << r.matched_units
                      << " matched units\n"
                      << "  matched triplets       " << r.matched_triplets.hits << " of " << r.matched_triplets.total
                      << " (matched child under the matched parent)\n"
                      << "calibration (tentative nodes included; docs/evaluation.md)\n"
                      << "  P(exists)              ECE " << ece_text(existence) << " over " << existence.samples
                      << " nodes (real: matched one-to-one)\n"
                      << "  candidate parents (z)  ECE " << ece_text(edges) << " over " << edges.samples
                      << " entries of matched nodes (true: the part's object)\n"
                      << "  answer probability     ECE " << ece_text(answers) << " over " << answers.samples
                      << " rows of " << answer.queries << " ground-truth-label queries (right: the chain matched)\n";
            for (const auto& [shape, rows] : answer.by_shape) {
              const eval::Reliability one = eval::reliability(rows);
              std::cout << "    " << shape << std::string(shape.size() < 19 ? 19 - shape.size() : 1, ' ') << "ECE "
                        << ece_text(one) << " over " << one.samples << " rows\n";
            }
            if (a.has("reliability"))
              std::cout << "reliability of P(exists)\n"
                        << eval::reliability_table(existence) << "reliability of candidate parents (z)\n"
                        << eval::reliability_table(edges) << "reliability of answer probabilities\n"
                        << eval::reliability_table(answers);
            return kExitOk;
          }};
}

}  // namespace fsg::cli
