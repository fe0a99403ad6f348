// A tiny "planner": asks the scene graph which handle to grasp and prints a
// grasp target (centroid, box, approach direction), using only the public
// query library (fsg/query.h, CMake target fsg::query).
//
//   fsg_planner_example DB ["QUERY"]
//
// The approach direction is the carrier's front: a person (or gripper) comes
// toward the handle along -front. A carrier whose front is only a guess
// (fewer than two part children and no cameras: "scene centroid") borrows the
// front of the object it belongs to (a drawer faces where its cabinet faces).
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
  if (r.rows().empty()) {
    std::cout << "no grasp target: " << r.note() << "\n";
    return 0;
  }
  for (const fsg::ql::Row& row : r.rows()) {
    std::cout << "grasp " << row.label << " #" << row.id << (row.external_id.empty() ? "" : " (" + row.external_id + ")")
              << "  confidence " << std::setprecision(3) << row.confidence << "\n";
    print_vec("centroid", row.centroid);
    print_vec("box min", row.box_min);
    print_vec("box max", row.box_max);
    // The carrier is the next node on the path; fall back along the path to a
    // node whose front is not a guess.
    std::optional<fsg::ql::NodeFrame> frame;
    std::string from;
    for (std::size_t i = 1; i < row.path.size(); ++i) {
      auto f = conn.frame(row.path[i].id);
      if (!f) continue;
      if (!frame) frame = f, from = row.path[i].label;
      if (f->source != "scene centroid") {
        frame = f, from = row.path[i].label;
        break;
      }
    }
    if (!frame) frame = conn.frame(row.id), from = row.label;
    if (frame) {
      print_vec("front", frame->front);
      print_vec("approach", -frame->front);
      std::cout << "  (front of the " << from << ", from " << frame->source << ")\n";
    }
  }
  return 0;
}
