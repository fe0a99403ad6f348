// `fsg look DB "QUERY" [--scene S] [--decided P] [--random SEED] [--json]`:
// the nodes an answer is unsure about and where to look to decide them
// (docs/planning.md).
#include "cli/command.h"
#include "cli/common.h"
#include "io/printable.h"
#include "planning/look.h"

#include <cstdio>
#include <iostream>

namespace fsg::cli {
namespace {

std::string vec_text(const Eigen::Vector3d& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return b;
}

std::string metres(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f m", v);
  return b;
}

nlohmann::json answer_json(const LookAnswer& a) {
  nlohmann::json targets = nlohmann::json::array();
  for (const LookTarget& t : a.targets) targets.push_back({{"id", t.id}, {"label", t.label}, {"why", t.why}});
  nlohmann::json j = {{"scene", a.scene},
                      {"decided", a.decided()},
                      {"rows", a.rows},
                      {"undecided_rows", a.undecided_rows},
                      {"used_tentative", a.used_tentative},
                      {"targets", targets},
                      {"view", nullptr},
                      {"reason", a.reason}};
  if (a.view)
    j["view"] = {{"frame", "scene"},
                 {"position", vec_json(a.view->position)},
                 {"look_at", vec_json(a.view->look_at)},
                 {"distance", a.view->distance},
                 {"score", a.view->score},
                 {"front_alignment", a.view->front_alignment},
                 {"novelty", a.view->novelty},
                 {"visible_fraction", a.view->visible_fraction}};
  return j;
}

void print_answer(const LookAnswer& a, double bar) {
  char line[160];
  if (a.rows == 0) {
    std::cout << io::printable(a.reason) << "\n";
    return;
  }
  if (a.used_tentative)
    std::cout << "no row without tentative nodes; with them: " << a.rows << " row(s)\n";
  std::snprintf(line, sizeof line, "undecided: %zu of %zu row(s) (an edge or a node below p = %.2f)\n",
                a.undecided_rows, a.rows, bar);
  std::cout << line;
  for (const LookTarget& t : a.targets)
    std::cout << "  look at " << io::printable(t.label) << " #" << t.id << ": " << io::printable(t.why) << "\n";
  if (!a.view) {
    std::cout << io::printable(a.reason) << "\n";
    return;
  }
  std::snprintf(line, sizeof line, "facing the front %.2f, new direction %.2f, unoccluded %.0f%%\n",
                a.view->front_alignment, a.view->novelty, 100 * a.view->visible_fraction);
  std::cout << "view from " << vec_text(a.view->position) << " at " << vec_text(a.view->look_at) << ", "
            << metres(a.view->distance) << " (scene frame, +z up)\n"
            << line;
}

}  // namespace

Command look_command() {
  CommandSpec spec{"look",
                   "DB \"QUERY\" [--scene S] [--decided P] [--random SEED] [--json]",
                   "Say which nodes of a query's answer the map is unsure about and propose a camera\n"
                   "pose (scene frame) from which to see them well: facing their front, from a\n"
                   "direction not yet observed, unoccluded, outside stored geometry, near enough\n"
                   "for the detector. An empty answer is retried with tentative nodes. See\n"
                   "docs/planning.md.",
                   {{"scene", "S", "scene (name or id) when the query has no `in scene`"},
                    {"decided", "P", "an edge or node at p >= P is decided (default 0.9)"},
                    {"random", "SEED", "a random feasible pose at the best one's distance (the baseline)"},
                    {"json", "", "print a JSON object"}},
                   2,
                   2};
  return {spec, [](const Args& a) {
            LookSettings settings;
            settings.decided_probability = a.double_or("decided", 0.9);
            if (!(settings.decided_probability > 0.0 && settings.decided_probability <= 1.0))
              throw UsageError("fsg look: --decided must be in (0, 1]");
            if (a.value("random")) {
              const long long seed = a.int_or("random", 0);
              if (seed < 0 || seed > 0xffffffffLL) throw UsageError("fsg look: --random takes a seed in 0..4294967295");
              settings.random_seed = static_cast<std::uint32_t>(seed);
            }
            require_database_file(a.positional(0));
            ql::QueryOptions options;
            options.scene = a.value("scene");
            LookAnswer answer;
            try {
              answer = look(a.positional(0), a.positional(1), options, settings);
            } catch (const LookError& e) {
              throw CommandError(e.what());
            }
            if (a.has("json")) print_json(answer_json(answer));
            else print_answer(answer, settings.decided_probability);
            return kExitOk;
          }};
}

}  // namespace fsg::cli
