# fsg_planning: answers a robot acts on, beyond the rows: which nodes of an
# answer are undecided and where to look to decide them (docs/planning.md).
add_library(fsg_planning STATIC look.cpp look_camera.cpp look_json.cpp)
target_link_libraries(fsg_planning PUBLIC fsg_query_core fsg_views nlohmann_json::nlohmann_json
  PRIVATE fsg_storage fsg_warnings)
