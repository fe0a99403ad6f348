# Input helpers every reader shares: whole-file reading and the one JSON
# reading layer (errors name the file and the JSON path). Below engine/,
# storage/ and ingest/; engine/ uses only the parsing half (no I/O there).
add_library(fsg_io STATIC
  json_reader.cpp
  file.cpp
  npy.cpp
  printable.cpp
)
target_include_directories(fsg_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(fsg_io PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE PkgConfig::LIBZIP fsg_warnings)
