#include "cli/look_output.h"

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

std::string look_answer_text(const LookAnswer& a, double bar) {
  std::ostringstream out;
  char line[160];
  if (a.rows == 0) {
    out << io::printable(a.reason) << "\n";
    return out.str();
  }
  if (a.used_tentative)
    out << "no row without tentative nodes; with them: " << a.rows << " row(s)\n";
  std::snprintf(line, sizeof line, "undecided: %zu of %zu row(s) (an edge, a node or a label match below p = %.2f)\n",
                a.undecided_rows, a.rows, bar);
  out << line;
  if (a.tentative_rows > 0) {
    std::snprintf(line, sizeof line, "  and %zu row(s) more were a tentative node real (P(exists) above %.2f)\n",
                  a.tentative_rows, 1.0 - bar);
    out << line;
  }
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
