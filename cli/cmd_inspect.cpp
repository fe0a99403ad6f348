// Read-only inspection: `fsg scenes`, `fsg stats`, `fsg show`.
#include "cli/command.h"
#include "cli/common.h"
#include "engine/candidate_text.h"
#include "storage/node_counts.h"

#include <iomanip>
#include <iostream>

namespace fsg::cli {
namespace {

using nlohmann::json;

json stats_json(const SceneStats& s, const NodeCounts& c) {
  json j = {{"scene", s.name},
            {"id", s.scene_id},
            {"nodes",
             {{"total", s.nodes}, {"active", c.active}, {"tentative", c.tentative}, {"retired", c.retired},
              {"objects", s.objects}, {"carriers", s.carriers}, {"units", s.units}}},
            {"edges",
             {{"total", s.edges}, {"part", s.part_edges}, {"remote", s.remote_edges}, {"confirmed", s.confirmed_edges}}},
            {"candidates", s.candidates},
            {"observations", s.observations},
            {"points", s.points}};
  if (!s.bounds.is_empty()) j["bounds"] = {{"min", vec_json(s.bounds.min)}, {"max", vec_json(s.bounds.max)}};
  return j;
}

std::string fmt_vec(const Eigen::Vector3d& v) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << v.x() << " " << v.y() << " " << v.z();
  return o.str();
}

std::string node_ref(const Store& store, NodeId id) {
  if (id == kNoNode) return "(none)";
  auto n = store.find_node(id);
  return n ? "#" + std::to_string(id) + " " + n->label + " (" + to_string(n->role) + ")" : "#" + std::to_string(id);
}

}  // namespace

Command scenes_command() {
  CommandSpec spec{"scenes", "DB [--format F | --json]", "List the scenes in DB with their node and edge counts.",
                   {{"format", "F", "table (default), box, markdown, csv, tsv or json"},
                    {"json", "", "same as --format json"}},
                   1, 1};
  return {spec, [](const Args& a) {
            const ql::OutputMode mode = output_mode(a, ql::OutputMode::Table);
            Store store = open_store_for_reading(a.positional(0));
            const StoreStats st = store.stats();
            if (mode == ql::OutputMode::Json) {
              json rows = json::array();
              for (const SceneStats& s : st.scenes) {
                const Scene sc = *store.find_scene(s.scene_id);
                const NodeCounts c = node_counts(store, s.scene_id);
                rows.push_back({{"id", s.scene_id}, {"name", s.name}, {"source", sc.source}, {"nodes", s.nodes},
                                {"active", c.active}, {"tentative", c.tentative}, {"retired", c.retired},
                                {"edges", s.edges}});
              }
              print_json(rows);
              return kExitOk;
            }
            if (st.scenes.empty() && !ql::machine_readable(mode)) {
              std::cout << "(no scenes)\n";
              return kExitOk;
            }
            // nodes = active + tentative + retired; queries answer the active ones.
            ql::TextTable t{{"id", "name", "nodes", "active", "tentative", "retired", "edges", "source"}, {}};
            for (const SceneStats& s : st.scenes) {
              const NodeCounts c = node_counts(store, s.scene_id);
              t.rows.push_back({std::to_string(s.scene_id), s.name, std::to_string(s.nodes), std::to_string(c.active),
                                std::to_string(c.tentative), std::to_string(c.retired), std::to_string(s.edges),
                                store.find_scene(s.scene_id)->source});
            }
            std::cout << ql::render_table(t, mode);
            return kExitOk;
          }};
}

Command stats_command() {
  CommandSpec spec{"stats", "DB [--scene S] [--json]",
                   "Counts by role and edge kind, bounds, and the schema version.",
                   {{"scene", "S", "only this scene (name or id)"}, {"json", "", "print JSON"}}, 1, 1};
  return {spec, [](const Args& a) {
            Store store = open_store_for_reading(a.positional(0));
            std::optional<SceneId> only;
            if (a.value("scene")) only = resolve_scene(store, a.value("scene")).id;
            const StoreStats st = store.stats(only);
            SceneStats total;
            total.name = "(all)";
            std::vector<NodeCounts> counts;
            NodeCounts all;
            for (const SceneStats& s : st.scenes) {
              counts.push_back(node_counts(store, s.scene_id));
              all.nodes += counts.back().nodes, all.active += counts.back().active;
              all.tentative += counts.back().tentative, all.retired += counts.back().retired;
              total.nodes += s.nodes, total.objects += s.objects, total.carriers += s.carriers, total.units += s.units;
              total.edges += s.edges, total.part_edges += s.part_edges, total.remote_edges += s.remote_edges;
              total.confirmed_edges += s.confirmed_edges, total.candidates += s.candidates;
              total.observations += s.observations, total.points += s.points;
            }
            if (a.has("json")) {
              json scenes = json::array();
              for (std::size_t i = 0; i < st.scenes.size(); ++i) scenes.push_back(stats_json(st.scenes[i], counts[i]));
              json t = stats_json(total, all);
              t.erase("scene");
              t.erase("id");
              print_json({{"database", store.path()}, {"schema_version", st.schema_version}, {"scenes", scenes},
                          {"total", t}});
              return kExitOk;
            }
            std::cout << "database " << store.path() << " (schema version " << st.schema_version << ")\n";
            auto line = [](const SceneStats& s, const NodeCounts& c) {
              std::cout << "scene " << s.name << ": " << s.nodes << " nodes (" << node_counts_text(c) << "; "
                        << s.objects << " objects, "
                        << s.carriers << " carriers, " << s.units << " units), " << s.edges << " edges ("
                        << s.part_edges << " part, " << s.remote_edges << " remote; " << s.confirmed_edges
                        << " confirmed), " << s.candidates << " candidates, " << s.observations << " observations, "
                        << s.points << " points\n";
              if (!s.bounds.is_empty())
                std::cout << "  bounds min " << fmt_vec(s.bounds.min) << "  max " << fmt_vec(s.bounds.max) << "\n";
            };
            for (std::size_t i = 0; i < st.scenes.size(); ++i) line(st.scenes[i], counts[i]);
            if (st.scenes.size() > 1) line(total, all);
            return kExitOk;
          }};
}

Command show_command() {
  CommandSpec spec{"show", "DB NODE [--scene S] [--json]",
                   "Show a node (numeric id or external id): attributes, parents, children, its\n"
                   "candidate objects (stage 3's distribution) beside the carrier decision (stage 4)\n"
                   "with a legend of the numbers (docs/cli.md), observations.",
                   {{"scene", "S", "look the node up in this scene"}, {"json", "", "print JSON"}}, 2, 2};
  return {spec, [](const Args& a) {
            Store store = open_store_for_reading(a.positional(0));
            std::optional<Scene> scene;
            if (a.value("scene")) scene = resolve_scene(store, a.value("scene"));
            const Node n = resolve_node(store, a.positional(1), scene);
            const auto parents = store.parent_edges(n.id);
            const auto children = store.child_edges(n.id);
            const auto cands = store.candidates(n.id);
            const auto obs = store.observations(n.id);
            const Scene sc = *store.find_scene(n.scene_id);
            // A node reconciliation merged away: where it went (the chain to the node holding it now).
            const auto chain = store.merge_chain(n.id);
            if (a.has("json")) {
              auto edge_json = [&](const Edge& e, NodeId other) {
                const Node o = store.get_node(other);
                return json{{"id", other}, {"label", o.label}, {"role", to_string(o.role)}, {"kind", to_string(e.kind)},
                            {"relation", e.relation}, {"posterior", e.posterior}, {"status", to_string(e.status)}};
              };
              json jp = json::array(), jc = json::array(), jk = json::array();
              for (const Edge& e : parents) jp.push_back(edge_json(e, e.parent_id));
              for (const Edge& e : children) jc.push_back(edge_json(e, e.child_id));
              // Over objects (stage 3); `chosen`: the highest decision (engine/candidate_text.h).
              const Candidate* chosen = chosen_candidate(cands);
              for (const Candidate& c : cands)
                jk.push_back({{"parent", c.parent_id == kNoNode ? json(nullptr) : json(c.parent_id)},
                              {"probability", c.probability}, {"log_odds", c.log_odds},
                              {"observations", c.observations}, {"decision", c.decision}, {"chosen", &c == chosen}});
              print_json({{"id", n.id}, {"external_id", n.external_id}, {"scene", sc.name}, {"label", n.label},
                          {"role", to_string(n.role)}, {"score", n.score}, {"centroid", vec_json(n.centroid)},
                          {"box_min", vec_json(n.box.min)}, {"box_max", vec_json(n.box.max)},
                          {"point_count", n.point_count}, {"observation_count", n.observation_count},
                          {"first_frame", n.first_frame}, {"last_frame", n.last_frame},
                          {"status", to_string(n.status)},
                          {"existence", n.existence ? json(*n.existence) : json(nullptr)}, {"tentative", n.tentative},
                          {"merged_into", chain.empty() ? json(nullptr)
                                                        : json{{"id", chain.front().survivor_id},
                                                               {"frame", chain.front().frame},
                                                               {"now", chain.back().survivor_id}}},
                          {"parents", jp}, {"children", jc}, {"candidates", jk}, {"observations", obs.size()}});
              return kExitOk;
            }
            std::cout << "node #" << n.id << (n.external_id.empty() ? "" : " (" + n.external_id + ")") << " in scene "
                      << sc.name << "\n"
                      << "  label     " << n.label << "\n  role      " << to_string(n.role) << "\n  score     "
                      << n.score << "\n  centroid  " << fmt_vec(n.centroid) << "\n  box       " << fmt_vec(n.box.min)
                      << "  ..  " << fmt_vec(n.box.max) << "\n  points    " << n.point_count << "\n  seen      "
                      << n.observation_count << " times";
            if (n.first_frame != kNoFrame) std::cout << " (frames " << n.first_frame << ".." << n.last_frame << ")";
            std::cout << "\n  status    " << to_string(n.status) << "\n";
            if (n.existence)
              std::cout << "  exists    P = " << *n.existence << (n.tentative ? " (tentative: left out of answers)" : "")
                        << "\n";
            for (std::size_t i = 0; i < chain.size(); ++i)
              std::cout << (i == 0 ? "  merged    into " : "            then ") << node_ref(store, chain[i].survivor_id)
                        << " after frame " << chain[i].frame << "\n";
            std::cout << "parents:\n";
            if (parents.empty()) std::cout << "  (none)\n";
            for (const Edge& e : parents)
              std::cout << "  " << node_ref(store, e.parent_id) << "  " << to_string(e.kind) << ", p=" << e.posterior
                        << ", " << to_string(e.status) << (e.relation.empty() ? "" : ", \"" + e.relation + "\"") << "\n";
            std::cout << "children:\n";
            if (children.empty()) std::cout << "  (none)\n";
            for (const Edge& e : children)
              std::cout << "  " << node_ref(store, e.child_id) << "  " << to_string(e.kind) << ", p=" << e.posterior
                        << ", " << to_string(e.status) << (e.relation.empty() ? "" : ", \"" + e.relation + "\"") << "\n";
            const CandidateTextLookup lookup{[&](NodeId id) { return store.find_node(id); },
                                             [&](NodeId id) { return store.parent_edges(id); }};
            std::cout << candidate_section(cands, parents, lookup, "");
            std::cout << "observations: " << obs.size() << "\n";
            return kExitOk;
          }};
}

}  // namespace fsg::cli
