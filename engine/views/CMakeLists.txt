# fsg_views: where to look next (pure geometry: boxes and directions in, camera poses out).
add_library(fsg_views STATIC view_planner.cpp)
target_link_libraries(fsg_views PUBLIC fsg_engine PRIVATE fsg_warnings)
