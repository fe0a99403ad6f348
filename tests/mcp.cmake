# `fsg mcp` (mcp/): the session driven in process (every JSON-RPC and tool
# answer exactly), and a scripted client over the real process's stdio.
fsg_test(test_mcp mcp/mcp_fixture.cpp mcp/test_mcp_protocol.cpp mcp/test_mcp_tools.cpp mcp/test_mcp_stdio.cpp)
target_link_libraries(test_mcp PRIVATE fsg_mcp)
