# Label semantics (engine/labels): text rules, WordNet parsing, the measure,
# query matching, vocabulary top-k, embeddings, fallback, `fsg label`.
fsg_test(test_labels
  labels/label_test_support.cpp
  labels/test_label_text.cpp
  labels/test_wordnet.cpp
  labels/test_label_pairs.cpp
  labels/test_label_matching.cpp
  labels/test_label_vocabulary.cpp
  labels/test_label_embeddings.cpp
  labels/test_label_fallback.cpp
  labels/test_label_cli.cpp)
target_link_libraries(test_labels PRIVATE fsg_labels)
