// The tools' names, descriptions and input schemas (JSON Schema), as
// tools/list returns them: the one list that argument checking reads too.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace fsg::mcp {

// The "tools" array of tools/list.
const nlohmann::json& tool_definitions();
// One tool's definition, or nullptr.
const nlohmann::json* find_tool(const std::string& name);
// The text of initialize's "instructions": what fsg is and how to start.
const std::string& server_instructions();

}  // namespace fsg::mcp
