# Ingest driver: CLI, online API, resume (also after SIGKILL).
fsg_test(test_ingest ingest/test_ingest.cpp ingest/test_frame_prefetcher.cpp ingest/test_redkitchen.cpp ingest/test_redkitchen_runs.cpp ingest/test_bundled_example.cpp ingest/test_remote_edges.cpp ingest/test_clean_sim.cpp ingest/test_calibrated_ingest.cpp ingest/box_sequence.cpp ingest/stopped_ingest.cpp engine/box_scene.cpp)
target_link_libraries(test_ingest PRIVATE fsg_pipeline)
