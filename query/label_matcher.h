// How a term's label pattern is compared with node labels. The binder asks a
// LabelMatcher once per (term, distinct label of the scene) and caches the score.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace fsg::ql {

class LabelMatcher {
 public:
  virtual ~LabelMatcher() = default;
  // Score in (0, 1] when `term` matches `label`, 0 when it does not.
  virtual double match(std::string_view term, std::string_view label) const = 0;
  virtual std::string name() const = 0;
};

// The exact form `="cabinet"`: case-insensitive, whitespace-normalised equality
// with the whole label or one of its " / " alternatives. Score 1.
bool exact_label_match(std::string_view term, std::string_view label);

// The project's open-vocabulary matcher (fsg::LabelSimilarity::shared():
// head noun, WordNet synonyms, alternatives). Score = max(similarity, its
// match threshold 0.75) when LabelSimilarity::matches(term, label), else 0.
const LabelMatcher& default_label_matcher();

}  // namespace fsg::ql
