// A scripted client over the real `fsg mcp` process: messages on stdin, one
// response line each on stdout, nothing else there, exit 0 when stdin ends.
// Every child has a time limit (run_fsg).
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <sstream>

using fsg::test::quoted;
using fsg::test::run_fsg;
using nlohmann::json;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST(McpStdio, AScriptedSession) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const std::string script =
      R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{"protocolVersion":"2025-06-18","capabilities":{},"clientInfo":{"name":"script","version":"1"}}})"
      "\n"
      R"({"jsonrpc":"2.0","method":"notifications/initialized"})"
      "\n"
      R"({"jsonrpc":"2.0","id":2,"method":"tools/list"})"
      "\n"
      R"({"jsonrpc":"2.0","id":3,"method":"tools/call","params":{"name":"query","arguments":{"query":"count knob <- \"control panel\""}}})"
      "\n"
      "this is not json\n"
      R"({"jsonrpc":"2.0","id":4,"method":"tools/call","params":{"name":"query","arguments":{"query":"knob <-"}}})"
      "\r\n"
      R"({"jsonrpc":"2.0","id":5,"method":"ping"})";  // the last line without "\n"
  const auto r = run_fsg("mcp " + quoted(db), script, 60);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> out = lines_of(r.out);
  ASSERT_EQ(out.size(), 6u) << r.out;
  EXPECT_EQ(json::parse(out[0])["result"]["protocolVersion"], "2025-06-18");
  EXPECT_EQ(json::parse(out[1])["result"]["tools"].size(), 5u);
  EXPECT_EQ(json::parse(out[2])["result"]["structuredContent"]["count"], 5);
  EXPECT_EQ(out[3], R"({"error":{"code":-32700,"message":"Parse error: not valid JSON: line 1, column 2: syntax error while parsing value - invalid literal; last read: 'th'"},"id":null,"jsonrpc":"2.0"})");
  EXPECT_EQ(out[4], R"({"id":4,"jsonrpc":"2.0","result":{"content":[{"text":"line 1, column 8: unexpected end of query (expected a term)\n  knob <-\n         ^","type":"text"}],"isError":true}})");
  EXPECT_EQ(out[5], R"({"id":5,"jsonrpc":"2.0","result":{}})");
}

TEST(McpStdio, AHugeLineIsRefusedWithBoundedMemory) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  // 128 MiB on one line, under an address-space limit that fsg (about 230 MB
  // of its own: libraries, WordNet) plus the line would exceed: the server
  // skips the line unstored and answers the next message.
  const std::string huge = R"({"jsonrpc":"2.0","id":1,"method":"ping","params":{"x":")" + std::string(128u << 20, 'a') + "\"}}\n";
  const std::string prefix =
#if defined(FSG_SANITIZER_EXIT_CODE)
      "";  // ASan reserves terabytes of address space: no ulimit -v there
#else
      "ulimit -v 320000; ";  // KiB
#endif
  const auto r = fsg::test::run_fsg_as(prefix, "mcp " + quoted(db), huge + R"({"jsonrpc":"2.0","id":2,"method":"ping"})" "\n", 60);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            R"j({"error":{"code":-32600,"message":"Invalid Request: a message of 134217786 bytes is longer than this server reads (1048576 bytes per line)"},"id":null,"jsonrpc":"2.0"})j"
            "\n"
            R"({"id":2,"jsonrpc":"2.0","result":{}})"
            "\n");
}

TEST(McpStdio, EndOfInputEndsTheServerCleanly) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_fsg("mcp " + quoted(db), "", 60);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
}

TEST(McpStdio, AResponseThatCannotBeWrittenEndsTheServerWithExitOne) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = fsg::test::run_shell("\"$FSG\" mcp " + quoted(db) + " > /dev/full",
                                      R"({"jsonrpc":"2.0","id":1,"method":"ping"})" "\n", 60);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg mcp: cannot write standard output: No space left on device\n");
}

TEST(McpStdio, ABadDatabaseFailsAtTheStart) {
  fsg::test::TempDir tmp;
  auto r = run_fsg("mcp " + quoted(tmp.path("none.fsg")), "", 60);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("fsg mcp: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("none.fsg"), std::string::npos) << r.err;
  fsg::test::write_text(tmp.path("junk.fsg"), "not a database");
  r = run_fsg("mcp " + quoted(tmp.path("junk.fsg")), "", 60);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("fsg mcp: ", 0), 0u) << r.err;
  r = run_fsg("mcp", "", 60);
  EXPECT_EQ(r.exit_code, 2);  // usage
}
