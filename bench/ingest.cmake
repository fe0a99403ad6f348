# Ingest throughput (needs the pipeline, i.e. the sequence readers).
if(TARGET fsg_pipeline)
  fsg_bench(bench_ingest ingest/bench_ingest.cpp ${PROJECT_SOURCE_DIR}/tests/engine/box_scene.cpp)
  target_link_libraries(bench_ingest PRIVATE fsg_pipeline)
endif()
