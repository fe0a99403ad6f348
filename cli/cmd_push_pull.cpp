// `fsg push` and `fsg pull`: scenes between an embedded SQLite file and a
// PostgreSQL server (docs/storage.md, "Moving scenes"). A robot maps offline
// into its file, then pushes; a planner pulls a scene to work without the server.
#include "cli/command.h"
#include "cli/common.h"

#include <algorithm>
#include <iostream>

namespace fsg::cli {
namespace {

// Whether the copy's nodes have the ids of the graph's.
bool ids_kept(const SceneGraph& g, const std::vector<Node>& copy) {
  std::vector<NodeId> a, b;
  for (const Node& n : g.nodes) a.push_back(n.id);
  for (const Node& n : copy) b.push_back(n.id);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

// Copies the scenes of `from` (all, or the one `ref` names) into `to`, in one
// transaction: every scene or none. Node ids are kept where free in `to`, so
// into a store without them the fsg-graph export is the same text; the
// ingest record (for --resume) goes along.
int copy_scenes(const std::string& verb, const std::string& from_path, const std::string& to_path,
                const std::optional<std::string>& ref, bool replace) {
  Store from = open_store_for_reading(from_path);
  std::vector<Scene> scenes;
  if (ref)
    scenes.push_back(resolve_scene(from, ref));
  else
    scenes = from.scenes();
  if (scenes.empty()) throw StoreError(StoreError::Kind::NotFound, "'" + from.path() + "' has no scenes");
  OpenOptions o;
  o.mode = OpenOptions::Mode::Create;
  o.verify = true;
  Store to = Store::open(to_path, o);
  Store::Transaction tx(to);
  for (const Scene& s : scenes) {
    if (auto existing = to.find_scene(s.name)) {
      if (!replace)
        throw StoreError(StoreError::Kind::Invalid, "scene '" + s.name + "' already exists in '" + to.path() +
                                                        "' (use --replace to overwrite it)");
      to.delete_scene(existing->id);
    }
    const SceneGraph g = from.read_scene_graph(s.id, true);
    const SceneId id = to.write_scene_graph(g);
    if (auto st = from.ingest_state(s.id)) {
      // An unfinished ingest's snapshot names the scene's nodes by their ids:
      // renumbered (the receiver's other scenes hold them), a --resume there
      // would write onto other nodes, so that record stays behind.
      if (st->engine_state.empty() || ids_kept(g, to.nodes(id))) {
        st->scene_id = id;
        to.save_ingest_state(*st);
      } else {
        std::cerr << "warning: scene '" << s.name << "': its node ids are taken in '" << to.path()
                  << "', so they were renumbered and its unfinished ingest cannot go on there (finish it with "
                     "`fsg ingest --resume` in '"
                  << from.path() << "', then copy it again with --replace)\n";
      }
    }
    std::cout << verb << " scene '" << s.name << "': " << g.nodes.size() << " nodes, " << g.edges.size()
              << " edges\n";
  }
  tx.commit();
  return kExitOk;
}

}  // namespace

Command push_command() {
  CommandSpec spec{"push", "SQLITE_DB SERVER [--scene S] [--replace]",
                   "Copy scenes from a database file to a PostgreSQL server.\n"
                   "All in one transaction, with their points and ingest records; node ids are\n"
                   "kept where the server has them free (docs/storage.md, \"Moving scenes\").",
                   {{"scene", "S", "only this scene (name or id)"},
                    {"replace", "", "replace scenes of the same name on the server"}},
                   2,
                   2};
  return {spec, [](const Args& a) {
            if (Store::is_server_address(a.positional(0)) || !Store::is_server_address(a.positional(1)))
              throw UsageError("fsg push: copies from a database file to a server (postgresql://...); "
                               "`fsg pull SERVER FILE` copies the other way");
            return copy_scenes("pushed", a.positional(0), a.positional(1), a.value("scene"), a.has("replace"));
          }};
}

Command pull_command() {
  CommandSpec spec{"pull", "SERVER SQLITE_DB [--scene S] [--replace]",
                   "Copy scenes from a PostgreSQL server into a database file.\n"
                   "The file is created if missing; all in one transaction.",
                   {{"scene", "S", "only this scene (name or id)"},
                    {"replace", "", "replace scenes of the same name in the file"}},
                   2,
                   2};
  return {spec, [](const Args& a) {
            if (!Store::is_server_address(a.positional(0)) || Store::is_server_address(a.positional(1)))
              throw UsageError("fsg pull: copies from a server (postgresql://...) to a database file; "
                               "`fsg push FILE SERVER` copies the other way");
            return copy_scenes("pulled", a.positional(0), a.positional(1), a.value("scene"), a.has("replace"));
          }};
}

}  // namespace fsg::cli
