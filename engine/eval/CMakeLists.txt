# fsg_eval: the paper's retrieval evaluation (pure: two graphs in, recalls out).
add_library(fsg_eval STATIC
  hungarian.cpp
  relation_similarity.cpp
  evaluation.cpp
  calibration.cpp
)
target_link_libraries(fsg_eval PUBLIC fsg_engine PRIVATE fsg_labels fsg_warnings)
