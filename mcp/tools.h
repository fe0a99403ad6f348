// The tools `fsg mcp` offers (docs/mcp.md): list_scenes, describe_scene,
// query, explain and show_node, over one read-only store handle and one query
// connection. Internal to mcp/ (nlohmann types).
#pragma once

#include "fsg/query.h"
#include "io/json_reader.h"
#include "storage/store.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace fsg::mcp {

struct ToolLimits {
  std::size_t default_rows{20};  // rows a query returns when the call names no "limit"
  std::size_t max_rows{1000};    // the largest "limit" accepted
};

class Arguments;  // the "arguments" of one call, checked against the tool's schema (tools.cpp)

class Tools {
 public:
  // Opens `db_path` read-only (throws StoreError naming what is wrong).
  Tools(const std::string& db_path, ToolLimits limits);

  // The "tools" array of a tools/list result: name, title, description,
  // inputSchema (JSON Schema) and annotations (read-only, closed world).
  static nlohmann::json definitions();

  // A tools/call result: {"content": [{"type": "text", "text"}], "isError"
  // [, "structuredContent"]}. A failing tool (bad query, unknown scene or
  // node, a bad argument) is a result with isError true and the message, so
  // the model can read it and retry. Throws RpcError (invalid params) for an
  // unknown tool name only.
  nlohmann::json call(const std::string& name, const std::optional<io::Value>& arguments);

 private:
  nlohmann::json list_scenes(const Arguments& a);
  nlohmann::json describe_scene(const Arguments& a);
  nlohmann::json query(const Arguments& a);
  nlohmann::json explain(const Arguments& a);
  nlohmann::json show_node(const Arguments& a);
  ql::QueryOptions query_options(const Arguments& a, bool rows);
  Scene scene_of(const std::optional<std::string>& ref) const;
  ql::Result run(const std::string& statement, const ql::QueryOptions& options);
  void refresh_if_changed();

  Store store_;
  ql::Connection conn_;
  ToolLimits limits_;
  std::int64_t data_version_;
};

}  // namespace fsg::mcp
