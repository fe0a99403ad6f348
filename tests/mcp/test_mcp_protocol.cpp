// The JSON-RPC 2.0 and MCP lifecycle side of `fsg mcp`: initialize and version
// negotiation, ping, tools/list, notifications, and every refusal of a
// malformed message, compared as exact response lines.
#include "mcp/line_reader.h"
#include "tests/mcp/mcp_fixture.h"

#include <sstream>

using fsg::test::McpTest;
using nlohmann::json;

namespace {

json initialize(const std::string& version) {
  return {{"jsonrpc", "2.0"},
          {"id", 1},
          {"method", "initialize"},
          {"params", {{"protocolVersion", version}, {"capabilities", json::object()},
                      {"clientInfo", {{"name", "test"}, {"version", "1"}}}}}};
}

}  // namespace

TEST_F(McpTest, InitializeAgreesOnTheClientsVersionOrOffersTheNewest) {
  const json r = request(initialize("2025-06-18"));
  EXPECT_EQ(r["jsonrpc"], "2.0");
  EXPECT_EQ(r["id"], 1);
  EXPECT_EQ(r["result"]["protocolVersion"], "2025-06-18");
  EXPECT_EQ(r["result"]["capabilities"], json({{"tools", {{"listChanged", false}}}}));
  EXPECT_EQ(r["result"]["serverInfo"], json({{"name", "fsg"}, {"title", "fsg scene graphs"}, {"version", "0.1.0"}}));
  EXPECT_NE(r["result"]["instructions"].get<std::string>().find("describe_scene"), std::string::npos);
  EXPECT_EQ(request(initialize("2024-11-05"))["result"]["protocolVersion"], "2024-11-05");
  // A version this server does not speak: it offers its newest, the client decides.
  EXPECT_EQ(request(initialize("1999-01-01"))["result"]["protocolVersion"], "2025-11-25");
  EXPECT_EQ(fsg::mcp::supported_protocol_versions()[0], std::string("2025-11-25"));
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":2,"method":"initialize","params":{}})"),
            R"j({"error":{"code":-32602,"message":"Invalid params: initialize needs \"protocolVersion\" (a string)"},"id":2,"jsonrpc":"2.0"})j");
}

TEST_F(McpTest, PingAndNotifications) {
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":"p-1","method":"ping"})"), R"({"id":"p-1","jsonrpc":"2.0","result":{}})");
  // Notifications (known or not), a client's responses and blank lines get no answer.
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","method":"notifications/initialized"})"), "");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","method":"notifications/cancelled","params":{"requestId":3}})"), "");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","method":"no/such","params":[1]})"), "");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":9,"result":{}})"), "");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":9,"error":{"code":1,"message":"x"}})"), "");
  EXPECT_EQ(send("   \r"), "");
  EXPECT_EQ(send(""), "");
}

TEST_F(McpTest, ToolsListNamesEveryToolWithItsSchema) {
  const json r = request({{"jsonrpc", "2.0"}, {"id", 3}, {"method", "tools/list"}});
  const json& tools = r["result"]["tools"];
  ASSERT_EQ(tools.size(), 5u);
  std::vector<std::string> names;
  for (const json& t : tools) {
    names.push_back(t["name"]);
    EXPECT_EQ(t["inputSchema"]["type"], "object") << t["name"];
    EXPECT_EQ(t["inputSchema"]["additionalProperties"], false) << t["name"];
    EXPECT_EQ(t["annotations"], json({{"readOnlyHint", true}, {"openWorldHint", false}})) << t["name"];
    EXPECT_FALSE(t["description"].get<std::string>().empty());
  }
  EXPECT_EQ(names, (std::vector<std::string>{"list_scenes", "describe_scene", "query", "explain", "show_node"}));
  EXPECT_EQ(tools[2]["inputSchema"]["required"], json({"query"}));
  EXPECT_EQ(tools[2]["inputSchema"]["properties"]["limit"]["maximum"], 1000);
  EXPECT_EQ(tools[2]["inputSchema"]["properties"]["limit"]["default"], 20);
  EXPECT_EQ(tools[4]["inputSchema"]["required"], json({"node"}));
  EXPECT_FALSE(r["result"].contains("nextCursor"));
}

TEST_F(McpTest, MalformedMessagesGetJsonRpcErrors) {
  EXPECT_EQ(send("{"), R"({"error":{"code":-32700,"message":"Parse error: not valid JSON: line 1, column 2: syntax error while parsing object key - unexpected end of input; expected string literal"},"id":null,"jsonrpc":"2.0"})");
  EXPECT_EQ(send("{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"ping\",\"x\":\"\xff\"}").substr(0, 64),
            R"({"error":{"code":-32700,"message":"Parse error: not valid JSON: )");
  EXPECT_EQ(send("[]"), R"({"error":{"code":-32600,"message":"Invalid Request: batches are not supported; send one message per line"},"id":null,"jsonrpc":"2.0"})");
  EXPECT_EQ(send(R"([{"jsonrpc":"2.0","id":1,"method":"ping"}])"), send("[]"));
  EXPECT_EQ(send("42"), R"({"error":{"code":-32600,"message":"Invalid Request: a message is a JSON object"},"id":null,"jsonrpc":"2.0"})");
  // The id is echoed whenever it is valid, so the client knows which request failed.
  EXPECT_EQ(send(R"({"jsonrpc":"1.0","id":3,"method":"ping"})"), R"({"error":{"code":-32600,"message":"Invalid Request: \"jsonrpc\" must be \"2.0\""},"id":3,"jsonrpc":"2.0"})");
  EXPECT_EQ(send(R"({"id":3,"method":"ping"})"), send(R"({"jsonrpc":"1.0","id":3,"method":"ping"})"));
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":null,"method":"ping"})"), R"({"error":{"code":-32600,"message":"Invalid Request: \"id\" must be a string or an integer"},"id":null,"jsonrpc":"2.0"})");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":1.5,"method":"ping"})"), send(R"({"jsonrpc":"2.0","id":null,"method":"ping"})"));
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":{"a":1},"method":"ping"})"), send(R"({"jsonrpc":"2.0","id":null,"method":"ping"})"));
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":4})"), R"({"error":{"code":-32600,"message":"Invalid Request: missing \"method\""},"id":4,"jsonrpc":"2.0"})");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":4,"method":7})"), R"({"error":{"code":-32600,"message":"Invalid Request: \"method\" must be a string"},"id":4,"jsonrpc":"2.0"})");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":5,"method":"resources/list"})"), R"({"error":{"code":-32601,"message":"Method not found: \"resources/list\""},"id":5,"jsonrpc":"2.0"})");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":6,"method":"ping","params":[1]})"), R"({"error":{"code":-32602,"message":"Invalid params: \"params\" must be an object"},"id":6,"jsonrpc":"2.0"})");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":7,"method":"tools/call","params":{}})"), R"j({"error":{"code":-32602,"message":"Invalid params: tools/call needs \"name\" (a string)"},"id":7,"jsonrpc":"2.0"})j");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":8,"method":"tools/call","params":{"name":"qurey"}})"), R"({"error":{"code":-32602,"message":"Unknown tool: \"qurey\" (did you mean \"query\"?); tools: list_scenes, describe_scene, query, explain, show_node"},"id":8,"jsonrpc":"2.0"})");
}

TEST_F(McpTest, HostileMessagesAreRefusedCheaply) {
  // A million '[' is refused by its depth before any parse; a deep value inside params too.
  EXPECT_EQ(send(std::string(1000000, '[')), R"({"error":{"code":-32600,"message":"Invalid Request: the message nests deeper than 64 levels"},"id":null,"jsonrpc":"2.0"})");
  // 64 levels are fine (the message, params and 62 arrays), 65 are not; brackets inside strings do not count.
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":1,"method":"ping","params":{"x":)" + std::string(62, '[') + std::string(62, ']') + "}}"),
            R"({"id":1,"jsonrpc":"2.0","result":{}})");
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":1,"method":"ping","params":{"x":)" + std::string(63, '[') + std::string(63, ']') + "}}"),
            send(std::string(1000000, '[')));
  EXPECT_EQ(send(R"({"jsonrpc":"2.0","id":1,"method":"ping","params":{"x":")" + std::string(100, '[') + "\"}}"),
            R"({"id":1,"jsonrpc":"2.0","result":{}})");
  // Quoting a long method name is cut to 1024 bytes.
  const std::string long_method = send(R"({"jsonrpc":"2.0","id":2,"method":")" + std::string(5000, 'm') + "\"}");
  EXPECT_EQ(json::parse(long_method)["error"]["message"].get<std::string>().size(), 1027u);
  EXPECT_EQ(json::parse(long_method)["error"]["code"], -32601);
}

TEST_F(McpTest, LongLinesAreSkippedUnstoredAndTheSessionGoesOn) {
  std::istringstream in(std::string(5000, 'x') + "\n" + R"({"jsonrpc":"2.0","id":1,"method":"ping"})" + "\r\n" +
                        R"({"jsonrpc":"2.0","id":2,"method":"ping"})");  // the last line has no "\n"
  std::ostringstream out;
  fsg::mcp::ServerOptions o;
  o.db_path = db;
  o.max_line_bytes = 1000;
  EXPECT_EQ(fsg::mcp::serve(in, out, o), 0);  // the input's end ends the session cleanly
  EXPECT_EQ(out.str(),
            R"j({"error":{"code":-32600,"message":"Invalid Request: a message of 5000 bytes is longer than this server reads (1000 bytes per line)"},"id":null,"jsonrpc":"2.0"})j"
            "\n"
            R"({"id":1,"jsonrpc":"2.0","result":{}})"
            "\n"
            R"({"id":2,"jsonrpc":"2.0","result":{}})"
            "\n");
}

TEST(McpLineReader, BoundsEveryLine) {
  std::istringstream in("abc\n" + std::string(11, 'y') + "\n\nlast");
  fsg::mcp::LineReader r(in, 10);
  std::string line;
  std::size_t n = 0;
  EXPECT_EQ(r.next(line, n), fsg::mcp::LineReader::Status::Line);
  EXPECT_EQ(line, "abc");
  EXPECT_EQ(r.next(line, n), fsg::mcp::LineReader::Status::TooLong);
  EXPECT_EQ(n, 11u);
  EXPECT_EQ(line, "");
  EXPECT_EQ(r.next(line, n), fsg::mcp::LineReader::Status::Line);
  EXPECT_EQ(line, "");
  EXPECT_EQ(r.next(line, n), fsg::mcp::LineReader::Status::Line);
  EXPECT_EQ(line, "last");
  EXPECT_EQ(r.next(line, n), fsg::mcp::LineReader::Status::End);
  // Exactly the bound is still a line.
  std::istringstream exact(std::string(10, 'z') + "\n");
  fsg::mcp::LineReader e(exact, 10);
  EXPECT_EQ(e.next(line, n), fsg::mcp::LineReader::Status::Line);
  EXPECT_EQ(line, std::string(10, 'z'));
}

TEST(McpSession, AMissingDatabaseIsRefusedAtTheStart) {
  fsg::test::TempDir tmp;
  fsg::mcp::ServerOptions o;
  o.db_path = tmp.path("none.fsg");
  try {
    fsg::mcp::Session s(o);
    ADD_FAILURE() << "a session over a missing database";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("none.fsg"), std::string::npos) << e.what();
  }
}
