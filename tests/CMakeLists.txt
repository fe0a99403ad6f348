find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area keeps rebuilds small; all are discovered by ctest.
function(fsg_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fsg_test_support GTest::gtest GTest::gtest_main fsg_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_library(fsg_test_support STATIC test_support.cpp)
target_include_directories(fsg_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsg_test_support PUBLIC fsg_storage fsg_cli GTest::gtest SQLite::SQLite3 nlohmann_json::nlohmann_json)
target_compile_definitions(fsg_test_support PUBLIC
  FSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FSG_SHARED_DIR="${FSG_SHARED_DIR}"
  FSG_BINARY="$<TARGET_FILE:fsg>")
add_dependencies(fsg_test_support fsg)

# Foundation: model, store, interchange, CLI.
fsg_test(test_graph_model test_graph_model.cpp)
fsg_test(test_store test_store_schema.cpp test_store_crud.cpp)
fsg_test(test_spatial test_spatial.cpp)
fsg_test(test_interchange test_interchange.cpp test_scenefun3d.cpp)
fsg_test(test_concurrency test_concurrency.cpp)
fsg_test(test_cli test_cli.cpp)

# Each area adds its tests in tests/<area>.cmake (labels, query, sim, engine,
# ingest), so work on different areas never edits the same list.
file(GLOB FSG_TEST_AREAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(area ${FSG_TEST_AREAS})
  include(${area})
endforeach()
