#include "tests/mcp/mcp_fixture.h"

namespace fsg::test {

void McpTest::SetUp() {
  db = import_kitchen(tmp);
  mcp::ServerOptions o;
  o.db_path = db;
  session = std::make_unique<mcp::Session>(o);
}

std::string McpTest::send(const std::string& line) {
  const auto r = session->handle(line);
  return r ? *r : "";
}

nlohmann::json McpTest::request(const nlohmann::json& message) {
  const std::string out = send(message.dump());
  EXPECT_FALSE(out.empty()) << "no response to " << message.dump();
  EXPECT_EQ(out.find('\n'), std::string::npos) << "a response is one line";
  return out.empty() ? nlohmann::json() : nlohmann::json::parse(out);
}

nlohmann::json McpTest::call(const std::string& tool, const nlohmann::json& arguments) {
  const int id = next_id++;
  const nlohmann::json r = request({{"jsonrpc", "2.0"},
                                    {"id", id},
                                    {"method", "tools/call"},
                                    {"params", {{"name", tool}, {"arguments", arguments}}}});
  EXPECT_EQ(r["id"], id);
  EXPECT_TRUE(r.contains("result")) << r.dump();
  return r["result"];
}

std::string McpTest::text_of(const nlohmann::json& result) {
  EXPECT_EQ(result["content"].size(), 1u) << result.dump();
  EXPECT_EQ(result["content"][0]["type"], "text");
  return result["content"][0]["text"].get<std::string>();
}

}  // namespace fsg::test
