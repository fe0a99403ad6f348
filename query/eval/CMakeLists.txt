# fsg_answer_eval: the calibration of answer probabilities (docs/evaluation.md,
# "Answer probabilities"): queries formed from a ground-truth graph run through
# the query library, their rows scored by the evaluation's node matching.
add_library(fsg_answer_eval STATIC answer_samples.cpp)
target_link_libraries(fsg_answer_eval PUBLIC fsg_query_core fsg_eval PRIVATE fsg_warnings)
