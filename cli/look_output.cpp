#include "cli/look_output.h"

#include "cli/common.h"
#include "io/number_text.h"
#include "io/printable.h"

#include <cstdio>
#include <sstream>

namespace fsg::cli {
namespace {

std::string vec_text(const Eigen::Vector3d& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return b;
}

std::string metres(double v) { return io::fixed(v, 2) + " m"; }

}  // namespace

nlohmann::json look_answer_json(const LookAnswer& a) {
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
                 {"visible_fraction", a.view->visible_fraction},
                 {"in_view", a.view->in_view}};
  return j;
}

std::string look_answer_text(const LookAnswer& a, double bar) {
  std::ostringstream out;
  char line[160];
  if (a.rows == 0) {
    out << io::printable(a.reason) << "\n";
    return out.str();
  }
  if (a.used_tentative)
    out << "no row without tentative nodes; with them: " << a.rows << " row(s)\n";
  std::snprintf(line, sizeof line, "undecided: %zu of %zu row(s) (an edge or a node below p = %.2f)\n",
                a.undecided_rows, a.rows, bar);
  out << line;
  for (const LookTarget& t : a.targets)
    out << "  look at " << io::printable(t.label) << " #" << t.id << ": " << io::printable(t.why) << "\n";
  if (!a.view) {
    out << io::printable(a.reason) << "\n";
    return out.str();
  }
  std::snprintf(line, sizeof line, "facing the front %.2f, new direction %.2f, unoccluded %.0f%%\n",
                a.view->front_alignment, a.view->novelty, 100 * a.view->visible_fraction);
  out << "view from " << vec_text(a.view->position) << " at " << vec_text(a.view->look_at) << ", "
            << metres(a.view->distance) << " (scene frame, +z up)\n"
            << line;
  return out.str();
}

}  // namespace fsg::cli
