// Without WordNet: one warning line, the documented lexical fallback, no crash.
#include "engine/labels/label_similarity.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace fsg {
namespace {

std::unique_ptr<LabelSimilarity> from_dir(const std::string& dir, std::string& warning) {
  LabelSettings s;
  s.wordnet_dir = dir;
  std::ostringstream warn;
  auto m = LabelSimilarity::create(s, &warn);
  warning = warn.str();
  return m;
}

TEST(LabelFallback, MissingWordNetWarnsOnceOnOneLine) {
  test::TempDir tmp;
  std::string warning;
  const auto m = from_dir(tmp.dir().string(), warning);
  EXPECT_EQ(warning, "fsg: warning: WordNet not loaded (cannot read " + tmp.path("index.noun") +
                         "); label similarity uses the lexical fallback (docs/labels.md)\n");
  EXPECT_EQ(m->wordnet_warning() + "\n", warning);
  EXPECT_FALSE(m->has_wordnet());
  EXPECT_EQ(m->name(), "lexical fallback (trigram dice) + head noun");
}

TEST(LabelFallback, GarbageFilesAreNamedNotFatal) {
  test::TempDir tmp;
  test::write_text(tmp.path("index.noun"), "\x01\x02 garbage\n");
  test::write_text(tmp.path("data.noun"), "nothing here\n");
  std::string warning;
  const auto m = from_dir(tmp.dir().string(), warning);
  EXPECT_EQ(warning, "fsg: warning: WordNet not loaded (" + tmp.path("index.noun") +
                         ": line at byte 0 is not a noun index entry); label similarity uses the lexical "
                         "fallback (docs/labels.md)\n");
  EXPECT_DOUBLE_EQ(m->similarity("handle", "drawer handle"), 0.9);

  // A valid index but a corrupt data file: also refused at load.
  test::write_text(tmp.path("index.noun"), "cabinet n 1 0 1 0 00000000\n");
  test::write_text(tmp.path("data.noun"), "00000000 zz n 01 cabinet 0 000 | x\n");
  from_dir(tmp.dir().string(), warning);
  EXPECT_EQ(warning, "fsg: warning: WordNet not loaded (" + tmp.dir().string() +
                         "/data.noun: synset at byte offset 0: bad lexicographer file number); label similarity "
                         "uses the lexical fallback (docs/labels.md)\n");
}

TEST(LabelFallback, LexicalRulesByHand) {
  const auto m = LabelSimilarity::lexical_fallback();
  EXPECT_DOUBLE_EQ(m->similarity("Cabinets", "cabinet"), 1.0);
  EXPECT_DOUBLE_EQ(m->similarity("handle", "drawer handle"), 0.9);
  EXPECT_DOUBLE_EQ(m->similarity("door handle", "drawer handle"), 0.8);
  EXPECT_DOUBLE_EQ(m->similarity("faucet", "faucet / knob / handle"), 1.0);
  // " tablet " and " table ": 4 shared trigrams of 6 + 5; x 0.8.
  EXPECT_DOUBLE_EQ(m->similarity("tablet", "table"), 0.8 * 8.0 / 11.0);
  EXPECT_DOUBLE_EQ(m->similarity("oven", "kettle"), 0.0);
  const LabelExplanation x = m->explain("tablet", "table");
  EXPECT_EQ(x.rule, "lexical fallback");
  EXPECT_EQ(x.detail, "trigram dice of heads 'tablet' and 'table' 0.727 x 0.800");
}

TEST(LabelFallback, StrangeInputNeverThrows) {
  const auto m = LabelSimilarity::lexical_fallback();
  const std::vector<std::string> odd = {"", " ", "/", "//", "of", "of of of", "a of", std::string(5000, 'x'),
                                        "\xff\xfe", "caf\xc3\xa9", "--__--", "123 456"};
  for (const auto& a : odd)
    for (const auto& b : odd) {
      const double s = m->similarity(a, b);
      EXPECT_GE(s, 0.0);
      EXPECT_LE(s, 1.0);
      m->matches(a, b);
    }
  EXPECT_DOUBLE_EQ(m->similarity("", ""), 0.0);  // an empty label names nothing
  // One 2 MB "word": compared by its first 64 bytes, not by 2 million trigrams.
  EXPECT_DOUBLE_EQ(m->similarity(std::string(1 << 21, 'q'), std::string(64, 'q') + "z"), 0.8);
}

}  // namespace
}  // namespace fsg
