# fsg_storage: the SQLite store (schema, migrations, R*Tree, k-d tree) and the
# graph interchange formats.
add_library(fsg_storage STATIC
  internal/sqlite.cpp
  internal/schema.cpp
  internal/point_codec.cpp
  internal/centroid_index.cpp
  store_open.cpp
  store_rows.cpp
  store_nodes.cpp
  store_edges.cpp
  store_geometry.cpp
  store_spatial.cpp
  store_graph.cpp
  interchange/graph_json.cpp
  interchange/exporters.cpp
  interchange/scenefun3d.cpp
)
add_library(fsg::storage ALIAS fsg_storage)
target_link_libraries(fsg_storage
  PUBLIC fsg_engine
  PRIVATE fsg_io SQLite::SQLite3 nanoflann::nanoflann nlohmann_json::nlohmann_json fsg_warnings)
