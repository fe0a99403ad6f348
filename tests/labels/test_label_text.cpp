// Text rules: normalisation, alternatives, head index, plurals, trigram dice.
#include "engine/labels/label_text.h"

#include <gtest/gtest.h>

namespace fsg {
namespace {

TEST(LabelText, NormalizeCasePunctuationSeparatorsAndPlurals) {
  EXPECT_EQ(normalize_label("Chest-of-Drawers/ Dressers"), "chest of drawers / dresser");
  EXPECT_EQ(normalize_label("  Kitchen_Cabinets! "), "kitchen cabinet");
  EXPECT_EQ(normalize_label("faucet/knob /handle"), "faucet / knob / handle");
  EXPECT_EQ(normalize_label("Door  Handles"), "door handle");
  EXPECT_EQ(normalize_label("men's room"), "mens room");
  EXPECT_EQ(normalize_label("doors / door"), "door");  // repeated alternatives collapse
  EXPECT_EQ(normalize_label(" / / "), "");
  EXPECT_EQ(normalize_label(""), "");
}

TEST(LabelText, NormalizeKeepsNonAsciiBytes) {
  EXPECT_EQ(normalize_label("Caf\xc3\xa9 Table"), "caf\xc3\xa9 table");
}

TEST(LabelText, SplitAlternativesDropsEmptyAndRepeated) {
  const std::vector<std::string> want = {"cabinet", "dresser", "nightstand"};
  EXPECT_EQ(labels::split_alternatives("Cabinet / dresser//nightstand / CABINET"), want);
  EXPECT_TRUE(labels::split_alternatives("///").empty());
}

TEST(LabelText, HeadIsLastWordExceptBeforeOf) {
  EXPECT_EQ(labels::head_index({"drawer", "handle"}), 1u);
  EXPECT_EQ(labels::head_index({"chest", "of", "drawers"}), 0u);
  EXPECT_EQ(labels::head_index({"white", "chest", "of", "drawers"}), 1u);
  EXPECT_EQ(labels::head_index({"knob"}), 0u);
  EXPECT_EQ(labels::head_index({"of", "course"}), 1u);  // a leading "of" is not "X of Y"
}

TEST(LabelText, SingularHeuristic) {
  EXPECT_EQ(labels::singular_heuristic("doors"), "door");
  EXPECT_EQ(labels::singular_heuristic("batteries"), "battery");
  EXPECT_EQ(labels::singular_heuristic("switches"), "switch");
  EXPECT_EQ(labels::singular_heuristic("boxes"), "box");
  EXPECT_EQ(labels::singular_heuristic("glasses"), "glass");
  EXPECT_EQ(labels::singular_heuristic("glass"), "glass");
  EXPECT_EQ(labels::singular_heuristic("cactus"), "cactus");
  EXPECT_EQ(labels::singular_heuristic("bus"), "bus");
  EXPECT_EQ(labels::singular_heuristic("knob"), "knob");
}

TEST(LabelText, TrigramDiceHandComputed) {
  // " abc " -> { ab, abc, bc }, " abd " -> { ab, abd, bd }: one shared of 3 + 3.
  EXPECT_DOUBLE_EQ(labels::trigram_dice("abc", "abd"), 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(labels::trigram_dice("knob", "knob"), 1.0);
  EXPECT_DOUBLE_EQ(labels::trigram_dice("xy", "qz"), 0.0);
}

}  // namespace
}  // namespace fsg
