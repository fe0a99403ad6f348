# The query engine: parse (ANTLR tree -> typed AST) -> bind -> plan -> execute.
# fsg_query_core (static) is what tests, the CLI and the fuzzer link; fsg_query
# (shared, alias fsg::query) is the installable library a planner links: its
# only public header is public/fsg/query.h (Eigen types, no third-party others).
add_library(fsg_query_core STATIC
  ast.cpp
  errors.cpp
  parse.cpp
  label_matcher.cpp
  label_matcher_default.cpp
  scene_data.cpp
  scene_data_load.cpp
  positions.cpp
  position_uncertainty.cpp
  spatial.cpp
  edge_rule.cpp
  binder.cpp
  planner.cpp
  executor.cpp
  approach.cpp
  engine.cpp
  api.cpp
  format.cpp
  text_table.cpp
)
target_include_directories(fsg_query_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/public>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(fsg_query_core PUBLIC fsg_storage Eigen3::Eigen PRIVATE fsg_grammar fsg_labels nlohmann_json::nlohmann_json fsg_warnings)

add_library(fsg_query SHARED api_export.cpp)
add_library(fsg::query ALIAS fsg_query)
target_include_directories(fsg_query PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/public>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(fsg_query PUBLIC Eigen3::Eigen PRIVATE $<LINK_LIBRARY:WHOLE_ARCHIVE,fsg_query_core> fsg_warnings)
set_target_properties(fsg_query PROPERTIES EXPORT_NAME query VERSION ${PROJECT_VERSION} SOVERSION 0
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
# Only <fsg/query.h>'s API leaves the library (tests/embedding checks the list).
target_link_options(fsg_query PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")

include(GNUInstallDirs)
install(TARGETS fsg_query EXPORT fsgQueryTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES public/fsg/query.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fsg)
install(EXPORT fsgQueryTargets NAMESPACE fsg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fsgQuery)
# find_package(fsgQuery 0.1): 0.1.z is compatible with 0.1 (SameMinorVersion while below 1.0).
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fsgQueryConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES fsgQueryConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fsgQueryConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fsgQuery)
# pkg-config --cflags --libs fsg-query; the prefix is found from the .pc file's
# own place, so an install with `cmake --install --prefix P` works anywhere.
file(RELATIVE_PATH FSG_PC_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(fsg-query.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fsg-query.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fsg-query.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The calibration of answer probabilities against ground truth (fsg eval, bench_quality).
add_subdirectory(eval)
