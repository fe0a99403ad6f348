// Top-k against a vocabulary: the OpenFunGraph label set (all_labels.json).
#include "tests/labels/label_test_support.h"
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

namespace fsg {
namespace {

std::vector<std::string> read_vocabulary(const std::string& dir) {
  return nlohmann::json::parse(test::read_text(dir + "/all_labels.json")).get<std::vector<std::string>>();
}

TEST(LabelVocabulary, EveryLabelIsItsOwnTopOne) {
  FSG_REQUIRE_WORDNET(m);
  FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
  const auto vocab = read_vocabulary(dir);
  ASSERT_EQ(vocab.size(), 54u);
  for (const std::string& label : vocab) {
    const auto top = m->top_k(label, vocab, 1);
    ASSERT_EQ(top.size(), 1u);
    EXPECT_EQ(top[0].first, label);
    EXPECT_DOUBLE_EQ(top[0].second, 1.0);
  }
}

// Documented synonyms (docs/labels.md): a detector's word -> the vocabulary
// entry it must reach within the top 3 (tied scores share a rank).
const std::pair<const char*, const char*> kSynonyms[] = {
    {"cupboard", "cabinet"},
    {"cupboard", "cabinet / closet"},
    {"closet", "cabinet / closet"},
    {"refrigerator", "fridge"},
    {"trash can", "trashcan"},
    {"garbage can", "trashcan"},
    {"wastebin", "trashcan"},
    {"remote control", "remote"},
    {"tv", "television"},
    {"television set", "television"},
    {"tap", "faucet / handle"},
    {"spigot", "faucet / knob / handle"},
    {"wall socket", "electric outlet"},
    {"electrical outlet", "electric outlet"},
    {"outlet", "electric outlet"},
    {"bureau", "chest of drawers / dresser"},
    {"chest of drawers", "dresser / chest of drawers"},
    {"lightbulb", "light bulb"},
    {"bulb", "light bulb"},
    {"washer", "washing machine"},
    {"dish washer", "dishwasher"},
    {"tub", "bathtub"},
    {"bath", "bathtub"},
    {"push button", "button"},
    {"doorknob", "knob"},
    {"range hood", "exhaust hood / ventilation fan"},
    {"exhaust fan", "exhaust hood / ventilation fan"},
    {"drawers", "drawer"},
    {"night stand", "nightstand / dresser"},
    {"heater", "radiator"},
    {"laptop computer", "laptop"},
    {"commode", "toilet"},
    {"stove", "oven"},
    {"microwave", "oven"},
    {"light fixture", "ceiling light fixture"},
    {"chandeliers", "chandelier / ceiling light"},
    {"pendant lamp", "lamp"},
    {"kitchen cupboard", "kitchen cabinet"},
    {"door handle", "handle"},
    {"cabinet door", "door"},
    {"washbasin", "sink"},
};

TEST(LabelVocabulary, DocumentedSynonymsLandInTopThree) {
  FSG_REQUIRE_WORDNET(m);
  FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
  const auto vocab = read_vocabulary(dir);
  for (const auto& [word, entry] : kSynonyms) {
    ASSERT_NE(std::find(vocab.begin(), vocab.end(), entry), vocab.end()) << entry;
    std::string shown;
    for (const auto& [l, s] : m->top_k(word, vocab, 5)) shown += "\n  " + std::to_string(s) + " " + l;
    EXPECT_TRUE(m->in_top_k(word, entry, vocab, 3)) << word << " -> " << entry << shown;
  }
}

TEST(LabelVocabulary, TopKOrderTiesAndBounds) {
  FSG_REQUIRE_WORDNET(m);
  const std::vector<std::string> vocab = {"knob", "drawer handle", "door handle", "handle", "kettle"};
  const auto top = m->top_k("handle", vocab, 10);
  ASSERT_EQ(top.size(), 5u);  // k larger than the vocabulary
  EXPECT_EQ(top[0], (std::pair<std::string, double>{"handle", 1.0}));
  EXPECT_EQ(top[1], (std::pair<std::string, double>{"drawer handle", 0.9}));  // tie: vocabulary order
  EXPECT_EQ(top[2], (std::pair<std::string, double>{"door handle", 0.9}));
  EXPECT_EQ(top[3].first, "knob");
  EXPECT_EQ(top[4].first, "kettle");
  EXPECT_TRUE(m->top_k("handle", vocab, 0).empty());
  EXPECT_TRUE(m->top_k("handle", {}, 3).empty());
  // The exact spelling wins a tie at 1.0 over a normalised twin.
  const auto twins = m->top_k("doors", {"door", "doors"}, 2);
  EXPECT_EQ(twins[0].first, "doors");
  // A shared alternative beats a WordNet synonym at the same score.
  const auto chest = m->top_k("Chest-of-Drawers", {"dresser / nightstand", "chest of drawers / dresser"}, 2);
  EXPECT_EQ(chest[0], (std::pair<std::string, double>{"chest of drawers / dresser", 1.0}));
  EXPECT_EQ(chest[1], (std::pair<std::string, double>{"dresser / nightstand", 1.0}));
  // Shared ranks: "door handle" ties "drawer handle" at rank 2, both are in a top 2.
  EXPECT_TRUE(m->in_top_k("handle", "door handle", vocab, 2));
  EXPECT_FALSE(m->in_top_k("handle", "knob", vocab, 3));
  EXPECT_TRUE(m->in_top_k("handle", "knob", vocab, 4));
  EXPECT_FALSE(m->in_top_k("handle", "handle", vocab, 0));
}

TEST(LabelVocabulary, EvaluationHitIsTopKOrAboveThreshold) {
  FSG_REQUIRE_WORDNET(m);
  const std::vector<std::string> vocab = {"handle", "drawer handle", "door handle", "knob"};
  // Not in the top 1 (handle scores 1.0), but 0.9 > 0.75.
  EXPECT_FALSE(m->in_top_k("handle", "door handle", vocab, 1));
  EXPECT_TRUE(m->vocabulary_hit("handle", "door handle", vocab, 1, 0.75));
  // knob: rank 4 and 0.68.
  EXPECT_FALSE(m->vocabulary_hit("handle", "knob", vocab, 3, 0.75));
  EXPECT_TRUE(m->vocabulary_hit("handle", "knob", vocab, 4, 0.75));
  EXPECT_TRUE(m->vocabulary_hit("handle", "knob", vocab, 1, 0.6));
  // Strictly greater: a score equal to the threshold is not a hit by threshold.
  EXPECT_FALSE(m->vocabulary_hit("cupboard", "cabinet", {"cabinet / closet", "cabinet / dresser", "wardrobe",
                                                          "closet", "cabinet"}, 1, 0.8));
}

}  // namespace
}  // namespace fsg
