#include "tests/postgres/pg_graphs.h"

#include "storage/interchange/graph_json.h"
#include "tests/test_support.h"

#include <algorithm>
#include <map>

namespace fsg::test {

std::string pg_database_with_roles() {
  const std::string db = new_pg_database();
  Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  const CommandResult r = run_shell("\"$FSG_PG_BIN/psql\" -X -q -v ON_ERROR_STOP=1 " + quoted(db) + " -f " +
                                    quoted(source_path("scripts/pg-roles.sql")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return db;
}

std::string ranked_graph_json(const Store& store, SceneId scene) {
  SceneGraph g = store.read_scene_graph(scene, true);
  std::vector<NodeId> ids;
  for (const Node& n : g.nodes) ids.push_back(n.id);
  std::sort(ids.begin(), ids.end());
  std::map<NodeId, NodeId> rank;
  for (std::size_t i = 0; i < ids.size(); ++i) rank[ids[i]] = static_cast<NodeId>(i + 1);
  const auto r = [&](NodeId id) { return id == kNoNode ? kNoNode : rank.at(id); };
  g.scene.id = 0;
  for (Node& n : g.nodes) n.id = r(n.id), n.scene_id = 0;
  for (Edge& e : g.edges) e.id = 0, e.scene_id = 0, e.child_id = r(e.child_id), e.parent_id = r(e.parent_id);
  for (Candidate& c : g.candidates) c.child_id = r(c.child_id), c.parent_id = r(c.parent_id);
  for (CandidateSnapshot& h : g.candidate_history) h.child_id = r(h.child_id), h.parent_id = r(h.parent_id);
  for (Observation& o : g.observations) o.node_id = r(o.node_id);
  for (auto& [node, cloud] : g.geometry) node = r(node);
  for (auto& [node, votes] : g.label_votes) node = r(node);
  std::string out = write_graph_json({g}, true);
  for (const NodeMerge& m : store.merges(scene))
    out += "\nmerge " + std::to_string(r(m.old_id)) + " -> " + std::to_string(r(m.survivor_id)) + " after frame " +
           std::to_string(m.frame);
  return out;
}

}  // namespace fsg::test
