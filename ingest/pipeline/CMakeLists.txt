# fsg_pipeline: the ingest driver (engine -> store), shared by `fsg ingest`,
# the online C++ API and the benchmarks.
add_library(fsg_pipeline STATIC
  ingest_session.cpp
  ingest_run.cpp
  frame_prefetcher.cpp
)
target_include_directories(fsg_pipeline PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(fsg_pipeline
  PUBLIC fsg_engine fsg_storage fsg_ingest Threads::Threads
  PRIVATE fsg_io nlohmann_json::nlohmann_json fsg_warnings)
# J: the project's label similarity when the labels library is built.
if(TARGET fsg_labels)
  target_link_libraries(fsg_pipeline PRIVATE fsg_labels)
  target_compile_definitions(fsg_pipeline PRIVATE FSG_HAVE_LABELS=1)
endif()
