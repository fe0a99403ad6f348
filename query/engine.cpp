#include "query/engine.h"

#include "io/number_text.h"
#include "query/approach.h"
#include "query/binder.h"
#include "query/errors.h"
#include "query/format.h"
#include "query/parse.h"
#include "engine/candidate_text.h"
#include "storage/scene_frame.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace fsg::ql {
namespace {

std::string fmt(double v, int prec = 3) { return io::fixed(v, prec); }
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
void Engine::finish_rows(std::vector<Row>& rows, SceneContext& ctx, const QueryOptions& options) {
  for (Row& row : rows) {
    row.approach = public_frame(approach_frame(store_, ctx, ctx.data.index_of(row.id)));
    if (options.frame == GeometryFrame::World) rotate_row(row, ctx.data.scene.world_to_scene.conjugate());
  }
}

Result Engine::finish(Result r, SceneContext& ctx, const QueryOptions& options) {
  std::vector<Row> rows = r.rows();
  finish_rows(rows, ctx, options);
  std::vector<Row> misses = r.near_misses();
  finish_rows(misses, ctx, options);
  Result out(r.kind(), r.scene(), std::move(rows), r.total_rows(), r.note(), r.text());
  out.set_frame(options.frame, ctx.data.scene.world_to_scene);
  out.set_suggestions(r.suggestions());
  out.set_near_misses(std::move(misses));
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
    try {
      slot->answer_calibration = stored_answer_calibration(scene.config_json);
    } catch (const std::invalid_argument& e) {
      contexts_.erase(scene.id);
      throw StoreError(StoreError::Kind::Corrupt, "scene '" + scene.name + "': " + e.what());
    }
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
  if (!(options.min_p >= 0.0 && options.min_p <= 1.0)) {
    std::ostringstream got;
    got << options.min_p;
    throw QueryError(QueryError::Kind::Semantic, "min_p must be a probability in [0, 1], got " + got.str());
  }
  const ast::Statement st = parse_statement(text);
  const ast::StatementKind kind = st.kind == ast::StatementKind::Explain ? st.explained : st.kind;
  if (st.all_scenes || (options.all_scenes && !st.scene)) return run_all_scenes(st, text, options);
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
  ctx.min_p = options.min_p;
  if (st.kind == ast::StatementKind::Show) return finish(show(st, ctx), ctx, options);
  if (st.kind == ast::StatementKind::Path) return finish(path(st, ctx), ctx, options);

  SceneAnswer a = answer_in(st, text, ctx, options);
  const std::size_t total = a.ex.rows.size();
  std::string note = a.ex.note;
  std::vector<LabelSuggestion> suggestions;
  if (total == 0) {
    suggestions = suggest_labels(a.unmatched, suggestion_labels({&ctx}));
    note += hint_text(suggestions);
  }
  if (kind == ast::StatementKind::Count) a.ex.rows.clear();
  if (options.limit && a.ex.rows.size() > *options.limit) {
    a.ex.rows.resize(*options.limit);
    note = "showing " + std::to_string(*options.limit) + " of " + std::to_string(total) + " rows";
  }
  Result r(public_kind(st.kind), scene->name, std::move(a.ex.rows), total, note, a.plan);
  r.set_suggestions(std::move(suggestions));
  r.set_near_misses(std::move(a.ex.near_misses));
  return finish(std::move(r), ctx, options);
}

Engine::SceneAnswer Engine::answer_in(const ast::Statement& st, const std::string& text, SceneContext& ctx,
                                      const QueryOptions& options) {
  const ast::StatementKind kind = st.kind == ast::StatementKind::Explain ? st.explained : st.kind;
  SceneAnswer a;
  const BoundChain chain =
      bind_chain(st.chain, st.answer ? &*st.answer : nullptr, ctx.data, matcher_, ctx.labels, text);
  const std::size_t with_paths =
      kind == ast::StatementKind::Count ? 0 : options.limit ? *options.limit : SIZE_MAX;
  a.ex = execute_chain(store_, ctx, chain, options.limits, with_paths, &interrupted_, st.order);
  if (a.ex.rows.empty()) a.unmatched = unmatched_labels(chain);
  if (st.kind == ast::StatementKind::Explain) {
    a.plan = std::string("plan for ") + ast::to_string(kind) + " " + st.chain.text + " in scene '" +
             ctx.data.scene.name + "' (label matcher: " + matcher_.name() + ")\n";
    int k = 0;
    for (const std::string& line : a.ex.trace) a.plan += "  " + std::to_string(++k) + ". " + line + "\n";
    a.plan += "  result: " + std::to_string(a.ex.rows.size()) + " row(s)\n";
  }
  return a;
}

// `in all scenes`: the statement in each scene of the store, in scene id order;
// rows keep their scene's order and name their scene.
Result Engine::run_all_scenes(const ast::Statement& st, const std::string& text, const QueryOptions& options) {
  if (st.kind == ast::StatementKind::Show || st.kind == ast::StatementKind::Path) {
    const std::string m = std::string(ast::to_string(st.kind)) +
                          " names one node of one scene: `in all scenes` applies to find, count and explain";
    if (st.all_scenes) throw QueryError(QueryError::Kind::Semantic, m, st.scene_span, text);
    throw QueryError(QueryError::Kind::Semantic, m);
  }
  const ast::StatementKind kind = st.kind == ast::StatementKind::Explain ? st.explained : st.kind;
  std::vector<Scene> scenes = store_.scenes();
  std::sort(scenes.begin(), scenes.end(), [](const Scene& a, const Scene& b) { return a.id < b.id; });
  if (scenes.empty()) {
    Result r(public_kind(st.kind), "", {}, 0, "the database holds no scene", "");
    r.set_all_scenes(true);
    return r;
  }
  std::vector<Row> rows;
  std::vector<std::string> notes;
  std::vector<SceneContext*> contexts;
  std::vector<std::string> unmatched;  // unmatched in every scene so far
  std::string plan;
  std::size_t all_rows = 0;  // before --limit
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    SceneContext& ctx = context(scenes[i]);
    ctx.include_tentative = options.include_tentative;
    ctx.min_p = options.min_p;
    contexts.push_back(&ctx);
    SceneAnswer a = answer_in(st, text, ctx, options);
    plan += a.plan;
    all_rows += a.ex.rows.size();
    if (a.ex.rows.empty()) notes.push_back(a.ex.note);
    if (i == 0) {
      unmatched = a.unmatched;
    } else {
      std::vector<std::string> both;
      for (const std::string& u : unmatched)
        if (std::find(a.unmatched.begin(), a.unmatched.end(), u) != a.unmatched.end()) both.push_back(u);
      unmatched = std::move(both);
    }
    if (kind == ast::StatementKind::Count) a.ex.rows.clear();
    if (options.limit && a.ex.rows.size() > *options.limit) a.ex.rows.resize(*options.limit);
    finish_rows(a.ex.rows, ctx, options);
    for (Row& r : a.ex.rows) rows.push_back(std::move(r));
  }
  std::string note;
  std::vector<LabelSuggestion> suggestions;
  if (all_rows == 0) {
    const std::string n = std::to_string(scenes.size());
    if (!unmatched.empty()) {
      note = "term '" + unmatched.front() + "' matched no node in any of the " + n + " scenes";
    } else {
      note = "no row in any of the " + n + " scenes";
      for (std::size_t i = 0; i < notes.size() && i < 3; ++i) note += (i ? "; " : ": ") + notes[i];
      if (notes.size() > 3) note += "; ...";
    }
    suggestions = suggest_labels(unmatched, suggestion_labels(contexts));
    note += hint_text(suggestions);
  }
  if (options.limit && all_rows > *options.limit) {
    rows.resize(std::min(rows.size(), *options.limit));
    note = "showing " + std::to_string(*options.limit) + " of " + std::to_string(all_rows) + " rows";
  }
  Result r(public_kind(st.kind), "", std::move(rows), all_rows, note, plan);
  r.set_frame(options.frame, Eigen::Quaterniond::Identity());
  r.set_all_scenes(true);
  r.set_suggestions(std::move(suggestions));
  return r;
}

// Labels to suggest from: those of the nodes a term may match (active; tentative ones only when asked for), sorted.
std::vector<std::string> Engine::suggestion_labels(const std::vector<SceneContext*>& contexts) {
  std::vector<std::string> out;
  for (const SceneContext* c : contexts)
    for (const Node& n : c->data.nodes)
      if (n.status == NodeStatus::Active && (!n.tentative || c->include_tentative)) out.push_back(n.label);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<LabelSuggestion> Engine::suggest_labels(const std::vector<std::string>& unmatched,
                                                    const std::vector<std::string>& labels) {
  std::vector<LabelSuggestion> out;
  for (const std::string& u : unmatched) out.push_back({u, closest_words(u, labels, 3)});
  return out;
}

// " (did you mean 'handle'?)", " (did you mean 'handle' for 'handel', 'drawer' for 'drawr'?)"; "" when none.
std::string Engine::hint_text(const std::vector<LabelSuggestion>& suggestions) {
  std::vector<const LabelSuggestion*> with;
  for (const LabelSuggestion& s : suggestions)
    if (!s.labels.empty()) with.push_back(&s);
  if (with.empty()) return "";
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < with.size(); ++i) {
    const std::vector<std::string>& l = with[i]->labels;
    if (i) out += ", ";
    for (std::size_t k = 0; k < l.size(); ++k)
      out += (k == 0 ? "" : k + 1 == l.size() ? " or " : ", ") + ("'" + l[k] + "'");
    if (with.size() > 1) out += " for '" + with[i]->term + "'";
  }
  return out + "?)";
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
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const Node& n = s.nodes[chain[i]];
    PathStep ps;
    ps.id = n.id, ps.external_id = n.external_id, ps.label = n.label, ps.role = to_string(n.role);
    ps.term = static_cast<int>(i);
    if (i < edges.size()) {
      ps.posterior = edges[i]->posterior, ps.edge_kind = to_string(edges[i]->kind), ps.arrow = "<-";
      ps.relation = edges[i]->relation;
    }
    steps.push_back(ps);
  }
  std::vector<Row> rows;
  double c = 1.0;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    Row r = make_row(s, chain[i]);
    r.confidence = c;
    r.probability = c * s.nodes[chain[i]].existence.value_or(1.0);
    r.path = steps;
    rows.push_back(std::move(r));
    if (i < edges.size()) c *= edges[i]->posterior;
  }
  const std::size_t total = rows.size();
  // The same text as the path column of a query's table (one formatter).
  return Result(StatementKind::Path, s.scene.name, std::move(rows), total, "", readable_path(steps) + "\n");
}

}  // namespace fsg::ql
