// Similarity of relation texts ("pull to open or close a drawer"). The labels
// library compares noun labels and is not meant for these phrases
// (docs/labels.md), so the evaluation uses this documented measure instead:
// the Dice coefficient of the two texts' word sets (lower case, letters and
// digits; "," and other punctuation separate words).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fsg::eval {

constexpr const char* kRelationSimilarityName = "word-set Dice (engine/eval)";

// 2 |A n B| / (|A| + |B|); 1 for two texts without words.
double relation_similarity(const std::string& a, const std::string& b);

// The evaluation's relation hit: `target` is within the top k of `vocabulary`
// for `text` (tied scores share a rank) or the similarity is > threshold.
bool relation_hit(const std::string& text, const std::string& target, const std::vector<std::string>& vocabulary,
                  std::size_t k, double threshold);

}  // namespace fsg::eval
