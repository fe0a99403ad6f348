// Front-end label embeddings: the two file formats, their errors, and cosine
// replacing the WordNet score where both labels have a vector.
#include "engine/labels/label_embeddings.h"
#include "engine/labels/label_similarity.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace fsg {
namespace {

LabelEmbeddings parse(const std::string& text) {
  std::istringstream in(text);
  return LabelEmbeddings::parse(in, "emb.txt");
}

std::string parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

const char* const kText =
    "# fsg label embeddings: label<TAB>components\n"
    "handle\t1 0 0\n"
    "Knobs\t0.6 0.8 0\n"
    "\n"
    "switch\t0 0 2\n"
    "switch panel\t0 0.1 1\n"
    "cabinet\t1 1 0\r\n";

TEST(LabelEmbeddings, ParsesTextFormatAndNormalisesKeysAndVectors) {
  const LabelEmbeddings e = parse(kText);
  EXPECT_EQ(e.size(), 5u);
  EXPECT_EQ(e.dimension(), 3u);
  ASSERT_NE(e.find("knob"), nullptr);  // "Knobs" is stored as "knob"
  EXPECT_FLOAT_EQ((*e.find("switch"))[2], 1.0f);  // unit length
  EXPECT_DOUBLE_EQ(*e.cosine("handle", "KNOB"), 0.6000000238418579);  // float components
  EXPECT_NEAR(*e.cosine("handle", "cabinet"), 1.0 / std::sqrt(2.0), 1e-7);
  EXPECT_FALSE(e.cosine("handle", "kettle").has_value());
}

TEST(LabelEmbeddings, ParsesJsonObjects) {
  std::istringstream in(R"({"drawer handle": [0, 3, 4], "handle": [0, 0, 1]})");
  const LabelEmbeddings e = LabelEmbeddings::parse(in, "emb.json");
  EXPECT_EQ(e.size(), 2u);
  EXPECT_NEAR(*e.cosine("drawer handle", "handle"), 0.8, 1e-7);
}

TEST(LabelEmbeddings, ErrorsNameFileLineAndProblem) {
  EXPECT_EQ(parse_error("handle 1 0\n"), "emb.txt line 1: expected 'label<TAB>numbers'");
  EXPECT_EQ(parse_error("a\t1 0\nb\t1 x\n"), "emb.txt line 2: 'x' is not a number");
  EXPECT_EQ(parse_error("a\t1 0\nb\t1 0 0\n"), "emb.txt line 2: label 'b' has 3 components, expected 2");
  EXPECT_EQ(parse_error("a\t0 0\n"), "emb.txt line 1: label 'a' has an all-zero vector");
  EXPECT_EQ(parse_error("a\t\n"), "emb.txt line 1: label 'a' has no vector components");
  EXPECT_EQ(parse_error(" / \t1\n"), "emb.txt line 1: empty label");
  EXPECT_EQ(parse_error("a\tnan 1\n"), "emb.txt line 1: label 'a' has a non-finite component");
  EXPECT_EQ(parse_error("# only comments\n"), "emb.txt: no embeddings");
  EXPECT_EQ(parse_error(""), "emb.txt: no embeddings");
  EXPECT_EQ(parse_error("{\"a\": 3}"), "emb.txt: a: expected an array of numbers");
  EXPECT_EQ(parse_error("{\"a\": [1, \"x\"]}"), "emb.txt: a[1]: expected a number");
  EXPECT_EQ(parse_error("{\"a b\": [1e300]}"), "emb.txt: [\"a b\"][0]: is beyond the float range");
  EXPECT_EQ(parse_error("{\"a\": [1,"), parse_error("{\"a\": [1,"));  // deterministic
  EXPECT_EQ(parse_error("{\"a\": [1,").rfind("emb.txt: not valid JSON: ", 0), 0u);
}

TEST(LabelEmbeddings, CosineReplacesTheMeasureWhereCovered) {
  auto emb = std::make_shared<const LabelEmbeddings>(parse(kText));
  const LabelSimilarity m(nullptr, emb);
  EXPECT_TRUE(m.has_embeddings());
  EXPECT_EQ(m.name(), "embeddings:emb.txt (cosine; uncovered labels: lexical fallback (trigram dice) + head noun)");
  const LabelExplanation x = m.explain("handle", "knob");
  EXPECT_EQ(x.rule, "embedding");
  EXPECT_NEAR(x.score, 0.6, 1e-7);
  EXPECT_EQ(x.detail, "cosine of 'handle' and 'knob' in emb.txt");
  // Identity needs no vector; uncovered labels use the base measure.
  EXPECT_DOUBLE_EQ(m.similarity("kettle", "Kettles"), 1.0);
  EXPECT_EQ(m.explain("handle", "drawer handle").rule, "head noun");
  // Alternatives: the best covered alternative.
  EXPECT_NEAR(m.similarity("cabinet / kettle", "handle"), 1.0 / std::sqrt(2.0), 1e-7);
}

TEST(LabelEmbeddings, HeadRulesStillDecideMatching) {
  auto emb = std::make_shared<const LabelEmbeddings>(parse(kText));
  const LabelSimilarity m(nullptr, emb);
  EXPECT_GT(m.similarity("switch", "switch panel"), 0.99);  // the vectors say "same"...
  EXPECT_FALSE(m.matches("switch", "switch panel"));         // ...the head says no
  EXPECT_FALSE(m.matches("handle", "knob"));                 // 0.6 < 0.75
}

TEST(LabelEmbeddings, FromPairsInMemory) {
  const auto e = std::make_shared<const LabelEmbeddings>(LabelEmbeddings::from_pairs(
      {{"Drawer Handles", {0, 3, 4}}, {"handle", {0, 0, 2}}}, "detections.json"));
  EXPECT_EQ(e->size(), 2u);
  LabelSettings s;
  s.use_wordnet = false;
  const auto m = LabelSimilarity::create(s, nullptr, e);
  EXPECT_NEAR(m->similarity("drawer handle", "handle"), 0.8, 1e-7);
  EXPECT_EQ(m->name().rfind("embeddings:detections.json (cosine", 0), 0u);
  try {
    LabelEmbeddings::from_pairs({{"a", {1, 0}}, {"b", {1}}}, "detections.json");
    FAIL();
  } catch (const std::runtime_error& ex) {
    EXPECT_STREQ(ex.what(), "detections.json: label 'b' has 1 components, expected 2");
  }
  EXPECT_THROW(LabelEmbeddings::from_pairs({}, "d"), std::runtime_error);
}

TEST(LabelEmbeddings, CreateLoadsTheFileOrNamesIt) {
  test::TempDir tmp;
  test::write_text(tmp.path("e.txt"), kText);
  LabelSettings s;
  s.use_wordnet = false;
  s.embeddings_file = tmp.path("e.txt");
  EXPECT_NEAR(LabelSimilarity::create(s, nullptr)->similarity("handle", "knob"), 0.6, 1e-7);
  s.embeddings_file = tmp.path("missing.txt");
  try {
    LabelSimilarity::create(s, nullptr);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read embeddings file " + tmp.path("missing.txt"));
  }
  test::write_text(tmp.path("bad.txt"), "handle\t1 0\nknob\t1\n");
  s.embeddings_file = tmp.path("bad.txt");
  try {
    LabelSimilarity::create(s, nullptr);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), tmp.path("bad.txt") + " line 2: label 'knob' has 1 components, expected 2");
  }
}

}  // namespace
}  // namespace fsg
