# fsg_labels: open-vocabulary label semantics (docs/labels.md).
add_library(fsg_labels STATIC
  label_text.cpp
  label_phrase.cpp
  wordnet.cpp
  wordnet_relatedness.cpp
  wordnet_isa.cpp
  label_embeddings.cpp
  label_similarity.cpp
  label_files.cpp
)
add_library(fsg::labels ALIAS fsg_labels)
target_include_directories(fsg_labels PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/fsg>)
target_link_libraries(fsg_labels PRIVATE fsg_io nlohmann_json::nlohmann_json Threads::Threads fsg_warnings)
