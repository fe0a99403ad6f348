// Answers for people: the readable path column, fitting text tables to a
// terminal's width, `order by` and `in all scenes` rows, and the labels an
// empty answer suggests (CLI, JSON, CSV).
#include "tests/test_support.h"

#include "query/errors.h"
#include "query/text_table.h"

#include <nlohmann/json.hpp>

using fsg::ql::fit_to_width;
using fsg::ql::OutputMode;
using fsg::ql::render_table;
using fsg::ql::TextTable;
using fsg::test::run_fsg;

namespace {
const auto q = fsg::test::quoted;

const TextTable kPathTable{{"id", "label", "path"}, {{"1", "knob", "knob #1 <-0.80 control panel #2"}}};

// Code points of each line (box drawing characters are one each).
std::vector<std::size_t> line_lengths(const std::string& text) {
  std::vector<std::size_t> out;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    out.push_back(fsg::ql::utf8_length(text.substr(start, nl - start)));
  return out;
}
}  // namespace

TEST(TableWidth, WideEnoughOrUnlimitedLeavesTheTableAlone) {
  const std::string full = "id  label  path\n1   knob   knob #1 <-0.80 control panel #2\n";
  EXPECT_EQ(render_table(kPathTable, OutputMode::Table), full);
  EXPECT_EQ(render_table(kPathTable, OutputMode::Table, true, 0), full);
  EXPECT_EQ(render_table(kPathTable, OutputMode::Table, true, 42), full);  // exactly its width
  // Modes for programs and documents never cut.
  EXPECT_EQ(render_table(kPathTable, OutputMode::Csv, true, 10), render_table(kPathTable, OutputMode::Csv));
  EXPECT_EQ(render_table(kPathTable, OutputMode::Markdown, true, 10), render_table(kPathTable, OutputMode::Markdown));
}

TEST(TableWidth, TheWidestColumnIsCutWithDots) {
  // 42 wide; at 30 the path column gives up 12 code points: 16 kept + "...".
  EXPECT_EQ(render_table(kPathTable, OutputMode::Table, true, 30),
            "id  label  path\n"
            "1   knob   knob #1 <-0.80 c...\n");
  EXPECT_EQ(render_table(kPathTable, OutputMode::Table, true, 41),
            "id  label  path\n"
            "1   knob   knob #1 <-0.80 control pane...\n");
  // Box lines fill the width exactly.
  for (std::size_t n : line_lengths(render_table(kPathTable, OutputMode::Box, true, 30))) EXPECT_EQ(n, 30u);
}

TEST(TableWidth, CompactFormsComeFirst) {
  TextTable t = kPathTable;
  t.compact = {{"", "", "knob #1 <-0.80 panel #2"}};
  EXPECT_EQ(render_table(t, OutputMode::Table, true, 42), render_table(kPathTable, OutputMode::Table));  // fits: full
  EXPECT_EQ(render_table(t, OutputMode::Table, true, 34), "id  label  path\n1   knob   knob #1 <-0.80 panel #2\n");
  EXPECT_EQ(render_table(t, OutputMode::Table, true, 30), "id  label  path\n1   knob   knob #1 <-0.80 p...\n");
}

TEST(TableWidth, LowerPriorityColumnsAreLeftOutFirstThenTheMiddle) {
  TextTable t = kPathTable;
  t.priority = {2, 0, 2};
  // The label (priority 0) goes first; "..." stands in its place; then the path is cut.
  EXPECT_EQ(render_table(t, OutputMode::Table, true, 26),
            "id  ...  path\n"
            "1   ...  knob #1 <-0.80...\n");
  // Without priorities the floors (8 code points or the header) decide: 5 columns of
  // floor 8 need 48; at 30 the middle columns go, the one nearest the middle first
  // (c, then d: ties go right, then b), leaving a and e at full width.
  const TextTable wide{{"a", "b", "c", "d", "e"},
                       {{"aaaaaaaaaa", "bbbbbbbbbb", "cccccccccc", "dddddddddd", "eeeeeeeeee"}}};
  const TextTable fit = fit_to_width(wide, OutputMode::Table, true, 30);
  EXPECT_EQ(fit.columns, (std::vector<std::string>{"a", "...", "e"}));
  EXPECT_EQ(render_table(wide, OutputMode::Table, true, 30),
            "a           ...  e\n"
            "aaaaaaaaaa  ...  eeeeeeeeee\n");
  EXPECT_EQ(fit_to_width(wide, OutputMode::Table, true, 33).columns, (std::vector<std::string>{"a", "b", "...", "e"}));
  // A single column wider than the limit is cut to it (UTF-8 counts code points).
  EXPECT_EQ(render_table({{"w"}, {{"t\xC3\xB6pfe und t\xC3\xB6pfe"}}}, OutputMode::Table, false, 9), "t\xC3\xB6pfe ...\n");
}

TEST(ReadablePath, TableShowsLabelsAndStoreIdsCsvAndJsonKeepFullIds) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  auto r = run_fsg("query " + q(db) + " 'knob[2 from right] <- \"control panel\"'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "id  external_id  label  role  centroid           conf   path\n"
            "19  oven-1-k3    knob   unit  1.800,1.365,0.830  0.800  knob #19 <-0.80 \"rotate to adjust the setting\" control panel #15\n"
            "(1 row)\n");
  // `path NODE` prints the same form.
  r = run_fsg("query " + q(db) + " 'path #cab-1-h12'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "handle #13 <-0.85 \"pull to open or close\" drawer #12 <-0.80 \"pull to open or close a drawer\" cabinet #1");
  r = run_fsg("query " + q(db) + " 'knob[2 from right] <- \"control panel\"' --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(",\"oven-1-k3 <-0.80 \"\"rotate to adjust the setting\"\" oven-1-panel\"\n"), std::string::npos) << r.out;
  r = run_fsg("query " + q(db) + " 'switch <- \"ceiling light\"' --json");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rows"][0]["path"][1]["external_id"], "light-1");
  EXPECT_EQ(j["rows"][0]["scene"], "demo_kitchen");
  EXPECT_EQ(j["all_scenes"], false);
}

TEST(ReadablePath, WidthOptionFitsTheTable) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  // 143 wide in full (a left-right order marks rows "(reference view)"); at 80 the
  // paths drop their relation texts (106 wide), then the role and the external
  // id (priority 0) go, then the centroid (priority 1): exactly 80.
  auto r = run_fsg("query " + q(db) + " 'knob <- \"control panel\" order by right' --width 80");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "id  ...  label  ...  conf   path\n"
            "20  ...  knob   ...  0.800  knob #20 <-0.80 control panel #15  (reference view)\n"
            "19  ...  knob   ...  0.800  knob #19 <-0.80 control panel #15  (reference view)\n"
            "18  ...  knob   ...  0.800  knob #18 <-0.80 control panel #15  (reference view)\n"
            "17  ...  knob   ...  0.800  knob #17 <-0.80 control panel #15  (reference view)\n"
            "16  ...  knob   ...  0.800  knob #16 <-0.80 control panel #15  (reference view)\n"
            "(5 rows)\n");
  for (std::size_t n : line_lengths(r.out)) EXPECT_LE(n, 80u);
  r = run_fsg("query " + q(db) + " knob --width 100001");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--width must be between 0 and 100000"), std::string::npos) << r.err;
}

TEST(AllScenes, RowsNameTheirSceneInTextJsonAndCsv) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  auto r = run_fsg("import " + q(db) + " " + q(fsg::test::source_path("tests/query/golden/handmade-graph.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Without a scene the query is refused; with --all-scenes every scene answers.
  r = run_fsg("query " + q(db) + " 'knob <- \"control panel\"'");
  EXPECT_EQ(r.exit_code, 1);
  r = run_fsg("query " + q(db) + " 'count knob <- \"control panel\"' --all-scenes");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string kitchen_count = run_fsg("query " + q(db) + " 'count knob <- \"control panel\" in scene demo_kitchen'").out;
  const std::string handmade_count = run_fsg("query " + q(db) + " 'count knob <- \"control panel\" in scene handmade'").out;
  EXPECT_EQ(std::stoi(r.out), std::stoi(kitchen_count) + std::stoi(handmade_count));
  EXPECT_EQ(kitchen_count, "5\n");

  r = run_fsg("query " + q(db) + " 'knob <- \"control panel\" in all scenes' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["scene"].is_null());
  EXPECT_EQ(j["all_scenes"], true);
  ASSERT_GE(j["rows"].size(), 6u);
  EXPECT_EQ(j["rows"][0]["scene"], "demo_kitchen");
  EXPECT_EQ(j["rows"][0]["scene_id"], 1);
  EXPECT_EQ(j["rows"].back()["scene"], "handmade");
  EXPECT_EQ(j["rows"].back()["scene_id"], 2);

  r = run_fsg("query " + q(db) + " 'knob <- \"control panel\"' --all-scenes --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "scene,scene_id,id,external_id,label,role,centroid,box_min,box_max,score,conf,exist,p,view_dependent,tentative,"
            "approach_front,approach_source,reason,path");
  EXPECT_EQ(r.out.substr(r.out.find('\n') + 1, 18), "demo_kitchen,1,16,");

  r = run_fsg("query " + q(db) + " 'knob <- \"control panel\"' --all-scenes --limit 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "scene            id  external_id  label  role  centroid           conf   path");
  EXPECT_EQ(r.out.substr(r.out.find('\n') + 1, 18), "demo_kitchen #1  1");

  r = run_fsg("query " + q(db) + " knob --all-scenes --scene handmade");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--scene and --all-scenes contradict each other"), std::string::npos) << r.err;
  r = run_fsg("query " + q(db) + " 'path #1' --all-scenes");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("path names one node of one scene"), std::string::npos) << r.err;
}

TEST(LabelSuggestions, EmptyAnswerSuggestsTheScenesLabelsExitZero) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  auto r = run_fsg("query " + q(db) + " 'handel <- drawr'");
  EXPECT_EQ(r.exit_code, 0) << r.err;  // an empty answer is an answer (the contract): exit 0 with the hint
  EXPECT_EQ(r.out,
            "(0 rows)\n"
            "note: term 'handel' matched no node in scene 'demo_kitchen' (did you mean 'handle' for 'handel', 'drawer' "
            "for 'drawr'?)\n");
  r = run_fsg("query " + q(db) + " 'handel <- drawr' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["suggestions"], nlohmann::json::parse(R"([{"term": "handel", "labels": ["handle"]},
                                                         {"term": "drawr", "labels": ["drawer"]}])"));
  // CSV keeps stdout for cells: the note (with its hint) goes to stderr.
  r = run_fsg("query " + q(db) + " botle --format csv");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "note: term 'botle' matched no node in scene 'demo_kitchen' (did you mean 'bottle'?)\n");
  // Nothing close: the note alone, and no suggestion labels.
  r = run_fsg("query " + q(db) + " unicorn --json");
  EXPECT_EQ(nlohmann::json::parse(r.out)["suggestions"],
            nlohmann::json::parse(R"([{"term": "unicorn", "labels": []}])"));
  // An answer that is not empty suggests nothing.
  r = run_fsg("query " + q(db) + " knob --json");
  EXPECT_EQ(nlohmann::json::parse(r.out)["suggestions"], nlohmann::json::array());
}

TEST(LabelSuggestions, ClosestWordsRanksByDistanceThenLength) {
  using fsg::ql::closest_words;
  const std::vector<std::string> labels = {"cabinet", "cabinet door", "handle", "door handle", "candle", "hand"};
  EXPECT_EQ(closest_words("handel", labels, 3), (std::vector<std::string>{"handle", "candle", "hand"}));
  EXPECT_EQ(closest_words("handel", labels, 1), (std::vector<std::string>{"handle"}));
  EXPECT_EQ(closest_words("xyzzy", labels, 3), std::vector<std::string>{});
  EXPECT_EQ(fsg::ql::closest_word("cabinett", labels), "cabinet");
}
