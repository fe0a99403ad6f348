# Issue 12 (hardening): malformed input, read-only opening, failed ingests,
# sequence-folder escapes, query ceilings, the JSON reading layer; issue 20:
# unrepresentable values, scene references, messages.
fsg_test(test_hardening
  hardening/test_json_reader.cpp
  hardening/test_import_refusals.cpp
  hardening/test_read_only_open.cpp
  hardening/test_sequence_escapes.cpp
  hardening/test_ingest_failures.cpp
  hardening/test_query_limits.cpp
  hardening/test_output_files.cpp
  hardening/test_database_paths.cpp
  hardening/test_sequence_values.cpp
  hardening/test_scene_refs.cpp
  sequence/sequence_fixture.cpp
  ingest/box_sequence.cpp
  engine/box_scene.cpp)
target_link_libraries(test_hardening PRIVATE fsg_ingest fsg_io fsg_query_core)
