// Query-side matching (docs/query-language.md, "Terms"; docs/labels.md, "Query
// matching"): directional. The label must name the term's head concept or a
// narrower one (same head word, or WordNet synonym / is-a / definition), with
// the term's modifiers; alternatives match one at a time.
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
    {"pot", "kettle", true},    // kettle.n.01 is a kind of pot.n.01
    {"kettle", "pot", false},   // ...a pot is not a kettle
    {"cabinet", "cupboard", true},   // cupboard.n.01: "a small room or cabinet"
    {"cupboard", "cabinet", false},  // a cabinet is not defined as a cupboard
    {"kitchen cabinet", "cabinet", false},  // only if the graph supplies "kitchen" (LabelMatch::chain_modifiers)
    {"cabinet", "kitchen cabinet", true},
    {"oven door", "cabinet door", false},   // other modifiers: another kind of door
    {"oven door", "Oven Doors", true},
    {"dresser", "chest of drawers / dresser", true},
    {"chest of drawers", "chest of drawers / dresser", true},
    {"bureau", "chest of drawers / dresser", true},  // WordNet synonym of one alternative
    {"faucet", "faucet / knob / handle", true},
    {"knob", "faucet / knob / handle", true},
    {"tv", "television", true},   // synonyms match both ways
    {"television", "tv", true},
    // More of the same rules.
    {"door", "door handle", false},
    {"bottle", "bottle cap", false},
    {"drawer", "nightstand drawer", true},
    {"switch", "light switch", true},
    {"light", "light switch", false},
    {"remote", "remote control", true},    // one WordNet lemma: "remote" is not a free modifier
    {"handle", "knob", false},             // a knob is first a knob (knob.n.02 "a round handle" is its second sense)
    {"knob", "door handle", false},        // the head noun decides: a handle (WordNet's doorhandle is a knob)
    {"stove", "oven", false},              // siblings, not the same thing
    {"refrigerator", "fridge", true},      // fridge.n.01 is an electric refrigerator
    {"fridge", "refrigerator", false},
    {"container", "bottle", true},
    {"bottle", "container", false},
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

TEST(LabelMatching, ScoresAreTheSimilarityAtLeastTheThreshold) {
  FSG_REQUIRE_WORDNET(m);
  EXPECT_DOUBLE_EQ(m->match_threshold(), 0.75);
  const LabelMatch pot = m->match("pot", "kettle");
  EXPECT_EQ(pot.rule, "is-a");
  EXPECT_EQ(pot.detail, "kettle.n.01 is a kind of pot.n.01 (kettle.n.01 -> pot.n.01)");
  EXPECT_DOUBLE_EQ(pot.score, m->similarity("pot", "kettle"));
  // A match below the threshold on the symmetric measure scores the threshold.
  const LabelMatch bottle = m->match("container", "bottle");
  EXPECT_LT(m->similarity("container", "bottle"), 0.75);
  EXPECT_DOUBLE_EQ(bottle.score, 0.75);
  EXPECT_DOUBLE_EQ(m->match("dresser", "chest of drawers / dresser").score, 1.0);
  EXPECT_EQ(m->match("dresser", "chest of drawers / dresser").rule, "alternative");
  EXPECT_DOUBLE_EQ(m->match("oven door", "oven door").score, 1.0);
  const LabelMatch no = m->match("kettle", "pot");
  EXPECT_FALSE(no.matched);
  EXPECT_DOUBLE_EQ(no.score, 0.0);
  EXPECT_EQ(no.detail, "pot.n.01 (the main sense of 'pot') is not a kind of 'kettle'; the other way round: "
                       "kettle.n.01 is a kind of pot.n.01 (kettle.n.01 -> pot.n.01)");
}

TEST(LabelMatching, ModifiersTheLabelLacksAreLeftToTheGraph) {
  FSG_REQUIRE_WORDNET(m);
  const LabelMatch door = m->match("oven door", "door");
  EXPECT_TRUE(door.matched);
  EXPECT_EQ(door.chain_modifiers, std::vector<std::string>{"oven"});
  EXPECT_DOUBLE_EQ(door.score, 0.9);
  EXPECT_FALSE(m->matches("oven door", "door"));  // matches(): no condition left
  EXPECT_EQ(m->match("kitchen cabinet", "cabinet").chain_modifiers, std::vector<std::string>{"kitchen"});
  EXPECT_EQ(m->match("door handle", "handle").chain_modifiers, std::vector<std::string>{"door"});
  // A label with other modifiers names another kind: no condition rescues it.
  const LabelMatch other = m->match("oven door", "cabinet door");
  EXPECT_FALSE(other.matched);
  EXPECT_EQ(other.detail, "same head 'door'; different modifiers 'oven' / 'cabinet'");
  // Modifier synonyms count as the modifier; extra ones narrow.
  EXPECT_TRUE(m->matches("tv stand", "television stand"));
  EXPECT_TRUE(m->matches("oven door", "glass oven door"));
  // A full match of one alternative beats a conditional one of another.
  EXPECT_TRUE(m->match("oven door", "door / oven door").chain_modifiers.empty());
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
