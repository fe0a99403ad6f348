# The gravity-aligned scene frame: rotation rule, graph transforms, migration,
# JSON world frame; a hand-made scene ingested from a z-up and a tilted world.
fsg_test(test_scene_frame test_scene_frame.cpp test_tilted_scene.cpp engine/box_scene.cpp)
target_link_libraries(test_scene_frame PRIVATE fsg_pipeline fsg_query_core)
