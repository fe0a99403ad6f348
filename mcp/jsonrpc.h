// JSON-RPC 2.0 as the MCP stdio transport carries it: one message per line.
// Reading a line into a request, a notification or a (client's) response, and
// writing responses. Internal to mcp/ (nlohmann types: include from .cpp only).
//
// A message is never copied or printed whole: its params stay inside the parsed
// Document and are read through io::Value, so a deeply nested hostile value
// costs its parse and nothing more (nlohmann's copy and dump recurse).
#pragma once

#include "io/json_reader.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fsg::mcp {

// The error codes of JSON-RPC 2.0 (section 5.1).
enum RpcCode : int {
  kParseError = -32700,
  kInvalidRequest = -32600,
  kMethodNotFound = -32601,
  kInvalidParams = -32602,
  kInternalError = -32603,
};

// A failure answered with a JSON-RPC error response.
class RpcError : public std::runtime_error {
 public:
  RpcError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

struct Message {
  enum class Kind { Request, Notification, Response };
  Kind kind{Kind::Notification};
  std::string method;        // requests and notifications
  nlohmann::json id;         // requests: a string or an integer (MCP forbids null)
  std::optional<io::Value> params;  // an object, when present (refers to `doc`)
};

// A parsed line. `doc` owns what `message.params` refers to (on the heap, so
// the line can move without the Value's references dangling).
struct ParsedLine {
  std::unique_ptr<io::Document> doc;
  Message message;
};

// Parses one line. Throws RpcError: kParseError for text that is not JSON,
// kInvalidRequest for JSON that is not one JSON-RPC 2.0 message (a batch, a
// non-object, no "jsonrpc": "2.0", a bad id or method); its `id` is then the
// message's id when that one was valid (else null).
class MessageError : public RpcError {
 public:
  MessageError(int code, const std::string& message, nlohmann::json id)
      : RpcError(code, message), id_(std::move(id)) {}
  const nlohmann::json& id() const { return id_; }

 private:
  nlohmann::json id_;
};
ParsedLine parse_line(std::string_view line);

nlohmann::json result_response(const nlohmann::json& id, nlohmann::json result);
nlohmann::json error_response(const nlohmann::json& id, int code, const std::string& message);
// One line of output: compact JSON (strings escaped, so no newline inside);
// invalid UTF-8 from the database is replaced, never a failure.
std::string to_line(const nlohmann::json& message);

}  // namespace fsg::mcp
