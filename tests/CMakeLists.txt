find_package(GTest REQUIRED)
include(GoogleTest)

# The test scripts (docs, planning) need only the standard library: Debian's
# /usr/bin/python3, the interpreter the Python module is built for, unless
# -DPython3_EXECUTABLE=... says otherwise. A pyenv python first on PATH goes
# through a shim: 0.6 s more per start, 8 s more per configure (find_package
# runs it several times), the scratch configure of FuzzAbsenceIsASkippedTest too.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the test scripts")
endif()

# The executables the sanitizer build (scripts/sanitize-build.sh) builds and
# runs, labelled `sanitized`: every suite that feeds untrusted input to a
# reader, the store, the query engine or the CLI, the engine's numeric code
# (where shifts, overflows and float casts hide) and the WordNet file reader.
# Left out for CI time (docs/benchmarks.md, "CI time"): test_ingest (end to
# end, slow and timing-bound under ASan; its readers, engine and store run
# sanitized through test_hardening's ingests of the sanitized fsg) and
# test_sim (the simulator makes its own data).
set(FSG_SANITIZED_TESTS test_graph_model test_store test_spatial test_interchange test_concurrency test_cli
    test_sequence test_query test_hardening test_engine_formulas test_engine_pipeline test_labels test_mcp)
add_custom_target(sanitized_tests)

# One executable per area keeps rebuilds small; all are discovered by ctest.
function(fsg_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fsg_test_support GTest::gtest GTest::gtest_main fsg_warnings)
  if(TARGET fsg_sanitizer_defaults)
    target_link_libraries(${name} PRIVATE fsg_sanitizer_defaults)
  endif()
  set(labels "")
  if(name IN_LIST FSG_SANITIZED_TESTS)
    set(labels sanitized)
    add_dependencies(sanitized_tests ${name})
  endif()
  # ASan and UBSan slow the sanitized suites down about threefold.
  if(FSG_SANITIZE)
    # The test bodies themselves at -O0 (a third less compile time each, and
    # the sanitizers miss nothing there); the code under test stays at the
    # build's -O1.
    target_compile_options(${name} PRIVATE -O0)
    set(timeout 900)
  else()
    set(timeout 300)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT ${timeout} LABELS "${labels}")
endfunction()

add_library(fsg_test_support STATIC test_support.cpp test_support_pg.cpp)
target_include_directories(fsg_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsg_test_support PUBLIC fsg_storage fsg_cli GTest::gtest SQLite::SQLite3 PostgreSQL::PostgreSQL nlohmann_json::nlohmann_json)
target_compile_definitions(fsg_test_support PUBLIC
  FSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FSG_SHARED_DIR="${FSG_SHARED_DIR}"
  FSG_BINARY="$<TARGET_FILE:fsg>"
  FSG_PG_STATE_DIR="${CMAKE_BINARY_DIR}/pg-test-cluster")
if(FSG_SANITIZE)
  target_compile_definitions(fsg_test_support PUBLIC FSG_SANITIZER_EXIT_CODE=${FSG_SANITIZER_EXIT_CODE})
endif()
add_dependencies(fsg_test_support fsg)

# Foundation: model, store, interchange, CLI.
fsg_test(test_graph_model test_graph_model.cpp)
fsg_test(test_store test_store_schema.cpp test_store_crud.cpp test_store_bulk.cpp test_store_label_votes.cpp)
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

# The test executables compile as unity builds too (FSG_UNITY_BUILD): each
# test file includes gtest, nlohmann/json, Eigen and the store's headers, so
# batches of 8 parse them once per batch instead of once per file
# (docs/benchmarks.md, "Build time"). A file whose file-local helpers clash
# with another file's of the same executable (an anonymous `q`, `slurp` or
# `files_in`, a `using` of another `box_node`) compiles on its own:
# FSG_TEST_UNITY_SKIP. Executables added to this folder later are unity
# builds too; a new clash shows up as a redefinition or ambiguity error in a
# Unity/unity_N_cxx.cxx unit, and the file then goes on this list.
set(FSG_TEST_UNITY_SKIP
  hardening/test_read_only_open.cpp hardening/test_ingest_failures.cpp hardening/test_output_files.cpp
  hardening/test_database_paths.cpp hardening/test_sequence_values.cpp hardening/test_scene_refs.cpp
  hhofg/test_hhofg_map.cpp hhofg/test_npy.cpp
  query/test_approach.cpp query/test_result_format.cpp query/test_query_api.cpp
  shell/test_cli_conventions.cpp shell/test_export_pictures.cpp shell/test_show_export.cpp)
if(FSG_UNITY_BUILD)
  get_property(fsg_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${fsg_test_targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      set_target_properties(${t} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
      # gcc takes a gtest fixture in an anonymous namespace of an #included
      # file for one in a header (-Wsubobject-linkage); in the unity unit it
      # is still local to its file.
      target_compile_options(${t} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
    endif()
  endforeach()
  set_source_files_properties(${FSG_TEST_UNITY_SKIP} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

# The test code itself compiles cheaper than the code it tests
# (FSG_CHEAP_TEST_CODE, top-level CMakeLists.txt): -O1 without debug
# information for the files of tests/ (every executable here and the test
# support library) in optimised builds, a third less CPU per unit (a test_sim
# unity unit: 33 s at -O2 -g1, 23 s at -O1 -g0; docs/benchmarks.md). The
# libraries under test keep the build's flags, so what runs is the product's
# code as built. gtest names a failure's file and line from __FILE__/__LINE__,
# not from debug information. The sanitizer build has its own (-O0, above).
if(FSG_CHEAP_TEST_CODE AND NOT FSG_SANITIZE)
  get_property(fsg_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${fsg_test_targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE" OR type STREQUAL "STATIC_LIBRARY")
      # After CMAKE_CXX_FLAGS_<CONFIG>'s -O2 -g and the -g1 of FSG_LINE_TABLES_ONLY: these win.
      set(optimised $<OR:$<CONFIG:RelWithDebInfo>,$<CONFIG:Release>>)
      target_compile_options(${t} PRIVATE $<${optimised}:-O1> $<${optimised}:-g0>)
    endif()
  endforeach()
endif()

# One precompiled header for every test executable (FSG_TEST_PCH, top-level
# CMakeLists.txt): tests/test_pch.h, built once by fsg_test_pch with the test
# executables' flags and reused by each (REUSE_FROM), so a unity unit or a
# file compiled alone no longer parses gtest, nlohmann/json and Eigen itself
# (about 5 s of CPU less per unit; docs/benchmarks.md). ccache caches a
# compile that uses a precompiled header only with the `pch_defines` and
# `time_macros` sloppiness: when ccache is the launcher, these targets' own
# launcher adds them to the configured sloppiness, so builds that do not go
# through scripts/build.sh hit the cache too. Not in the sanitizer build
# (clang; its test bodies at -O0), which stays as it was.
if(FSG_TEST_PCH AND NOT FSG_SANITIZE)
  # An executable (an empty gtest program), not a library: its objects are
  # position-independent executables' (-fPIE), as the test executables' are,
  # which gcc requires of a precompiled header's user.
  add_executable(fsg_test_pch test_pch.cpp)
  target_link_libraries(fsg_test_pch PRIVATE fsg_test_support GTest::gtest GTest::gtest_main fsg_warnings)
  if(FSG_UNITY_BUILD)
    target_compile_options(fsg_test_pch PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  endif()
  if(FSG_CHEAP_TEST_CODE)
    set(optimised $<OR:$<CONFIG:RelWithDebInfo>,$<CONFIG:Release>>)
    target_compile_options(fsg_test_pch PRIVATE $<${optimised}:-O1> $<${optimised}:-g0>)
  endif()
  target_precompile_headers(fsg_test_pch PRIVATE test_pch.h)
  set(pch_launcher "")
  list(GET CMAKE_CXX_COMPILER_LAUNCHER 0 launcher0)
  if(launcher0 MATCHES "(^|/)ccache$")
    execute_process(COMMAND ${launcher0} -k sloppiness OUTPUT_VARIABLE sloppiness
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      set(sloppiness "")
    endif()
    string(REPLACE " " "" sloppiness "${sloppiness}")
    set(pch_launcher ${CMAKE_COMMAND} -E env "CCACHE_SLOPPINESS=${sloppiness},pch_defines,time_macros"
        ${CMAKE_CXX_COMPILER_LAUNCHER})
    set_target_properties(fsg_test_pch PROPERTIES CXX_COMPILER_LAUNCHER "${pch_launcher}")
  endif()
  get_property(fsg_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${fsg_test_targets})
    get_target_property(type ${t} TYPE)
    get_target_property(libs ${t} LINK_LIBRARIES)
    if(type STREQUAL "EXECUTABLE" AND "fsg_test_support" IN_LIST libs AND NOT t STREQUAL "fsg_test_pch")
      target_precompile_headers(${t} REUSE_FROM fsg_test_pch)
      if(pch_launcher)
        set_target_properties(${t} PROPERTIES CXX_COMPILER_LAUNCHER "${pch_launcher}")
      endif()
    endif()
  endforeach()
endif()

# The long tests start first. ctest -j runs the costliest tests first, by the
# times of the last run (Testing/Temporary/CTestCostData.txt); a fresh clone
# has none, so it ran them in registration order, and the Python suites, the
# longest, came last: one core idle while they finished. Their COST, in
# seconds as measured on 2 idle cores (the cost data of main's build,
# 2026-12-18), orders the first run too. Tests discovered from gtest
# executables exist only when ctest runs: their COST is set by a file ctest
# includes after the discovery files.
set(FSG_LONG_TESTS
  Python.query_parity 46
  Python.ingest 37
  IngestRedKitchen.EachHandleIsAnsweredOnceUnderItsOwnDoor 37
  IngestRedKitchen.CupAndMugStandOnTheTableInTheGravityAlignedFrame 32
  IngestRedKitchenRuns.CabinetRunAndTableOnceSplitAreOneNodeEach 11
  EmbeddingOutOfTree 29
  DocTest.README.md 18
  DocTestRunner 17
  AmbiguousSuite.OneCaseLoop 16
  Python.examples 14
  DocTest.docs/cli.md 14
  Python.errors 13
  web_browser 12
  PgQueries.AllScenesGiveTheRowsOfTheSqliteFile 12
  FuzzAbsenceIsASkippedTest 10
  FrontEndRun.OverASevenScenesFolderIngestsLikeItsDetectionsFolder 9
  RemoteEdges.TheRemoteControlOperatesTheTelevision 9
  BundledExample.IngestGivesOneNodePerThingAndAnswersTheDemoQueries 9
  Python.arrays 8
  PgConcurrency.FourIngestsAtOnceGiveTheGraphsOfLoneRuns 8
  HhofgMap.EvalScoresTheImportedMapBesideTheIngestedGraph 8
  QueryLimits.DescendantAndAncestorWalksOnAChainFitInLinearMemory 7
  PgBenchStoreBothBackendsGiveTheSameAnswers 7
  RemoteEdges.ResumeKeepsTheRemoteEvidence 7
  Python.look 7)
set(fsg_discovered_costs "# Generated by tests/CMakeLists.txt (FSG_LONG_TESTS).\n")
list(LENGTH FSG_LONG_TESTS n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET FSG_LONG_TESTS ${i} test_name)
  list(GET FSG_LONG_TESTS ${j} seconds)
  if(TEST ${test_name})
    set_tests_properties(${test_name} PROPERTIES COST ${seconds})
  else()  # discovered at ctest time; ctest ignores a name no executable lists
    string(APPEND fsg_discovered_costs "set_tests_properties(\"${test_name}\" PROPERTIES COST ${seconds})\n")
  endif()
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/long_tests_cost.cmake "${fsg_discovered_costs}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/long_tests_cost.cmake)
