# fsg_sim: the procedural scene simulator, the detector simulator and the
# projection of 3D annotations into real sequences (docs/simulator.md).
add_library(fsg_sim STATIC
  vocabulary.cpp
  sim_scene.cpp
  scene_parts.cpp
  scene_kitchen.cpp
  scene_bedroom.cpp
  scene_tabletop.cpp
  scenes.cpp
  scene_from_graph.cpp
  raycast.cpp
  trajectory.cpp
  depth_noise.cpp
  detector_settings.cpp
  detector_sim.cpp
  synth.cpp
  annotations.cpp
  project.cpp
)
target_link_libraries(fsg_sim
  PUBLIC fsg_ingest fsg_engine
  PRIVATE fsg_io fsg_storage nlohmann_json::nlohmann_json Threads::Threads fsg_warnings)
