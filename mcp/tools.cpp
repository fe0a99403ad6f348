#include "mcp/tools.h"

#include "mcp/answer_json.h"
#include "mcp/arguments.h"
#include "mcp/jsonrpc.h"
#include "mcp/scene_vocabulary.h"
#include "mcp/tool_definitions.h"
#include "query/errors.h"
#include "query/format.h"
#include "storage/node_counts.h"

#include <algorithm>
#include <cctype>

namespace fsg::mcp {
namespace {

using nlohmann::json;

Store open_read_only(const std::string& path) {
  OpenOptions o;
  o.mode = OpenOptions::Mode::ReadOnly;
  return Store::open(path, o);
}

ql::Connection connect(const std::string& path) {
  const ql::Database db = ql::Database::open(path);
  if (!db.ok()) throw std::runtime_error(db.error());
  return db.connect();
}

json text_result(const std::string& text, bool is_error = false) {
  return {{"content", json::array({{{"type", "text"}, {"text", text}}})}, {"isError", is_error}};
}

// Structured results also come as their serialized JSON in a text block, for
// clients that show the model only the content (as the MCP specification asks).
json structured_result(json value) {
  json r = text_result(to_line(value));
  r["structuredContent"] = std::move(value);
  return r;
}

std::string scene_list(const Store& store) {
  std::string list;
  for (const Scene& s : store.scenes()) list += (list.empty() ? "" : ", ") + s.name;
  return list.empty() ? "none" : list;
}

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() < 19 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// Whether `q` already starts with the keyword `explain` (any case).
bool starts_with_explain(const std::string& q) {
  const auto start = q.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || q.size() - start < 7) return false;
  std::string word = q.substr(start, 7);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word == "explain" && (q.size() == start + 7 || std::isspace(static_cast<unsigned char>(q[start + 7])));
}

}  // namespace

Tools::Tools(const std::string& db_path, ToolLimits limits)
    : store_(open_read_only(db_path)), conn_(connect(db_path)), limits_(limits), data_version_(store_.data_version()) {}

json Tools::definitions() { return tool_definitions(); }

json Tools::call(const std::string& name, const std::optional<io::Value>& arguments) {
  const json* definition = find_tool(name);
  if (!definition) {
    std::vector<std::string> names;
    std::string list;
    for (const json& t : tool_definitions()) {
      names.push_back(t["name"].get<std::string>());
      list += (list.empty() ? "" : ", ") + names.back();
    }
    const std::string near = ql::closest_word(name, names);
    throw RpcError(kInvalidParams, "Unknown tool: " + to_line(json(name)) +
                                       (near.empty() ? "" : " (did you mean \"" + near + "\"?)") + "; tools: " + list);
  }
  try {
    refresh_if_changed();
    const Arguments a(*definition, arguments);
    if (name == "list_scenes") return list_scenes(a);
    if (name == "describe_scene") return describe_scene(a);
    if (name == "query") return query(a);
    if (name == "explain") return explain(a);
    return show_node(a);
  } catch (const ToolError& e) {
    return text_result(e.what(), true);
  } catch (const StoreError& e) {  // the database went away or broke under the server
    return text_result(name + ": " + e.what(), true);
  }
}

void Tools::refresh_if_changed() {
  // Another process committed (an ingest): later queries see its writes.
  const std::int64_t v = store_.data_version();
  if (v == data_version_) return;
  data_version_ = v;
  conn_.refresh();
}

Scene Tools::scene_of(const std::optional<std::string>& ref) const {
  if (ref) {
    const auto s = store_.find_scene_by_name_or_id(*ref);
    if (!s) throw ToolError("no scene '" + *ref + "' in the database (scenes: " + scene_list(store_) + ")");
    return *s;
  }
  const std::vector<Scene> all = store_.scenes();
  if (all.empty()) throw ToolError("the database holds no scene");
  if (all.size() > 1)
    throw ToolError("the database holds " + std::to_string(all.size()) + " scenes (" + scene_list(store_) +
                    "); choose one with the \"scene\" argument");
  return all.front();
}

ql::QueryOptions Tools::query_options(const Arguments& a, bool rows) {
  ql::QueryOptions o;
  o.scene = a.text("scene");
  o.limit = static_cast<std::size_t>(
      a.integer("limit", 0, static_cast<std::int64_t>(limits_.max_rows)).value_or(static_cast<std::int64_t>(limits_.default_rows)));
  o.include_tentative = a.boolean("tentative").value_or(false);
  if (rows) {
    const std::string frame = a.text("frame").value_or("scene");
    if (frame != "scene" && frame != "world")
      throw ToolError("query: argument \"frame\" must be \"scene\" or \"world\", not " + to_line(json(frame)));
    if (frame == "world") o.frame = ql::GeometryFrame::World;
  }
  return o;
}

ql::Result Tools::run(const std::string& statement, const ql::QueryOptions& options) {
  ql::Result r = conn_.execute(statement, options);
  if (!r.ok()) {
    std::string error = r.error();
    // The library names the language's way to choose a scene; a tool call has its own too.
    if (error.find("choose one with `in scene") != std::string::npos) error += " or the \"scene\" argument";
    throw ToolError(error);
  }
  // The library answers a scene that is not there with an empty result and a note.
  const std::vector<std::string> scenes = conn_.scenes();
  if (std::find(scenes.begin(), scenes.end(), r.scene()) == scenes.end()) throw ToolError(r.note());
  return r;
}

json Tools::list_scenes(const Arguments&) {
  json scenes = json::array();
  for (const SceneStats& s : store_.stats().scenes) {
    const NodeCounts c = node_counts(store_, s.scene_id);
    scenes.push_back({{"id", s.scene_id},
                      {"name", s.name},
                      {"source", store_.find_scene(s.scene_id)->source},
                      {"nodes", s.nodes},
                      {"active", c.active},
                      {"tentative", c.tentative},
                      {"retired", c.retired},
                      {"edges", s.edges}});
  }
  return structured_result({{"scenes", std::move(scenes)}});
}

json Tools::describe_scene(const Arguments& a) { return structured_result(scene_vocabulary(store_, scene_of(a.text("scene")))); }

json Tools::query(const Arguments& a) {
  const ql::QueryOptions options = query_options(a, true);
  json answer = answer_json(run(a.required_text("query"), options), options.limit);
  if (answer["truncated"] == true)
    answer["note"] = answer.value("note", std::string("rows were left out")) + "; pass a larger \"limit\" (at most " +
                     std::to_string(limits_.max_rows) + ") for more";
  return structured_result(std::move(answer));
}

json Tools::explain(const Arguments& a) {
  const std::string q = a.required_text("query");
  const ql::Result r = run(starts_with_explain(q) ? q : "explain " + q, query_options(a, false));
  return text_result(ql::format_result(r, ql::OutputMode::Table));
}

json Tools::show_node(const Arguments& a) {
  std::string ref = *a.text_or_integer("node");
  if (!ref.empty() && ref[0] == '#') ref.erase(0, 1);
  if (ref.empty()) throw ToolError("show_node: argument \"node\" is empty (a store id such as 12, or an external id)");
  // The node's scene: the one named, else the one holding it (store ids are
  // unique in a database; an external id may repeat across scenes).
  Scene scene;
  if (const auto named = a.text("scene")) {
    scene = scene_of(named);
  } else {
    std::vector<Scene> holders;
    std::optional<Node> by_id;
    if (all_digits(ref)) by_id = store_.find_node(std::stoll(ref));
    if (by_id) holders.push_back(*store_.find_scene(by_id->scene_id));
    else
      for (const Scene& s : store_.scenes())
        if (store_.find_node_by_external_id(s.id, ref)) holders.push_back(s);
    if (holders.empty()) throw ToolError("no node '" + ref + "' in the database");
    if (holders.size() > 1) {
      std::string list;
      for (const Scene& s : holders) list += (list.empty() ? "" : ", ") + s.name;
      throw ToolError("node '" + ref + "' is in " + std::to_string(holders.size()) + " scenes (" + list +
                      "); choose one with the \"scene\" argument");
    }
    scene = holders.front();
  }
  ql::QueryOptions o;
  o.scene = "#" + std::to_string(scene.id);
  const ql::Result r = run("show " + fsgql_string(ref), o);
  if (r.text().empty()) throw ToolError(r.note());  // not in that scene
  return text_result(r.text());
}

}  // namespace fsg::mcp
