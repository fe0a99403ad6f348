# fsg_engine: pure algorithms and the graph model (no I/O).

# The default interactability map ships as data/interactability.json and is
# compiled in, so the engine needs no data files at run time.
file(READ ${PROJECT_SOURCE_DIR}/data/interactability.json FSG_INTERACTABILITY_JSON)
configure_file(default_interactability.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_interactability.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/interactability.json)
# So is the default calibration map (data/calibration.json, scripts/fit-calibration.sh).
file(READ ${PROJECT_SOURCE_DIR}/data/calibration.json FSG_CALIBRATION_JSON)
configure_file(default_calibration.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_calibration.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/calibration.json)

add_library(fsg_engine STATIC
  graph.cpp
  candidate_text.cpp
  pose_check.cpp
  config.cpp
  calibration.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_calibration.cpp
  interactability.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_interactability.cpp
  lifting.cpp
  edge_candidates.cpp
  association.cpp
  visibility.cpp
  existence.cpp
  reconcile.cpp
  fragment_absorption.cpp
  simplex_solver.cpp
  edge_posterior.cpp
  edge_remote_targets.cpp
  node_fusion.cpp
  hierarchy.cpp
  state_codec.cpp
  mapper.cpp
  mapper_reconcile.cpp
  mapper_split.cpp
  mapper_state.cpp
)
add_library(fsg::engine ALIAS fsg_engine)
target_include_directories(fsg_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/fsg>)
target_link_libraries(fsg_engine PUBLIC Eigen3::Eigen PRIVATE fsg_io nlohmann_json::nlohmann_json fsg_warnings)

# Label semantics (WordNet, embeddings) build as their own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/labels/CMakeLists.txt)
  add_subdirectory(labels)
endif()

# The retrieval evaluation (docs/evaluation.md) builds as its own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/eval/CMakeLists.txt)
  add_subdirectory(eval)
endif()

# Where to look next (docs/method.md, "Looking next").
add_subdirectory(views)
