// How a term's label pattern is compared with node labels. The binder asks a
// LabelMatcher once per (term, distinct label of the scene) and caches the score.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fsg::ql {

// How a node label answers a term.
struct TermMatch {
  double score{0.0};  // in (0, 1] when the label matches, 0 when it does not
  // Term modifiers the label lacks ("oven" for "oven door" vs "door"): the
  // label matches only on a node with an ancestor that matches each of them.
  std::vector<std::string> chain_modifiers;
};

class LabelMatcher {
 public:
  virtual ~LabelMatcher() = default;
  virtual TermMatch match(std::string_view term, std::string_view label) const = 0;
  virtual std::string name() const = 0;
};

// The exact form `="cabinet"`: case-insensitive, whitespace-normalised equality
// with the whole label or one of its " / " alternatives. Score 1.
bool exact_label_match(std::string_view term, std::string_view label);

// The project's open-vocabulary matcher, directional (fsg::LabelSimilarity::
// shared().match(): the label names the term's head concept or a narrower one,
// with the term's modifiers, or lacks some of them for the graph to supply).
// Score = max(similarity, its match threshold 0.75), 1 when identical.
const LabelMatcher& default_label_matcher();

}  // namespace fsg::ql
