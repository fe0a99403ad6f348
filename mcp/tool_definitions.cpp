#include "mcp/tool_definitions.h"

namespace fsg::mcp {
namespace {

using nlohmann::json;

json scene_property() {
  return {{"type", "string"},
          {"description", "Scene name or id (list_scenes). May be left out when the database holds one scene."}};
}

json schema(json properties, json required = json::array()) {
  return {{"type", "object"}, {"properties", std::move(properties)}, {"required", std::move(required)},
          {"additionalProperties", false}};
}

json tool(const char* name, const char* title, const char* description, json input_schema) {
  return {{"name", name},
          {"title", title},
          {"description", description},
          {"inputSchema", std::move(input_schema)},
          // Nothing here writes, and nothing reaches outside the database.
          {"annotations", {{"readOnlyHint", true}, {"openWorldHint", false}}}};
}

json build() {
  const json limit = {{"type", "integer"}, {"minimum", 0}, {"maximum", 1000}, {"default", 20},
                      {"description", "At most this many rows (0: only the count). The answer says when rows were left out."}};
  const json tentative = {{"type", "boolean"}, {"default", false},
                          {"description", "Let tentative nodes (an ingest found them unlikely to exist) answer too."}};
  json tools = json::array();
  tools.push_back(tool("list_scenes", "List scenes",
                       "The scenes of the database: id, name, source and node counts (active nodes answer "
                       "queries; tentative ones only when asked; retired ones were merged into others).",
                       schema(json::object())));
  tools.push_back(tool(
      "describe_scene", "Describe a scene's vocabulary",
      "What a scene holds, to write queries with: node counts by role (object, carrier: a part such as "
      "a drawer or door, unit: an interactive element such as a handle or knob), every label with its "
      "role and node count, and the links between labels (child <- parent, as an FSGQL chain to paste) "
      "with their edge counts and relation texts (the affordance: \"pull to open or close\"). Call this "
      "before querying a scene.",
      schema({{"scene", scene_property()}})));
  tools.push_back(tool(
      "query", "Run an FSGQL query",
      "Run one FSGQL statement and return its rows: node id, label, role, confidence (product of the "
      "path's edge posteriors and label-match scores), P(exists), centroid and box (metres; scene frame, "
      "z up), approach direction, the relation text of the row's edge to its parent, and the path that "
      "justified it (\"handle #5 <-0.85 \\\"pull to open or close\\\" drawer #4\"). The leftmost term is "
      "the answer. Syntax: `a <- b` a is a part of b (`<<-` at any depth, `->` parent of); labels are "
      "open-vocabulary (quote several words: \"control panel\"; =label is exact; * any; #12 one node; "
      "unit:knob restricts the role); ordinals [2], [top], [leftmost], [2 from left], [last]; attributes "
      "{score > 0.5, z < 1.2}; predicates near, on, in, above, below, left of, right of, nearest, with "
      "an optional distance near(30cm), combined with and/or/not; `count CHAIN`; `find TERM of CHAIN`; "
      "`show #12`; `path #12`; `in scene \"NAME\"`. Example: handle <- drawer[2 from top] <- cabinet "
      "near kettle. A malformed query is an error with line, column and carets under the fault.",
      schema({{"query", {{"type", "string"}, {"description", "One FSGQL statement."}}},
              {"scene", scene_property()},
              {"limit", limit},
              {"tentative", tentative},
              {"frame",
               {{"type", "string"}, {"enum", {"scene", "world"}}, {"default", "scene"},
                {"description", "Frame of the geometry: scene (gravity-aligned, z up) or world (the frame of the "
                                "sequence the scene was ingested from)."}}}},
             {"query"})));
  tools.push_back(tool("explain", "Explain a query",
                       "How a query runs: the plan (the seed term and why, each walk and filter with the number "
                       "of candidates it looked at and kept) and then its rows as a table. Use it when a query "
                       "answers nothing or too much, to see which step dropped or kept what.",
                       schema({{"query", {{"type", "string"}, {"description", "An FSGQL chain, `count CHAIN`, or "
                                                                              "an `explain` statement."}}},
                               {"scene", scene_property()},
                               {"limit", limit},
                               {"tentative", tentative}},
                              {"query"})));
  tools.push_back(tool("show_node", "Show a node",
                       "Everything about one node: label, role, score, centroid, box, status, its parent and "
                       "child edges (kind, posterior, status, relation text), candidate parents with their "
                       "probabilities, and observations.",
                       schema({{"node",
                                {{"type", {"string", "integer"}},
                                 {"description", "The node: its store id (12 or \"#12\") or external id (\"cab-1-d00\")."}}},
                               {"scene", scene_property()}},
                              {"node"})));
  return tools;
}

}  // namespace

const json& tool_definitions() {
  static const json tools = build();
  return tools;
}

const json* find_tool(const std::string& name) {
  for (const json& t : tool_definitions())
    if (t["name"] == name) return &t;
  return nullptr;
}

const std::string& server_instructions() {
  static const std::string text =
      "fsg answers questions about functional 3D scene graphs of rooms: objects (cabinet, oven), their "
      "parts (drawer, door) and the interactive elements on them (handle, knob, switch), each with a 3D "
      "box, linked child <- parent with a posterior and a relation text (the affordance). Start with "
      "list_scenes and describe_scene to learn a scene's labels and links, then ask with query (FSGQL, "
      "e.g. handle <- drawer[2 from top] <- cabinet); explain shows why a query answers what it does, "
      "show_node everything about one node. The database is read-only here.";
  return text;
}

}  // namespace fsg::mcp
