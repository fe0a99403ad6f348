# Benchmarks: each prints ratios against a baseline run in the same process.
# Each area adds its own in bench/<area>.cmake.
function(fsg_bench name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE fsg_warnings)
endfunction()

file(GLOB FSG_BENCH_AREAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(area ${FSG_BENCH_AREAS})
  include(${area})
endforeach()

# The benchmarks no test runs are not in the default build (`all`), which is
# what `scripts/test.sh` builds before its tests: bench_ingest, bench_labels,
# bench_query and bench_python_query are 38 s of CPU of its cold build
# (docs/benchmarks.md). `scripts/build.sh` with no target and `--full` build
# them (the `benchmarks` target: every benchmark); one alone on demand:
# `scripts/build.sh bench_query`. A benchmark a test runs stays in `all`.
set(FSG_UNTESTED_BENCHES bench_ingest bench_labels bench_query bench_python_query)
add_custom_target(benchmarks)
get_property(fsg_bench_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(t ${fsg_bench_targets})
  get_target_property(type ${t} TYPE)
  if(type STREQUAL "EXECUTABLE")
    add_dependencies(benchmarks ${t})
    if(t IN_LIST FSG_UNTESTED_BENCHES)
      set_target_properties(${t} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
  endif()
endforeach()
