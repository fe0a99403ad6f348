# Sequence readers, writer and validation (ingest/sequence).
fsg_test(test_sequence
  sequence/test_mask_rle.cpp
  sequence/test_sequence_roundtrip.cpp
  sequence/test_sequence_validation.cpp
  sequence/test_seven_scenes.cpp
  sequence/sequence_fixture.cpp)
target_link_libraries(test_sequence PRIVATE fsg_ingest ZLIB::ZLIB)  # ZLIB: the depth PNG test reads the rows back raw
