# Reading the seed paper's reference outputs (HHOpenFunGraph): the .npy/.npz
# reader, the front-end run reader, the map importer (docs/interchange.md).
# The fixtures come from tests/hhofg/make_hhofg_fixture.py (Debian's
# /usr/bin/python3 with python3-numpy), written at test time.
fsg_test(test_hhofg
  hhofg/test_npy.cpp
  hhofg/test_hhofg_frontend.cpp
  hhofg/test_hhofg_map.cpp
  hhofg/hhofg_fixture.cpp)
target_link_libraries(test_hhofg PRIVATE fsg_io fsg_ingest PkgConfig::LIBZIP)
