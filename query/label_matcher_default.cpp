// The default matcher: fsg::LabelSimilarity (kept apart from label_matcher.cpp
// so the fuzzer can link the binder without WordNet).
#include "query/label_matcher.h"

#include "engine/labels/label_similarity.h"

#include <algorithm>

namespace fsg::ql {
namespace {

// The project's label similarity behind the LabelMatcher interface.
class SimilarityMatcher final : public LabelMatcher {
 public:
  explicit SimilarityMatcher(const LabelSimilarity& s) : s_(s) {}
  TermMatch match(std::string_view term, std::string_view label) const override {
    const LabelMatch m = s_.match(term, label);
    if (!m.matched) return {};
    return {m.score, m.chain_modifiers};
  }
  std::string name() const override { return s_.name(); }

 private:
  const LabelSimilarity& s_;
};

}  // namespace

const LabelMatcher& default_label_matcher() {
  static const SimilarityMatcher m(LabelSimilarity::shared());
  return m;
}

}  // namespace fsg::ql
