// The "arguments" object of a tools/call, checked against the tool's input
// schema: unknown names (with a did-you-mean), missing required ones and wrong
// types are ToolErrors, which the model sees as an isError result and can fix.
#pragma once

#include "io/json_reader.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace fsg::mcp {

// A tool that failed: answered as a result with isError true and this message.
class ToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  // `definition` is the tool's entry of tool_definitions(); `args` the call's
  // "arguments" (absent: none). Throws ToolError for an argument the schema
  // does not name and for a missing required one. A null value counts as absent.
  Arguments(const nlohmann::json& definition, const std::optional<io::Value>& args);

  std::optional<std::string> text(const char* key) const;
  std::string required_text(const char* key) const;
  std::optional<std::int64_t> integer(const char* key, std::int64_t lo, std::int64_t hi) const;
  std::optional<bool> boolean(const char* key) const;
  // A string, or an integer written as its digits (show_node's "node").
  std::optional<std::string> text_or_integer(const char* key) const;

 private:
  const nlohmann::json* find(const char* key) const;
  [[noreturn]] void fail(const char* key, const std::string& what) const;
  std::string tool_;
  const nlohmann::json* args_{nullptr};
};

}  // namespace fsg::mcp
