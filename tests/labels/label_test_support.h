// Shared by the label tests: the WordNet measure, loaded once.
#pragma once

#include "engine/labels/label_similarity.h"

#include <gtest/gtest.h>

namespace fsg::test {

// The WordNet-backed measure from the default directory (/usr/share/wordnet
// or $FSG_WORDNET_DIR), or nullptr when WordNet is not installed.
const LabelSimilarity* wordnet_measure();

#define FSG_REQUIRE_WORDNET(var)                      \
  const ::fsg::LabelSimilarity* var = ::fsg::test::wordnet_measure(); \
  if (!var) GTEST_SKIP() << "WordNet 3.0 (package wordnet-base) is not installed; skipping"

}  // namespace fsg::test
