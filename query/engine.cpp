#include "query/engine.h"

#include "query/approach.h"
#include "query/binder.h"
#include "query/errors.h"
#include "query/parse.h"
#include "engine/candidate_text.h"
#include "storage/scene_frame.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace fsg::ql {
namespace {

std::string fmt(double v, int prec = 3) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(prec) << v;
  return o.str();
}
std::string fmt(const Eigen::Vector3d& v) { return fmt(v.x()) + " " + fmt(v.y()) + " " + fmt(v.z()); }

std::string node_text(const Node& n) {
  return "#" + std::to_string(n.id) + (n.external_id.empty() ? "" : " (" + n.external_id + ")") + " " + n.label +
         " [" + to_string(n.role) + "]";
}

StatementKind public_kind(ast::StatementKind k) {
  switch (k) {
    case ast::StatementKind::Find: return StatementKind::Find;
    case ast::StatementKind::Count: return StatementKind::Count;
    case ast::StatementKind::Explain: return StatementKind::Explain;
    case ast::StatementKind::Show: return StatementKind::Show;
    case ast::StatementKind::Path: return StatementKind::Path;
  }
  return StatementKind::Find;
}

NodeFrame public_frame(const OrdinalFrame& f) { return NodeFrame{f.up, f.front, f.right, f.source}; }

// A row's geometry in the world frame of the scene's sequence (q: scene -> world).
void rotate_row(Row& r, const Eigen::Quaterniond& q) {
  r.centroid = q * r.centroid;
  r.box_center = q * r.box_center;
  r.box_rotation = (q * r.box_rotation).normalized();
  const Box3 bounds = rotated_box_bounds(Box3::from_min_max(r.box_min, r.box_max), q);
  r.box_min = bounds.min, r.box_max = bounds.max;
  r.approach.up = q * r.approach.up;
  r.approach.front = q * r.approach.front;
  r.approach.right = q * r.approach.right;
}

}  // namespace

// What a planner needs beyond the chain: each row's approach frame, in the frame asked for.
Result Engine::finish(Result r, SceneContext& ctx, const QueryOptions& options) {
  std::vector<Row> rows = r.rows();
  for (Row& row : rows) {
    row.approach = public_frame(approach_frame(store_, ctx, ctx.data.index_of(row.id)));
    if (options.frame == GeometryFrame::World) rotate_row(row, ctx.data.scene.world_to_scene.conjugate());
  }
  Result out(r.kind(), r.scene(), std::move(rows), r.total_rows(), r.note(), r.text());
  out.set_frame(options.frame, ctx.data.scene.world_to_scene);
  return out;
}

Engine::Engine(Store store, const LabelMatcher& matcher) : store_(std::move(store)), matcher_(matcher) {}

std::optional<Scene> Engine::find_scene(const std::string& name_or_id) const {
  return store_.find_scene_by_name_or_id(name_or_id);
}

std::vector<std::string> Engine::scene_names() const {
  std::vector<std::string> out;
  for (const Scene& s : store_.scenes()) out.push_back(s.name);
  return out;
}

bool Engine::use_scene(const std::string& name_or_id) {
  auto s = find_scene(name_or_id);
  if (!s) return false;
  current_ = s->name;
  return true;
}

SceneContext& Engine::context(const Scene& scene) {
  auto& slot = contexts_[scene.id];
  if (!slot) {
    slot = std::make_unique<SceneContext>();
    slot->data = SceneData::load(store_, scene);
  }
  return *slot;
}

SceneContext* Engine::context(const std::string& name_or_id) {
  auto s = find_scene(name_or_id);
  return s ? &context(*s) : nullptr;
}

SceneContext* Engine::context_of_node(std::int64_t id) {
  auto n = store_.find_node(id);
  if (!n) return nullptr;
  auto s = store_.find_scene(n->scene_id);
  return s ? &context(*s) : nullptr;
}

std::optional<NodeFrame> Engine::approach_of(std::int64_t id) {
  SceneContext* c = context_of_node(id);
  if (!c) return std::nullopt;
  return public_frame(approach_frame(store_, *c, c->data.index_of(id)));
}

Result Engine::run(const std::string& text, const QueryOptions& options) {
  interrupted_.store(false, std::memory_order_relaxed);  // an interrupt stops the statement running when it comes
  const ast::Statement st = parse_statement(text);
  const ast::StatementKind kind = st.kind == ast::StatementKind::Explain ? st.explained : st.kind;
  // Scene: the statement's, else the caller's, else the current one, else the only one.
  std::optional<Scene> scene;
  std::string wanted = st.scene ? *st.scene : options.scene ? *options.scene : current_;
  if (!wanted.empty()) {
    scene = find_scene(wanted);
    if (!scene) {
      std::string list;
      for (const std::string& n : scene_names()) list += (list.empty() ? "" : ", ") + n;
      return Result(public_kind(st.kind), wanted, {}, 0,
                    "no scene '" + wanted + "' in the database (scenes: " + (list.empty() ? "none" : list) + ")", "");
    }
  } else {
    const std::vector<Scene> all = store_.scenes();
    if (all.empty()) return Result(public_kind(st.kind), "", {}, 0, "the database holds no scene", "");
    if (all.size() > 1) {
      std::string list;
      for (const Scene& s : all) list += (list.empty() ? "" : ", ") + s.name;
      throw QueryError(QueryError::Kind::Scene, "the database holds " + std::to_string(all.size()) + " scenes (" +
                                                    list + "); choose one with `in scene \"NAME\"`");
    }
    scene = all.front();
  }
  SceneContext& ctx = context(*scene);
  ctx.include_tentative = options.include_tentative;
  ctx.tentative_hint = options.tentative_hint;
  if (st.kind == ast::StatementKind::Show) return finish(show(st, ctx), ctx, options);
  if (st.kind == ast::StatementKind::Path) return finish(path(st, ctx), ctx, options);

  const BoundChain chain =
      bind_chain(st.chain, st.answer ? &*st.answer : nullptr, ctx.data, matcher_, ctx.labels, text);
  const std::size_t with_paths =
      kind == ast::StatementKind::Count ? 0 : options.limit ? *options.limit : SIZE_MAX;
  ExecutionResult ex = execute_chain(store_, ctx, chain, options.limits, with_paths, &interrupted_);
  const std::size_t total = ex.rows.size();
  std::string note = ex.note;
  if (kind == ast::StatementKind::Count) ex.rows.clear();
  if (options.limit && ex.rows.size() > *options.limit) {
    ex.rows.resize(*options.limit);
    note = "showing " + std::to_string(*options.limit) + " of " + std::to_string(total) + " rows";
  }
  std::string plan;
  if (st.kind == ast::StatementKind::Explain) {
    plan = std::string("plan for ") + ast::to_string(kind) + " " + st.chain.text + " in scene '" + scene->name +
           "' (label matcher: " + matcher_.name() + ")\n";
    int k = 0;
    for (const std::string& line : ex.trace) plan += "  " + std::to_string(++k) + ". " + line + "\n";
    plan += "  result: " + std::to_string(total) + " row(s)\n";
  }
  return finish(Result(public_kind(st.kind), scene->name, std::move(ex.rows), total, note, plan), ctx, options);
}

Result Engine::show(const ast::Statement& st, SceneContext& ctx) {
  const SceneData& s = ctx.data;
  auto idx = resolve_node_ref(s, st.node_ref);
  if (!idx)
    return Result(StatementKind::Show, s.scene.name, {}, 0,
                  "node '" + st.node_ref + "' is not in scene '" + s.scene.name + "'", "");
  const Node& n = s.nodes[*idx];
  std::ostringstream o;
  o << node_text(n) << " in scene '" << s.scene.name << "'\n";
  o << "  score " << fmt(n.score) << "  seen " << n.observation_count << "  points " << n.point_count << "  status "
    << to_string(n.status) << "  frames " << n.first_frame << ".." << n.last_frame << "\n";
  o << "  centroid " << fmt(n.centroid) << "\n  box      " << fmt(n.box.min) << " .. " << fmt(n.box.max) << "\n";
  auto edge_line = [&](const Edge& e, NodeId other) {
    const Node* on = s.find(other);
    return (on ? node_text(*on) : "#" + std::to_string(other)) + "  " + to_string(e.kind) + ", p=" +
           fmt(e.posterior) + ", " + to_string(e.status) + (e.relation.empty() ? "" : "  \"" + e.relation + "\"");
  };
  o << "  parents:" << (s.parent_edges[*idx].empty() ? " (none)" : "") << "\n";
  for (std::uint32_t e : s.parent_edges[*idx]) o << "    <- " << edge_line(s.edges[e], s.edges[e].parent_id) << "\n";
  o << "  children:" << (s.child_edges[*idx].empty() ? " (none)" : "") << "\n";
  for (std::uint32_t e : s.child_edges[*idx]) o << "    -> " << edge_line(s.edges[e], s.edges[e].child_id) << "\n";
  // The same words as `fsg show` (engine/candidate_text.h).
  const CandidateTextLookup lookup{[&](NodeId id) { return s.find(id) ? std::optional<Node>(*s.find(id)) : std::nullopt; },
                                   [&](NodeId id) { return store_.parent_edges(id); }};
  o << candidate_section(store_.candidates(n.id), store_.parent_edges(n.id), lookup, "  ");
  const std::vector<Observation> obs = store_.observations(n.id);
  o << "  observations: " << obs.size() << "\n";
  for (std::size_t i = 0; i < obs.size() && i < 10; ++i)
    o << "    frame " << obs[i].frame << "  score " << fmt(obs[i].score) << "  camera " << fmt(obs[i].camera_position)
      << "\n";
  if (obs.size() > 10) o << "    ... " << obs.size() - 10 << " more\n";
  std::vector<Row> rows{make_row(s, *idx)};
  return Result(StatementKind::Show, s.scene.name, std::move(rows), 1, "", o.str());
}

Result Engine::path(const ast::Statement& st, SceneContext& ctx) {
  const SceneData& s = ctx.data;
  auto idx = resolve_node_ref(s, st.node_ref);
  if (!idx)
    return Result(StatementKind::Path, s.scene.name, {}, 0,
                  "node '" + st.node_ref + "' is not in scene '" + s.scene.name + "'", "");
  // Follow the most probable parent edge (default rule) up to a root.
  std::vector<Index> chain{*idx};
  std::vector<const Edge*> edges;
  const ast::EdgeFilter defaults;
  while (chain.size() < 64) {
    const Edge* best = nullptr;
    for (std::uint32_t e : s.parent_edges[chain.back()])
      if (edge_passes(s.edges[e], defaults) && (!best || s.edges[e].posterior > best->posterior)) best = &s.edges[e];
    if (!best) break;
    const Index p = s.by_id.at(best->parent_id);
    if (std::find(chain.begin(), chain.end(), p) != chain.end()) break;  // a cycle: stop
    chain.push_back(p);
    edges.push_back(best);
  }
  std::vector<PathStep> steps;
  std::string text;
  double conf = 1.0;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const Node& n = s.nodes[chain[i]];
    PathStep ps;
    ps.id = n.id, ps.external_id = n.external_id, ps.label = n.label, ps.role = to_string(n.role);
    ps.term = static_cast<int>(i);
    text += (i ? " " : "") + std::string("#") + std::to_string(n.id) + " " + n.label;
    if (i < edges.size()) {
      ps.posterior = edges[i]->posterior, ps.edge_kind = to_string(edges[i]->kind), ps.arrow = "<-";
      ps.relation = edges[i]->relation;
      text += " <-[" + std::string(to_string(edges[i]->kind)) + " " + fmt(edges[i]->posterior) + "]";
      conf *= edges[i]->posterior;
    }
    steps.push_back(ps);
  }
  std::vector<Row> rows;
  double c = 1.0;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    Row r = make_row(s, chain[i]);
    r.confidence = c;
    r.path = steps;
    rows.push_back(std::move(r));
    if (i < edges.size()) c *= edges[i]->posterior;
  }
  (void)conf;
  const std::size_t total = rows.size();
  return Result(StatementKind::Path, s.scene.name, std::move(rows), total, "", text + "\n");
}

}  // namespace fsg::ql
