# fsg_storage: the store (a facade over two backends: the SQLite file, with
# its schema, migrations, R*Tree and k-d tree, and a PostgreSQL server) and
# the graph interchange formats.
add_library(fsg_storage STATIC
  internal/sqlite.cpp
  internal/schema.cpp
  internal/point_codec.cpp
  centroid_index.cpp
  scene_frame.cpp
  store.cpp
  store_backend.cpp
  store_open.cpp
  store_rows.cpp
  store_nodes.cpp
  scene_ref.cpp
  node_counts.cpp
  store_bulk.cpp
  internal/bulk_order.cpp
  internal/bulk_rows.cpp
  store_edges.cpp
  store_geometry.cpp
  store_label_votes.cpp
  store_spatial.cpp
  store_graph.cpp
  store_data_version.cpp
  postgres/pg_connection.cpp
  postgres/pg_schema.cpp
  postgres/pg_open.cpp
  postgres/pg_rows.cpp
  postgres/pg_nodes.cpp
  postgres/pg_records.cpp
  postgres/pg_label_votes.cpp
  postgres/pg_spatial.cpp
  postgres/pg_spatial_index.cpp
  interchange/graph_json.cpp
  interchange/exporters.cpp
  interchange/dot_export.cpp
  interchange/scenefun3d.cpp
  interchange/hhofg_map.cpp
)
add_library(fsg::storage ALIAS fsg_storage)
target_link_libraries(fsg_storage
  PUBLIC fsg_engine
  PRIVATE fsg_io SQLite::SQLite3 PostgreSQL::PostgreSQL nanoflann::nanoflann nlohmann_json::nlohmann_json fsg_warnings)
