# Engine: pure algorithms, each formula pinned with hand-computed numbers.
fsg_test(test_engine_formulas
  engine/test_config.cpp
  engine/test_calibration_map.cpp
  engine/test_lifting.cpp
  engine/test_edge_candidates.cpp
  engine/test_association.cpp
  engine/test_simplex.cpp
  engine/test_edge_posterior.cpp
  engine/test_reconcile.cpp
)
target_link_libraries(test_engine_formulas PRIVATE fsg_engine)

fsg_test(test_engine_pipeline
  engine/test_fusion_hierarchy.cpp
  engine/test_mapper.cpp
  engine/box_scene.cpp
)
target_link_libraries(test_engine_pipeline PRIVATE fsg_engine)

# Where to look next (engine/views): geometry built in the test.
fsg_test(test_views engine/test_view_planner.cpp)
target_link_libraries(test_views PRIVATE fsg_views)
