#include "planning/look_json.h"

namespace fsg {
namespace {

nlohmann::json xyz(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

nlohmann::json look_answer_json(const LookAnswer& a) {
  nlohmann::json targets = nlohmann::json::array();
  for (const LookTarget& t : a.targets) targets.push_back({{"id", t.id}, {"label", t.label}, {"why", t.why}});
  nlohmann::json j = {{"scene", a.scene},
                      {"decided", a.decided()},
                      {"rows", a.rows},
                      {"undecided_rows", a.undecided_rows},
                      {"tentative_rows", a.tentative_rows},
                      {"used_tentative", a.used_tentative},
                      {"targets", targets},
                      {"view", nullptr},
                      {"reason", a.reason}};
  if (a.view)
    j["view"] = {{"frame", "scene"},
                 {"position", xyz(a.view->position)},
                 {"look_at", xyz(a.view->look_at)},
                 {"distance", a.view->distance},
                 {"score", a.view->score},
                 {"front_alignment", a.view->front_alignment},
                 {"novelty", a.view->novelty},
                 {"visible_fraction", a.view->visible_fraction},
                 {"in_view", a.view->in_view}};
  return j;
}

}  // namespace fsg
