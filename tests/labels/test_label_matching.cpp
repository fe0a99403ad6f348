// Query-side matching (docs/query-language.md, "Terms"): the head noun decides,
// alternatives match one at a time, else similarity >= the threshold.
#include "tests/labels/label_test_support.h"

#include <thread>

namespace fsg {
namespace {

struct MatchCase {
  const char* term;
  const char* label;
  bool matches;
};

const MatchCase kContract[] = {
    {"handle", "handle", true},
    {"handle", "drawer handle", true},
    {"handle", "door handle", true},
    {"handle", "Door Handles", true},
    {"switch", "switch panel", false},
    {"nightstand", "nightstand drawer", false},
    {"cupboard", "cabinet", true},
    {"dresser", "chest of drawers / dresser", true},
    {"chest of drawers", "chest of drawers / dresser", true},
    {"bureau", "chest of drawers / dresser", true},  // WordNet synonym of one alternative
    {"faucet", "faucet / knob / handle", true},
    {"knob", "faucet / knob / handle", true},
    // More of the same rules.
    {"door", "door handle", false},
    {"bottle", "bottle cap", false},
    {"drawer", "nightstand drawer", true},
    {"switch", "light switch", true},
    {"light", "light switch", false},
    {"cabinet", "kitchen cabinet", true},
    {"kitchen cabinet", "cabinet", true},  // 0.9: the node may well be one
    {"remote", "remote control", true},    // one WordNet lemma: "remote" is not a free modifier
    {"handle", "knob", false},             // 0.68: a knob is a different unit
    {"stove", "oven", false},              // 0.73: siblings, not the same thing
    {"fridge", "refrigerator", true},
    {"door", "doors", true},
    {"*", "cabinet", false},  // wildcards are the query language's business
    {"", "cabinet", false},
};

TEST(LabelMatching, QueryContractCases) {
  FSG_REQUIRE_WORDNET(m);
  for (const MatchCase& c : kContract)
    EXPECT_EQ(m->matches(c.term, c.label), c.matches)
        << "matches(" << c.term << ", " << c.label << "): " << m->explain(c.term, c.label).rule << " "
        << m->explain(c.term, c.label).score << " " << m->explain(c.term, c.label).detail;
}

TEST(LabelMatching, ThresholdIsTheDocumentedOne) {
  FSG_REQUIRE_WORDNET(m);
  EXPECT_DOUBLE_EQ(m->match_threshold(), 0.75);
  // Just above and just below it: 0.8 (definition link) and 0.72 (the same, narrowed).
  EXPECT_TRUE(m->matches("cupboard", "cabinet"));
  EXPECT_FALSE(m->matches("cupboard", "kitchen cabinet"));
  EXPECT_NEAR(m->similarity("cupboard", "kitchen cabinet"), 0.72, 1e-12);
}

TEST(LabelMatching, HeadRuleHoldsWithoutWordNetToo) {
  const auto m = LabelSimilarity::lexical_fallback();
  EXPECT_TRUE(m->matches("handle", "drawer handle"));
  EXPECT_TRUE(m->matches("handle", "door handle"));
  EXPECT_FALSE(m->matches("switch", "switch panel"));
  EXPECT_FALSE(m->matches("nightstand", "nightstand drawer"));
  EXPECT_TRUE(m->matches("dresser", "chest of drawers / dresser"));
  EXPECT_FALSE(m->matches("cupboard", "cabinet"));  // documented: the fallback knows no synonyms
}

TEST(LabelMatching, HugeLabelsAreJudgedByTheirHead) {
  FSG_REQUIRE_WORDNET(m);
  std::string huge;
  for (int i = 0; i < 20000; ++i) huge += "red ";
  huge += "drawer handle";
  EXPECT_DOUBLE_EQ(m->similarity(huge, "handle"), 0.9);
  EXPECT_TRUE(m->matches("handle", huge));
  EXPECT_FALSE(m->matches("drawer", huge));
  // One 1 MB word WordNet lacks: no compound splitting, trigrams of 64 bytes.
  EXPECT_DOUBLE_EQ(m->similarity(std::string(1 << 20, 'k'), "knob"), 0.0);
}

TEST(LabelMatching, ConcurrentCallsAgreeWithSerialOnes) {
  FSG_REQUIRE_WORDNET(m);
  const std::vector<std::string> labels = {"handle", "drawer handle", "knob", "cupboard", "cabinet", "oven",
                                           "stove",  "lamp",          "door", "ceiling light"};
  // A fresh instance so the threads race on empty caches.
  const auto fresh = LabelSimilarity::create(LabelSettings{}, nullptr);
  std::vector<std::thread> threads;
  std::vector<std::vector<double>> got(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (const auto& a : labels)
        for (const auto& b : labels) got[t].push_back(fresh->similarity(a, b));
    });
  for (auto& th : threads) th.join();
  std::vector<double> want;
  for (const auto& a : labels)
    for (const auto& b : labels) want.push_back(m->similarity(a, b));
  for (int t = 0; t < 4; ++t) EXPECT_EQ(got[t], want) << "thread " << t;
}

}  // namespace
}  // namespace fsg
