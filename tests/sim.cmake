# The simulator: renderer, scenes and ground truth, detector simulator, projection.
fsg_test(test_sim
  sim/test_raycast.cpp
  sim/test_scenes.cpp
  sim/test_detector_sim.cpp
  sim/test_front_end_modes.cpp
  sim/test_scene_from_graph.cpp
  sim/test_synth_cli.cpp
  sim/test_project.cpp
  sim/test_evaluation.cpp
  sim/test_calibration.cpp
  sim/test_synth_view.cpp)
target_link_libraries(test_sim PRIVATE fsg_sim fsg_ingest fsg_eval fsg_labels)
