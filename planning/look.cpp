#include "planning/look.h"

#include "io/number_text.h"
#include "planning/look_camera.h"
#include "storage/store.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <set>

namespace fsg {
namespace {

std::string fixed2(double v) { return io::fixed(v, 2); }

// The nodes of the answer's rows that are below the bar, in row order, each once.
class UndecidedNodes {
 public:
  UndecidedNodes(const Store& store, double bar) : store_(store), bar_(bar) {}

  // Adds the row's undecided nodes; returns whether it had any.
  bool add_row(const ql::Row& row) {
    bool undecided = false;
    for (std::size_t i = 0; i < row.path.size(); ++i) {
      const ql::PathStep& step = row.path[i];
      undecided |= check_existence(step.id, step.label);
      undecided |= check_label(step);
      if (!step.posterior || *step.posterior >= bar_ || i + 1 >= row.path.size()) continue;
      // The child of the edge is the node whose parent is in doubt.
      const ql::PathStep& next = row.path[i + 1];
      const bool this_is_child = step.arrow != "->";
      const ql::PathStep& child = this_is_child ? step : next;
      const ql::PathStep& parent = this_is_child ? next : step;
      add(child.id, child.label, "edge <-" + fixed2(*step.posterior) + " " + parent.label + " #" + std::to_string(parent.id));
      undecided = true;
    }
    if (row.path.empty()) undecided |= check_existence(row.id, row.label);
    return undecided;
  }
  // A row that answers only with tentative nodes let in: its tentative nodes
  // with P(exists) above 1 - bar are doubts on the answer (were one to exist,
  // the answer would have this row too, or instead); returns whether it had any.
  bool add_tentative_row(const ql::Row& row) {
    bool doubt = false;
    for (const ql::PathStep& step : row.path) {
      const std::optional<Node> n = store_.find_node(step.id);
      if (!n || !n->tentative || !n->existence || *n->existence <= 1.0 - bar_) continue;
      add(step.id, step.label, "tentative, P(exists) " + fixed2(*n->existence) + ", would answer");
      doubt = true;
    }
    return doubt;
  }
  const std::vector<LookTarget>& targets() const { return targets_; }

 private:
  bool check_existence(std::int64_t id, const std::string& label) {
    const std::optional<Node> n = store_.find_node(id);
    if (!n || !n->existence) return false;
    if (!n->tentative && *n->existence >= bar_) return false;
    add(id, label, (n->tentative ? "tentative, P(exists) " : "P(exists) ") + fixed2(*n->existence));
    return true;
  }
  // A node matched by its label votes below the bar is a label the map is
  // unsure of ("stove" seen half the time as "oven": 0.50): the answer may be
  // another thing, and a view that sees the node again adds votes. A match by
  // the node's own label is not judged: its score is the label library's for
  // two words (is-a 0.8, same head 0.9), the same from every view, so no view
  // could settle it (the query library marks one near its threshold).
  bool check_label(const ql::PathStep& step) {
    if (step.term < 0 || !step.label_from_votes || step.label_score >= bar_) return false;
    add(step.id, step.label, "label from votes " + fixed2(step.label_score));
    return true;
  }
  void add(std::int64_t id, const std::string& label, const std::string& why) {
    const auto it = index_.find(id);
    if (it == index_.end()) {
      index_[id] = targets_.size();
      targets_.push_back({id, label, why});
    } else if (targets_[it->second].why.find(why) == std::string::npos) {
      targets_[it->second].why += "; " + why;
    }
  }
  const Store& store_;
  double bar_;
  std::vector<LookTarget> targets_;
  std::map<std::int64_t, std::size_t> index_;
};

// The part parent (carrier, then object) of a node in the stored graph: the
// parent the answer's chain follows.
const Node* part_parent(const SceneGraph& g, NodeId child) {
  for (const Edge& e : g.edges)
    if (e.child_id == child && e.kind == EdgeKind::Part) return g.find_node(e.parent_id);
  return nullptr;
}

// The focal length (px) of the camera that made the scene's observations.
// The store keeps no intrinsics, but its 2D boxes are clipped to the image,
// and large things (cabinets, tables, walls' neighbours) touch its border in
// nearly every frame: the largest right edge among the observations is the
// image width. The planner's field of view (settings) then gives the focal
// length. 0 when no observation has a box. A width underestimated (no box
// reached the border) gives a focal too short, so sizes too large: the
// resolution bound then errs toward the fused box's.
double observed_focal(const SceneGraph& g, const ViewPlannerSettings& s) {
  double width = 0;
  for (const Observation& o : g.observations) width = std::max(width, o.box2d[2]);
  return width > 0 ? width * s.focal_px / s.image_width : 0.0;
}

// A target's own size from its detections: each observation's 2D box
// (largest side, pixels) back-projected at the range from its camera to the
// node; the lower quartile over the observations; 0 when none has a box. A
// mask bled onto the carrier widens the fused box for good (the union of
// every frame's points), but only the frames it bled in widen a 2D box; and a
// small unit seen from far is a few pixels, which dilation, a ragged boundary
// and bleeding (up to 4 px a side in the simulator) double: its least widened
// sightings are its size. The lower quartile, not the minimum, so one cut or
// eroded sighting of five does not set it (docs/planning.md, "Where to look").
double observed_size(const SceneGraph& g, const Node& n, double focal) {
  if (!(focal > 0)) return 0.0;
  std::vector<double> sizes;
  for (const Observation& o : g.observations) {
    if (o.node_id != n.id) continue;
    const double side = std::max(o.box2d[2] - o.box2d[0], o.box2d[3] - o.box2d[1]);
    const double range = (n.centroid - o.camera_position).norm();
    if (side > 0 && range > 0) sizes.push_back(side * range / focal);
  }
  if (sizes.empty()) return 0.0;
  const auto quartile = sizes.begin() + static_cast<std::ptrdiff_t>((sizes.size() - 1) / 4);
  std::nth_element(sizes.begin(), quartile, sizes.end());
  return *quartile;
}

ViewPlannerInput planner_input(const SceneGraph& g, const std::vector<LookTarget>& targets, ql::Connection& conn,
                               const ViewPlannerSettings& settings) {
  ViewPlannerInput in;
  const double focal = observed_focal(g, settings);
  std::vector<std::vector<ViewObstacle>> context(2);
  const auto add_context = [&](std::size_t level, const Node* n) {
    if (!n || std::any_of(targets.begin(), targets.end(), [&](const LookTarget& t) { return t.id == n->id; })) return;
    for (const std::vector<ViewObstacle>& l : context)
      if (std::any_of(l.begin(), l.end(), [&](const ViewObstacle& o) { return o.id == n->id; })) return;
    context[level].push_back({n->id, n->box});
  };
  for (const LookTarget& t : targets) {
    const Node* n = g.find_node(t.id);
    if (!n) continue;
    // The front to face: the carrier's (a drawer's face normal from
    // thousands of points) where the target has one, else its own; the
    // query library's frame falls back to cameras or a parent.
    const Node* carrier = part_parent(g, n->id);
    ViewTarget vt{n->id, n->box, Eigen::Vector3d::Zero(), observed_size(g, *n, focal)};
    std::optional<ql::NodeFrame> f = carrier ? conn.frame(carrier->id) : std::nullopt;
    if (!f || f->source != "face normal") {
      if (const std::optional<ql::NodeFrame> own = conn.frame(n->id)) f = own;
    }
    if (f) vt.front = f->front;
    in.targets.push_back(vt);
    add_context(0, carrier);
    if (carrier) add_context(1, part_parent(g, carrier->id));
  }
  for (std::vector<ViewObstacle>& l : context)
    if (!l.empty()) in.context.push_back(std::move(l));
  for (const Node& n : g.nodes)
    if (n.status == NodeStatus::Active) {
      in.obstacles.push_back({n.id, n.box});
      in.mapped_extent.extend(n.box);
    }
  // The cameras stood in free space, so the mapped extent holds them too
  // (an observation without a view direction has no camera: imported graphs).
  for (const Observation& o : g.observations)
    if (!o.view_direction.isZero()) in.mapped_extent.extend(o.camera_position);
  for (const Observation& o : g.observations)
    if (std::any_of(in.targets.begin(), in.targets.end(), [&](const ViewTarget& t) { return t.id == o.node_id; }) &&
        !o.view_direction.isZero())
      in.seen_from.push_back(o.view_direction.normalized());
  return in;
}

}  // namespace

LookAnswer look(const std::string& database, const std::string& query, const ql::QueryOptions& options,
                const LookSettings& settings) {
  const ql::Database db = ql::Database::open(database);
  if (!db.ok()) throw LookError(db.error());
  ql::Connection conn = db.connect();
  const Store store = Store::open(database, OpenOptions{OpenOptions::Mode::ReadOnly});
  return look(conn, store, query, options, settings);
}

LookAnswer look(ql::Connection& conn, const Store& store, const std::string& query, const ql::QueryOptions& options,
                const LookSettings& settings) {
  if (const std::string problem = look_camera_problem(settings.views); !problem.empty())
    throw LookError("look: the camera: " + problem);
  const std::string& database = store.path();
  // The query library answers an unknown scene with no rows and a note; look
  // would then say "nothing to look at", which hides the mistake.
  if (options.scene) {
    std::optional<Scene> named;
    try {
      named = store.find_scene_by_name_or_id(*options.scene);
    } catch (const StoreError& e) {  // a number that is one scene's name and another's id: names both
      throw LookError(e.what());
    }
    if (!named) throw LookError("no scene '" + *options.scene + "' in " + database);
  }
  ql::Result r = conn.execute(query, options);
  if (!r.ok()) throw LookError(r.error());
  if (r.kind() != ql::StatementKind::Find)
    throw LookError("look takes a query that finds nodes (not count, explain, show or path)");
  LookAnswer answer;
  answer.scene = r.scene();
  if (r.rows().empty() && !options.include_tentative) {
    ql::QueryOptions with_tentative = options;
    with_tentative.include_tentative = true;
    r = conn.execute(query, with_tentative);
    if (!r.ok()) throw LookError(r.error());
    answer.used_tentative = true;
  }
  answer.rows = r.rows().size();
  if (r.rows().empty()) {
    answer.reason = "the query answers nothing, even with tentative nodes: nothing to look at";
    return answer;
  }
  UndecidedNodes undecided(store, settings.decided_probability);
  for (const ql::Row& row : r.rows()) answer.undecided_rows += undecided.add_row(row) ? 1 : 0;
  if (!answer.used_tentative && !options.include_tentative) {
    // What the answer would be were its tentative nodes real: a row it would
    // gain (a node added, a selector's pick moved to a tentative node) is a
    // doubt when that node exists with P > 1 - bar.
    ql::QueryOptions with_tentative = options;
    with_tentative.include_tentative = true;
    const ql::Result all = conn.execute(query, with_tentative);
    if (!all.ok()) throw LookError(all.error());
    std::set<std::int64_t> answered;
    for (const ql::Row& row : r.rows()) answered.insert(row.id);
    for (const ql::Row& row : all.rows())
      if (!answered.count(row.id)) answer.tentative_rows += undecided.add_tentative_row(row) ? 1 : 0;
  }
  answer.targets = undecided.targets();
  if (answer.targets.empty()) {
    answer.reason = "decided: every edge, node and label match of the answer is at p >= " + fixed2(settings.decided_probability);
    return answer;
  }
  const std::optional<Scene> scene = store.find_scene_by_name_or_id(r.scene());
  if (!scene) throw LookError("scene '" + r.scene() + "' vanished from " + database);
  const SceneGraph graph = store.read_scene_graph(scene->id, false);
  ViewPlannerInput input = planner_input(graph, answer.targets, conn, settings.views);
  ViewPlan plan = plan_views(input, settings.views);
  if (!plan.best && input.targets.size() > 1) {
    // The targets may not fit one view together: look at the first (the most doubtful row's) alone.
    input.targets.resize(1);
    plan = plan_views(input, settings.views);
    if (plan.best) answer.targets.resize(1);
  }
  if (!plan.best) {
    answer.reason = plan.reason;
    return answer;
  }
  answer.view = plan.best;
  if (settings.random_seed) {
    std::vector<const ProposedView*> same_distance;
    for (const ProposedView& v : plan.feasible)
      if (v.distance == plan.best->distance) same_distance.push_back(&v);
    std::mt19937 rng(*settings.random_seed);
    answer.view = *same_distance[std::uniform_int_distribution<std::size_t>(0, same_distance.size() - 1)(rng)];
  }
  return answer;
}

}  // namespace fsg
