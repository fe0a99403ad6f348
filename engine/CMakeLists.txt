# fsg_engine: pure algorithms and the graph model (no I/O).
add_library(fsg_engine STATIC
  graph.cpp
)
add_library(fsg::engine ALIAS fsg_engine)
target_include_directories(fsg_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/fsg>)
target_link_libraries(fsg_engine PUBLIC Eigen3::Eigen PRIVATE fsg_warnings)

# Label semantics (WordNet, embeddings) build as their own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/labels/CMakeLists.txt)
  add_subdirectory(labels)
endif()

# The retrieval evaluation (docs/evaluation.md) builds as its own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/eval/CMakeLists.txt)
  add_subdirectory(eval)
endif()
