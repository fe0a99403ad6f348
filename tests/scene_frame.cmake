# The gravity-aligned scene frame: rotation rule, graph transforms, migration,
# JSON world frame; ingest and queries on a tilted copy of a scene.
fsg_test(test_scene_frame test_scene_frame.cpp)
