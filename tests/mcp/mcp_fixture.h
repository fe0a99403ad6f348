// A Session over the bundled kitchen (examples/kitchen-graph.json: scene
// demo_kitchen, 38 nodes) and helpers that send one message and parse the answer.
#pragma once

#include "mcp/server.h"
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace fsg::test {

class McpTest : public ::testing::Test {
 public:
  // The text of a tool result's one content block.
  static std::string text_of(const nlohmann::json& result);

 protected:
  void SetUp() override;
  // The response line to `line` ("" when there is none).
  std::string send(const std::string& line);
  // The parsed response to a request (fails the test when there is none).
  nlohmann::json request(const nlohmann::json& message);
  // tools/call NAME ARGUMENTS: the result object.
  nlohmann::json call(const std::string& tool, const nlohmann::json& arguments = nlohmann::json::object());
  TempDir tmp;
  std::string db;
  std::unique_ptr<mcp::Session> session;
  int next_id{1};
};

}  // namespace fsg::test
