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
