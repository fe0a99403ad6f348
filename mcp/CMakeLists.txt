# fsg_mcp: the `fsg mcp` server (Model Context Protocol over stdio, docs/mcp.md)
# over the store and the query library's public API. Its one header for the CLI
# is mcp/server.h (no third-party types); JSON stays inside (nlohmann via io/).
add_library(fsg_mcp STATIC
  server.cpp
  jsonrpc.cpp
  line_reader.cpp
  fd_input.cpp
  tools.cpp
  tool_definitions.cpp
  arguments.cpp
  answer_json.cpp
  scene_vocabulary.cpp
)
target_include_directories(fsg_mcp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_definitions(fsg_mcp PRIVATE FSG_VERSION="${PROJECT_VERSION}")
target_link_libraries(fsg_mcp
  PUBLIC fsg_storage fsg_query_core
  PRIVATE fsg_io nlohmann_json::nlohmann_json fsg_warnings)
