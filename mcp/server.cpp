#include "mcp/server.h"

#include "mcp/jsonrpc.h"
#include "mcp/line_reader.h"
#include "mcp/tool_definitions.h"
#include "mcp/tools.h"

#include <istream>
#include <ostream>

#ifndef FSG_VERSION
#define FSG_VERSION "0.0.0"
#endif

namespace fsg::mcp {
namespace {

using nlohmann::json;

const char* const kVersions[] = {"2025-11-25", "2025-06-18", "2025-03-26", "2024-11-05", nullptr};

std::string negotiate(const std::string& requested) {
  for (const char* const* v = kVersions; *v; ++v)
    if (requested == *v) return requested;
  return kVersions[0];
}

std::string required_text(const std::optional<io::Value>& params, const char* key, const char* method) {
  const json* v = nullptr;
  if (params) {
    const auto it = params->raw().find(key);
    if (it != params->raw().end()) v = &*it;
  }
  if (!v || !v->is_string())
    throw RpcError(kInvalidParams, std::string("Invalid params: ") + method + " needs \"" + key + "\" (a string)");
  return v->get<std::string>();
}

}  // namespace

const char* const* supported_protocol_versions() { return kVersions; }

struct Session::Impl {
  ServerOptions options;
  Tools tools;

  explicit Impl(const ServerOptions& o) : options(o), tools(o.db_path, ToolLimits{o.default_rows, o.max_rows}) {}

  json initialize(const std::optional<io::Value>& params) {
    const std::string version = negotiate(required_text(params, "protocolVersion", "initialize"));
    return {{"protocolVersion", version},
            {"capabilities", {{"tools", {{"listChanged", false}}}}},
            {"serverInfo", {{"name", "fsg"}, {"title", "fsg scene graphs"}, {"version", FSG_VERSION}}},
            {"instructions", server_instructions()}};
  }

  json tools_call(const std::optional<io::Value>& params) {
    const std::string name = required_text(params, "name", "tools/call");
    std::optional<io::Value> arguments;
    if (const auto a = params->get("arguments")) arguments = *a;
    return tools.call(name, arguments);
  }

  json dispatch(const Message& m) {
    if (m.method == "initialize") return initialize(m.params);
    if (m.method == "ping") return json::object();
    if (m.method == "tools/list") return {{"tools", Tools::definitions()}};  // one page: no nextCursor
    if (m.method == "tools/call") return tools_call(m.params);
    throw RpcError(kMethodNotFound, "Method not found: " + to_line(json(m.method)));
  }
};

Session::Session(const ServerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Session::~Session() = default;

std::optional<std::string> Session::handle(std::string_view line) {
  if (line.find_first_not_of(" \t\r") == std::string_view::npos) return std::nullopt;
  json id = nullptr;
  try {
    const ParsedLine parsed = parse_line(line);
    const Message& m = parsed.message;
    if (m.kind != Message::Kind::Request) return std::nullopt;  // notifications/initialized, cancelled, responses
    id = m.id;
    return to_line(result_response(id, impl_->dispatch(m)));
  } catch (const MessageError& e) {
    return to_line(error_response(e.id(), e.code(), e.what()));
  } catch (const RpcError& e) {
    return to_line(error_response(id, e.code(), e.what()));
  } catch (const std::exception& e) {
    return to_line(error_response(id, kInternalError, std::string("Internal error: ") + e.what()));
  }
}

std::string Session::too_long(std::size_t length) const {
  return to_line(error_response(nullptr, kInvalidRequest,
                                "Invalid Request: a message of " + std::to_string(length) +
                                    " bytes is longer than this server reads (" +
                                    std::to_string(impl_->options.max_line_bytes) + " bytes per line)"));
}

int serve(std::istream& in, std::ostream& out, const ServerOptions& options) {
  Session session(options);
  LineReader reader(in, options.max_line_bytes);
  std::string line;
  std::size_t length = 0;
  for (;;) {
    const LineReader::Status status = reader.next(line, length);
    if (status == LineReader::Status::End) return 0;
    std::optional<std::string> response =
        status == LineReader::Status::TooLong ? std::optional<std::string>(session.too_long(length)) : session.handle(line);
    if (!response) continue;
    out << *response << '\n';
    out.flush();
    if (!out) return 1;
  }
}

}  // namespace fsg::mcp
