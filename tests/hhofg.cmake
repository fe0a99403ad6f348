# Reading the seed paper's reference outputs (HHOpenFunGraph): the .npy/.npz
# reader, the front-end run reader, the map importer (docs/interchange.md).
fsg_test(test_hhofg
  hhofg/test_npy.cpp)
target_link_libraries(test_hhofg PRIVATE fsg_io PkgConfig::LIBZIP)
