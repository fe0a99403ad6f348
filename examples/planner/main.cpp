// A tiny "planner": asks the scene graph which handle to grasp and prints a
// grasp target per answer, using only the public query library (fsg/query.h,
// CMake target fsg::query): the centroid and box, the approach direction and
// where it came from, and the path that justified the answer with each edge's
// relation (what to do: "pull to open or close"), kind and posterior.
//
//   fsg_planner_example DB ["QUERY"]
//
// The approach direction is -front of the row's approach frame: a gripper
// comes toward the node against the direction the node faces.
#include <fsg/query.h>

#include <iomanip>
#include <iostream>

namespace {

void print_vec(const char* name, Eigen::Vector3d v) {
  v += Eigen::Vector3d::Zero();  // -0 + 0 = +0: no "-0.000"
  std::cout << "  " << std::left << std::setw(9) << name << std::fixed << std::setprecision(3) << v.x() << " "
            << v.y() << " " << v.z() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: fsg_planner_example DB [\"QUERY\"]\n";
    return 2;
  }
  const std::string query =
      argc == 3 ? argv[2] : "handle <- drawer[2 from top][leftmost] <- =\"cabinet\" near kettle";
  const fsg::ql::Database db = fsg::ql::Database::open(argv[1]);
  if (!db.ok()) {
    std::cerr << "cannot open " << argv[1] << ": " << db.error() << "\n";
    return 1;
  }
  fsg::ql::Connection conn = db.connect();
  const fsg::ql::Result r = conn.execute(query);
  if (!r.ok()) {
    std::cerr << r.error() << "\n";
    return 1;
  }
  std::cout << "query: " << query << "\n";
  // The chains just below the cut, when the answer is empty or short: what a
  // planner would look at next (or ask for with a lower QueryOptions::min_p).
  auto print_near_misses = [&r] {
    for (const fsg::ql::Row& m : r.near_misses())
      std::cout << "near miss " << m.label << " #" << m.id << "  probability " << std::fixed << std::setprecision(3)
                << m.probability << ": " << m.reason << "\n";
  };
  if (r.rows().empty()) {
    std::cout << "no grasp target: " << r.note() << "\n";
    print_near_misses();
    return 0;
  }
  for (const fsg::ql::Row& row : r.rows()) {
    std::cout << "grasp " << row.label << " #" << row.id << (row.external_id.empty() ? "" : " (" + row.external_id + ")")
              << "  confidence " << std::setprecision(3) << row.confidence << "  probability " << row.probability
              << "\n";
    // Not a clear decision: why, and what else it could be.
    if (row.uncertain()) std::cout << "  uncertain: " << row.reason << "\n";
    for (const fsg::ql::Alternative& a : row.alternatives)
      std::cout << "  alternative (" << a.kind << ") " << a.label << " #" << a.id << "  probability " << std::fixed
                << std::setprecision(3) << a.probability << "\n";
    print_vec("centroid", row.centroid);
    print_vec("box min", row.box_min);
    print_vec("box max", row.box_max);
    print_vec("front", row.approach.front);
    print_vec("approach", -row.approach.front);
    std::cout << "  (from " << row.approach.source << ")\n";
    for (const fsg::ql::PathStep& s : row.path) {
      std::cout << "  " << s.label << " #" << s.id;
      if (s.posterior)
        std::cout << " " << s.arrow << " " << s.edge_kind << " p=" << std::fixed << std::setprecision(2) << *s.posterior
                  << (s.relation.empty() ? "" : " \"" + s.relation + "\"");
      std::cout << "\n";
    }
  }
  print_near_misses();
  return 0;
}
