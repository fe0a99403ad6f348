#include "tests/labels/label_test_support.h"

namespace fsg::test {

const LabelSimilarity* wordnet_measure() {
  static const std::unique_ptr<LabelSimilarity> m = [] {
    LabelSettings s;
    s.wordnet_dir = LabelSettings::from_environment().wordnet_dir;
    auto made = LabelSimilarity::create(s, nullptr);
    return made->has_wordnet() ? std::move(made) : nullptr;
  }();
  return m.get();
}

}  // namespace fsg::test
