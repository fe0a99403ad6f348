#include "mcp/jsonrpc.h"

namespace fsg::mcp {
namespace {

using nlohmann::json;

// io's messages start with the Document's source; here that is "message".
constexpr const char* kSource = "message";

std::string without_source(const std::string& what) {
  const std::string prefix = std::string(kSource) + ": ";
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

// MCP messages nest a few levels; deeper is refused before the parser spends
// time on it (a line of a million '[' is valid up to its end).
constexpr std::size_t kMaxDepth = 64;

bool nested_deeper_than(std::string_view s, std::size_t max) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max) return true;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return false;
}

// Error messages quote what they refuse; a long key or method name is cut.
constexpr std::size_t kMaxMessage = 1024;

}  // namespace

ParsedLine parse_line(std::string_view line) {
  ParsedLine out;
  if (nested_deeper_than(line, kMaxDepth))
    throw MessageError(kInvalidRequest,
                       "Invalid Request: the message nests deeper than " + std::to_string(kMaxDepth) + " levels", nullptr);
  try {
    out.doc = std::make_unique<io::Document>(io::Document::parse(line, kSource));
  } catch (const io::InputError& e) {
    throw MessageError(kParseError, "Parse error: " + without_source(e.what()), nullptr);
  }
  const io::Value root = out.doc->root();
  if (root.is_array())
    throw MessageError(kInvalidRequest, "Invalid Request: batches are not supported; send one message per line",
                       nullptr);
  if (!root.is_object()) throw MessageError(kInvalidRequest, "Invalid Request: a message is a JSON object", nullptr);
  const json& raw = root.raw();

  // The id first, so that the other refusals can name the request they answer.
  json id = nullptr;
  const bool has_id = raw.contains("id");
  if (has_id) {
    const json& i = raw["id"];
    if (!i.is_string() && !i.is_number_integer())
      throw MessageError(kInvalidRequest, "Invalid Request: \"id\" must be a string or an integer", nullptr);
    id = i;
  }
  const auto jsonrpc = raw.find("jsonrpc");
  if (jsonrpc == raw.end() || *jsonrpc != "2.0")
    throw MessageError(kInvalidRequest, "Invalid Request: \"jsonrpc\" must be \"2.0\"", id);

  Message& m = out.message;
  const auto method = raw.find("method");
  if (method == raw.end()) {
    // A response to a request of ours (the server sends none), or nothing valid.
    if (has_id && (raw.contains("result") || raw.contains("error"))) {
      m.kind = Message::Kind::Response;
      m.id = id;
      return out;
    }
    throw MessageError(kInvalidRequest, "Invalid Request: missing \"method\"", id);
  }
  if (!method->is_string()) throw MessageError(kInvalidRequest, "Invalid Request: \"method\" must be a string", id);
  m.method = method->get<std::string>();
  m.kind = has_id ? Message::Kind::Request : Message::Kind::Notification;
  m.id = id;
  if (const auto p = raw.find("params"); p != raw.end() && !p->is_null()) {
    if (!p->is_object()) {
      if (!has_id) return out;  // a notification is never answered, not even with an error
      throw MessageError(kInvalidParams, "Invalid params: \"params\" must be an object", id);
    }
    m.params = root.at("params");
  }
  return out;
}

json result_response(const json& id, json result) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}};
}

json error_response(const json& id, int code, const std::string& message) {
  const std::string text = message.size() <= kMaxMessage ? message : message.substr(0, kMaxMessage) + "...";
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", text}}}};
}

std::string to_line(const json& message) { return message.dump(-1, ' ', false, json::error_handler_t::replace); }

}  // namespace fsg::mcp
