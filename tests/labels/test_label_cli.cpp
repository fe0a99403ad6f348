// `fsg label sim|match|top`: golden outputs, JSON, errors and exit codes.
#include "tests/labels/label_test_support.h"
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <cstdlib>

namespace fsg {
namespace {

using test::run_fsg;

TEST(LabelCli, SimPrintsScoreRuleAndWhy) {
  FSG_REQUIRE_WORDNET(m);
  const auto r = run_fsg("label sim handle 'drawer handle'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "0.900  head noun\n"
            "  same head 'handle'; 'drawer' narrows\n"
            "  measure: wordnet-3.0 wu-palmer + head noun\n");
  EXPECT_EQ(r.err, "");
}

TEST(LabelCli, SimJson) {
  FSG_REQUIRE_WORDNET(m);
  const auto r = run_fsg("label sim Cupboard cabinet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), 0.8);
  EXPECT_EQ(j["rule"], "wordnet");
  EXPECT_EQ(j["detail"], "definition: cupboard.n.01 is defined as a kind of 'cabinet' x sense weight 1.000");
  EXPECT_EQ(j["normalized"], nlohmann::json({"cupboard", "cabinet"}));
  EXPECT_EQ(j["matches"], false);  // directional: a cabinet is not a kind of cupboard (the reverse holds)
  EXPECT_DOUBLE_EQ(j["match_threshold"].get<double>(), 0.75);
  EXPECT_EQ(j["measure"], "wordnet-3.0 wu-palmer + head noun");
}

TEST(LabelCli, MatchExplainsTheDirectionalDecision) {
  FSG_REQUIRE_WORDNET(m);
  auto r = run_fsg("label match pot kettle");
  EXPECT_EQ(r.out,
            "match  (0.800 is-a)\n"
            "  kettle.n.01 is a kind of pot.n.01 (kettle.n.01 -> pot.n.01)\n"
            "  score: max(similarity 0.800, threshold 0.750)\n"
            "  measure: wordnet-3.0 wu-palmer + head noun\n");
  r = run_fsg("label match kettle pot");
  EXPECT_EQ(r.out,
            "no match  (is-a)\n"
            "  pot.n.01 (the main sense of 'pot') is not a kind of 'kettle'; the other way round: kettle.n.01 is a "
            "kind of pot.n.01 (kettle.n.01 -> pot.n.01)\n"
            "  measure: wordnet-3.0 wu-palmer + head noun\n");
  r = run_fsg("label match switch 'switch panel'");
  EXPECT_EQ(r.out,
            "no match  (same head)\n"
            "  'switch' names a modifier of 'switch panel', whose head is 'panel'\n"
            "  measure: wordnet-3.0 wu-palmer + head noun\n");
  r = run_fsg("label match 'oven door' door");
  EXPECT_EQ(r.out,
            "match if an ancestor of the node matches 'oven'  (0.900 same head)\n"
            "  same head 'door'; the label lacks 'oven': it matches a node with an ancestor matching it\n"
            "  score: max(similarity 0.900, threshold 0.750)\n"
            "  measure: wordnet-3.0 wu-palmer + head noun\n");
  r = run_fsg("label match 'oven door' door --json");
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["matches"], false);
  EXPECT_EQ(j["chain_modifiers"], nlohmann::json({"oven"}));
  EXPECT_EQ(j["rule"], "same head");
  r = run_fsg("label match handle 'door handle' --json");
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["matches"], true);
  EXPECT_EQ(j["chain_modifiers"], nlohmann::json::array());
  EXPECT_EQ(j["rule"], "same head");
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), 0.9);
}

TEST(LabelCli, TopRanksAVocabularyFile) {
  FSG_REQUIRE_WORDNET(m);
  test::TempDir tmp;
  test::write_text(tmp.path("v.json"), R"(["knob", "drawer handle", "kettle", "handle"])");
  auto r = run_fsg("label top '" + tmp.path("v.json") + "' handle -k 2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            " 1  1.000  handle  (identical)\n"
            " 2  0.900  drawer handle  (head noun)\n"
            "measure: wordnet-3.0 wu-palmer + head noun\n");
  r = run_fsg("label top '" + tmp.path("v.json") + "' handle --json");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["k"], 3);
  ASSERT_EQ(j["results"].size(), 3u);
  EXPECT_EQ(j["results"][2]["label"], "knob");
  EXPECT_EQ(j["results"][2]["rank"], 3);
  EXPECT_NEAR(j["results"][2]["score"].get<double>(), 0.68, 1e-12);
  EXPECT_EQ(j["results"][2]["detail"], "definition: knob.n.02 is defined as a kind of 'handle' x sense weight 0.850");
}

TEST(LabelCli, FallbackAndEmbeddingsSettings) {
  test::TempDir tmp;
  auto r = run_fsg("label sim cupboard cabinet --no-wordnet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["measure"], "lexical fallback (trigram dice) + head noun");
  test::write_text(tmp.path("e.txt"), "cupboard\t1 0\ncabinet\t1 1\n");
  r = run_fsg("label sim cupboard cabinet --no-wordnet --embeddings '" + tmp.path("e.txt") + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rule"], "embedding");
  EXPECT_NEAR(j["score"].get<double>(), 0.7071067811865476, 1e-7);
  EXPECT_EQ(j["measure"], "embeddings:" + tmp.path("e.txt") +
                              " (cosine; uncovered labels: lexical fallback (trigram dice) + head noun)");
}

TEST(LabelCli, MissingWordNetWarnsOnceAndStillAnswers) {
  test::TempDir tmp;
  ::setenv("FSG_WORDNET_DIR", tmp.dir().c_str(), 1);
  const auto r = run_fsg("label sim handle 'drawer handle'");
  ::unsetenv("FSG_WORDNET_DIR");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "fsg: warning: WordNet not loaded (cannot read " + tmp.path("index.noun") +
                       "); label similarity uses the lexical fallback (docs/labels.md)\n");
  EXPECT_EQ(r.out.substr(0, 16), "0.900  head noun");
}

// Environment settings reach LabelSimilarity::shared(), which ingest and the evaluation use.
TEST(LabelCli, EnvironmentSelectsTheSharedMeasure) {
  test::TempDir tmp;
  ::setenv("FSG_NO_WORDNET", "1", 1);
  auto r = run_fsg("label sim cupboard cabinet --json");
  ::unsetenv("FSG_NO_WORDNET");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(nlohmann::json::parse(r.out)["measure"], "lexical fallback (trigram dice) + head noun");

  test::write_text(tmp.path("e.txt"), "cupboard\t1 0\ncabinet\t0 1\n");
  ::setenv("FSG_LABEL_EMBEDDINGS", tmp.path("e.txt").c_str(), 1);
  r = run_fsg("label sim cupboard cabinet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rule"], "embedding");
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), 0.0);
  EXPECT_EQ(j["measure"].get<std::string>().rfind("embeddings:" + tmp.path("e.txt") + " (cosine", 0), 0u);

  ::setenv("FSG_LABEL_EMBEDDINGS", tmp.path("none.txt").c_str(), 1);
  r = run_fsg("label sim cupboard cabinet --no-wordnet");
  ::unsetenv("FSG_LABEL_EMBEDDINGS");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg label: cannot read embeddings file " + tmp.path("none.txt") + "\n");
}

TEST(LabelCli, UnreadableEmbeddingsInTheEnvironmentWarnAndAreIgnored) {
  test::TempDir tmp;
  ::setenv("FSG_LABEL_EMBEDDINGS", tmp.path("none.txt").c_str(), 1);
  ::setenv("FSG_NO_WORDNET", "1", 1);
  const auto r = run_fsg("label sim handle 'drawer handle'");
  ::unsetenv("FSG_LABEL_EMBEDDINGS");
  ::unsetenv("FSG_NO_WORDNET");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "fsg: warning: label embeddings not loaded (cannot read embeddings file " + tmp.path("none.txt") +
                       "); ignoring FSG_LABEL_EMBEDDINGS\n");
  EXPECT_EQ(r.out.substr(0, 16), "0.900  head noun");
}

TEST(LabelCli, ErrorsAndExitCodes) {
  test::TempDir tmp;
  auto r = run_fsg("label frob a b");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg label: unknown subcommand 'frob' (expected sim, match or top)\n");
  r = run_fsg("label sim a");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg label: usage: fsg label sim A B [--json]\n");
  r = run_fsg("label top '" + tmp.path("none.json") + "' x");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg label: cannot read vocabulary '" + tmp.path("none.json") + "'\n");
  test::write_text(tmp.path("obj.json"), R"({"a": 1})");
  r = run_fsg("label top '" + tmp.path("obj.json") + "' x");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg label: " + tmp.path("obj.json") + ": expected a JSON array of label strings\n");
  test::write_text(tmp.path("mixed.json"), R"(["a", 2])");
  r = run_fsg("label top '" + tmp.path("mixed.json") + "' x");
  EXPECT_EQ(r.err, "fsg label: " + tmp.path("mixed.json") + ": element 1 is not a string\n");
  r = run_fsg("label top '" + tmp.path("mixed.json") + "' x -k 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg label: -k must be at least 1\n");
  r = run_fsg("label sim a b --embeddings '" + tmp.path("none.txt") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg label: cannot read embeddings file " + tmp.path("none.txt") + "\n");
}

}  // namespace
}  // namespace fsg
