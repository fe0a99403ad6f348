// The measure on label pairs from this domain: order relations a roboticist
// would agree on (table-driven), and exact scores hand-computed from the rules
// in docs/labels.md with the WordNet 3.0 values they use.
#include "tests/labels/label_test_support.h"

namespace fsg {
namespace {

struct Order {
  const char* a;
  const char* b;  // sim(a, b) must exceed ...
  const char* c;
  const char* d;  // ... sim(c, d)
};

const Order kOrders[] = {
    // The examples.
    {"handle", "drawer handle", "handle", "knob"},
    {"cupboard", "cabinet", "cupboard", "kettle"},
    {"stove", "oven", "stove", "bottle"},
    {"ceiling light", "lamp", "ceiling light", "door"},
    {"remote", "remote control", "remote", "television"},
    // The head decides: a modifier narrows, it does not name the thing.
    {"bottle", "water bottle", "bottle", "bottle cap"},
    {"cap", "bottle cap", "bottle", "bottle cap"},
    {"door", "glass door", "door", "door handle"},
    {"handle", "door handle", "door", "door handle"},
    {"drawer", "nightstand drawer", "nightstand", "nightstand drawer"},
    {"switch", "light switch", "switch", "switch panel"},
    {"panel", "switch panel", "switch", "switch panel"},
    {"door handle", "drawer handle", "door handle", "door"},
    {"drawer handle", "handle", "drawer handle", "drawer"},
    {"light switch", "switch", "light switch", "light"},
    {"kitchen sink", "bathroom sink", "kitchen sink", "kitchen cabinet"},
    {"cabinet", "kitchen cabinet", "cabinet", "drawer"},
    {"ceiling light fixture", "light fixture", "ceiling light fixture", "ceiling light"},
    // Synonyms and near-synonyms beat mere relatives.
    {"fridge", "refrigerator", "fridge", "oven"},
    {"faucet", "tap", "faucet", "knob"},
    {"button", "push button", "button", "knob"},
    {"knob", "doorknob", "knob", "drawer"},
    {"electric outlet", "wall socket", "electric outlet", "light switch"},
    {"trashcan", "garbage can", "trashcan", "cabinet"},
    {"television", "tv", "television", "radiator"},
    {"wardrobe", "closet", "wardrobe", "bathtub"},
    {"dresser", "chest of drawers", "dresser", "wardrobe"},
    {"dresser", "bureau", "dresser", "desk"},
    {"laptop", "laptop computer", "laptop", "television"},
    {"toilet", "commode", "toilet", "sink"},
    {"bathtub", "tub", "bathtub", "sink"},
    {"radiator", "heater", "radiator", "fan"},
    {"nightstand", "night stand", "nightstand", "dresser"},
    {"cupboard", "kitchen cupboard", "cupboard", "kitchen cabinet"},
    {"lamp", "light bulb", "lamp", "window"},
    // Relatives beat strangers.
    {"sink", "kitchen sink", "sink", "bathtub"},
    {"dishwasher", "washing machine", "dishwasher", "lamp"},
    {"kettle", "pot", "kettle", "stove"},
    {"oven", "microwave", "oven", "bottle"},
    {"cabinet", "drawer", "cabinet", "faucet"},
    {"sink", "bathtub", "sink", "television"},
    {"exhaust hood", "range hood", "exhaust hood", "door"},
    {"doors", "door", "door", "glass door"},
};

TEST(LabelPairs, OrderRelations) {
  FSG_REQUIRE_WORDNET(m);
  EXPECT_GE(sizeof kOrders / sizeof kOrders[0], 40u);
  for (const Order& o : kOrders) {
    const double left = m->similarity(o.a, o.b), right = m->similarity(o.c, o.d);
    EXPECT_GT(left, right) << "sim(" << o.a << ", " << o.b << ") = " << left << " should exceed sim(" << o.c << ", "
                           << o.d << ") = " << right << "\n  left: " << m->explain(o.a, o.b).detail
                           << "\n  right: " << m->explain(o.c, o.d).detail;
  }
}

TEST(LabelPairs, SymmetricAndInRange) {
  FSG_REQUIRE_WORDNET(m);
  for (const Order& o : kOrders)
    for (const auto& [x, y] : {std::pair{o.a, o.b}, std::pair{o.c, o.d}}) {
      const double s = m->similarity(x, y);
      EXPECT_EQ(s, m->similarity(y, x)) << x << " / " << y;
      EXPECT_GE(s, 0.0);
      EXPECT_LE(s, 1.0);
    }
}

struct Exact {
  const char* a;
  const char* b;
  double score;
  const char* rule;
};

// Constants: narrowing 0.9, other modifiers 0.8, 0.8 x wu-palmer, definition 0.8,
// sense weight 0.85^i (artifact senses first).
const Exact kExact[] = {
    {"dresser", "chest of drawers / dresser", 1.0, "alternative"},
    {"faucet", "faucet / knob / handle", 1.0, "alternative"},
    {"Doors", "door", 1.0, "identical"},
    {"trash can", "trashcan", 1.0, "identical"},  // both resolve to trash_can
    {"trash bin", "trashcan", 1.0, "wordnet"},    // trash_bin and trash_can: one synset; "trash" is inside the lemma
    {"door knob", "doorknob", 1.0, "identical"},  // doorknob is-a knob: head knob, modifier door
    {"cup board", "cupboard", 1.0, "identical"},  // the closed spelling is the WordNet lemma
    {"bath tub", "tub", 1.0, "wordnet"},          // bathtub: one synset with tub
    {"remote", "remote control", 1.0, "wordnet"},  // one synset
    {"dresser", "chest of drawers", 1.0, "wordnet"},
    {"handle", "drawer handle", 0.9, "head noun"},
    {"kitchen cabinet", "cabinet", 0.9, "head noun"},
    {"kitchen drawers", "drawer", 0.9, "head noun"},  // drawers: the plural of drawer, not the underwear
    {"door handle", "drawer handle", 0.8, "head noun"},
    {"tv stand", "television stand", 1.0, "head noun"},  // tv, television: one synset (television_receiver)
    {"small tv stand", "television stand", 0.9, "head noun"},
    {"fridge door", "refrigerator door", 0.8, "head noun"},  // fridge is a kind of refrigerator, not a synonym
    {"stove", "oven", 0.8 * 22.0 / 24.0, "wordnet"},     // siblings under kitchen_appliance (depth 11)
    {"cupboard", "cabinet", 0.8, "wordnet"},             // cupboard.n.01: "a small room or cabinet ..."
    {"kitchen cabinet", "cupboard", 0.8 * 0.9, "wordnet"},  // definition link x narrowing
    {"handle", "knob", 0.8 * 0.85, "wordnet"},  // knob.n.02 "a round handle" is knob's second artifact sense
    {"ceiling light", "lamp", 0.8 * (16.0 / 18.0) * 0.9, "wordnet"},  // light.n.02 ~ lamp.n.01, narrowed
    {"", "cabinet", 0.0, "identical"},
    // Words WordNet lacks: trigram dice of " qqqxv " and " qqqxw " (3 of 5 + 5) x 0.8.
    {"qqqxv", "qqqxw", 0.8 * 6.0 / 10.0, "lexical fallback"},
    {"qqqxv lamp", "lamp", 0.9, "head noun"},
};

TEST(LabelPairs, ExactScoresAndRules) {
  FSG_REQUIRE_WORDNET(m);
  for (const Exact& e : kExact) {
    const LabelExplanation x = m->explain(e.a, e.b);
    EXPECT_NEAR(x.score, e.score, 1e-12) << e.a << " / " << e.b << ": " << x.detail;
    EXPECT_EQ(x.rule, e.rule) << e.a << " / " << e.b << ": " << x.detail;
    EXPECT_NEAR(m->similarity(e.a, e.b), e.score, 1e-12) << e.a << " / " << e.b;
  }
}

TEST(LabelPairs, ExplanationsNameTheEvidence) {
  FSG_REQUIRE_WORDNET(m);
  EXPECT_EQ(m->explain("handle", "drawer handle").detail, "same head 'handle'; 'drawer' narrows");
  EXPECT_EQ(m->explain("stove", "oven").detail,
            "stove.n.01 ~ oven.n.01 via kitchen_appliance.n.01: wu-palmer 0.917 x 0.800 x sense weight 1.000");
  EXPECT_EQ(m->explain("cupboard", "cabinet").detail,
            "definition: cupboard.n.01 is defined as a kind of 'cabinet' x sense weight 1.000");
  EXPECT_EQ(m->explain("faucet", "faucet / knob / handle").detail, "alternative 'faucet' vs 'faucet': 'faucet'");
  EXPECT_EQ(m->explain("small tv stand", "television stand").detail,
            "same head 'stand'; 'small' narrows (WordNet synonyms: television ~ tv)");
  EXPECT_EQ(m->explain("remote", "remote control").detail,
            "synonyms: both name remote_control.n.01 (sense weight 1.000)");
}

}  // namespace
}  // namespace fsg
