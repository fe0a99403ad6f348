// Helpers shared by the subcommands: opening the store, resolving scene and
// node references, JSON output.
#pragma once

#include "cli/args.h"
#include "fsg/query.h"
#include "query/text_table.h"
#include "storage/store.h"

#include <nlohmann/json.hpp>

#include <string>

namespace fsg::cli {

// A failure the command reports as "fsg CMD: MESSAGE" with exit code 1.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws StoreError NotFound, with a hint how to make one, when `path` does not exist.
void require_database_file(const std::string& path);
Store open_store_for_reading(const std::string& path);
Store open_store_for_writing(const std::string& path);

// --frame scene|world (default scene): true for world.
bool world_frame_option(const Args& a);

// --scene NAME|ID, or the only scene when the store has exactly one.
Scene resolve_scene(const Store& store, const std::optional<std::string>& name_or_id);

// A node reference: the store's numeric id, or an external id (searched in
// `scene` when given, else in every scene; ambiguous references are errors).
Node resolve_node(const Store& store, const std::string& ref, const std::optional<Scene>& scene);

// "no scene 'x' in the database (scenes: a, b)".
std::string missing_scene_message(const std::string& wanted, const std::vector<std::string>& scenes);
// For the query library's "the database holds N scenes ...; choose one with
// `in scene "NAME"`": the CLI's own way to choose one (e.g. "--scene NAME"), else "".
std::string scene_choice_hint(const std::string& error, const std::string& how);

// The query library answers a statement about a scene that is not there with
// an empty result and a note; the CLI and the REPL fail it (exit 1) with that note.
void require_known_scene(const ql::Result& r, const ql::Connection& conn);

// The width text tables are fitted to (0: none): `--width N` when given (0
// keeps full width), else the terminal's columns when standard output is a
// terminal (TIOCGWINSZ, else $COLUMNS, else 80), else 0: pipes and files get
// full lines.
std::size_t table_width_option(const Args& a);
// The terminal's columns when standard output is a terminal, else 0.
std::size_t stdout_terminal_width();

// --format F (or --json, the same as --format json) of a read command.
ql::OutputMode output_mode(const Args& a, ql::OutputMode fallback);

nlohmann::json vec_json(const Eigen::Vector3d& v);
void print_json(const nlohmann::json& j);

}  // namespace fsg::cli
