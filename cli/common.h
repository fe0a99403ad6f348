// Helpers shared by the subcommands: opening the store, resolving scene and
// node references, JSON output.
#pragma once

#include "cli/args.h"
#include "storage/store.h"

#include <nlohmann/json.hpp>

#include <string>

namespace fsg::cli {

Store open_store_for_reading(const std::string& path);
Store open_store_for_writing(const std::string& path);

// --scene NAME|ID, or the only scene when the store has exactly one.
Scene resolve_scene(const Store& store, const std::optional<std::string>& name_or_id);

// A node reference: the store's numeric id, or an external id (searched in
// `scene` when given, else in every scene; ambiguous references are errors).
Node resolve_node(const Store& store, const std::string& ref, const std::optional<Scene>& scene);

nlohmann::json vec_json(const Eigen::Vector3d& v);
void print_json(const nlohmann::json& j);

}  // namespace fsg::cli
