# Query language: grammar hash, parser/errors, positions, engine, golden files, CLI.
fsg_test(test_query
  query/golden_runner.cpp
  query/test_grammar_hash.cpp
  query/test_positions.cpp
  query/test_query_api.cpp
  query/test_query_cli.cpp
)
target_link_libraries(test_query PRIVATE fsg_query_core)
