// How the REPL cuts input into statements and meta commands (cli/repl_input.h).
#include "cli/repl_completion.h"
#include "cli/repl_input.h"

#include <gtest/gtest.h>

using fsg::cli::ReplItem;
using fsg::cli::StatementReader;

namespace {

// "S3:count knob" per statement (started on line 3), "M1:.mode csv" per meta command.
std::string items(const std::vector<std::string>& lines) {
  StatementReader reader;
  std::string out;
  auto add = [&](const std::vector<ReplItem>& v) {
    for (const ReplItem& i : v)
      out += (i.kind == ReplItem::Kind::Meta ? "M" : "S") + std::to_string(i.line) + ":" + i.text + "|";
  };
  for (const std::string& l : lines) add(reader.feed(l));
  add(reader.finish());
  return out;
}

}  // namespace

TEST(ReplInput, SemicolonsSeparateStatementsOnOneLine) {
  EXPECT_EQ(items({"count knob; count lid"}), "S1:count knob|S1:count lid|");
  EXPECT_EQ(items({"count knob;"}), "S1:count knob|");
  EXPECT_EQ(items({"count knob;; ;count lid;"}), "S1:count knob|S1:count lid|");
}

TEST(ReplInput, SemicolonsInsideQuotesAndBracketsDoNotSplit) {
  EXPECT_EQ(items({"count \"a;b\"; count 'c;d'"}), "S1:count \"a;b\"|S1:count 'c;d'|");
  EXPECT_EQ(items({"knob[top; x] <- lid"}), "S1:knob[top; x] <- lid|");
}

TEST(ReplInput, StatementsContinueAfterArrowsBracketsAndBackslash) {
  EXPECT_EQ(items({"count knob <-", "  \"control panel\""}), "S1:count knob <-\n\"control panel\"|");
  EXPECT_EQ(items({"knob[top", "] <- lid", "count cap"}), "S1:knob[top\n] <- lid|S3:count cap|");
  EXPECT_EQ(items({"count knob \\", "  near lamp"}), "S1:count knob \nnear lamp|");
  EXPECT_EQ(items({"count knob and", "not near lamp"}), "S1:count knob and\nnot near lamp|");
  // A statement ended by ';' in the middle of a continued one starts the next on its line.
  EXPECT_EQ(items({"count knob <-", "lid; count cap <-", "bottle"}), "S1:count knob <-\nlid|S2:count cap <-\nbottle|");
  // ... and what is left after the ';' ends at the end of the line like any statement.
  EXPECT_EQ(items({"count knob <-", "lid; count", "cap"}), "S1:count knob <-\nlid|S2:count|S3:cap|");
}

TEST(ReplInput, MetaCommandsAndCommentsAreWholeLines) {
  EXPECT_EQ(items({"  .mode csv  ", "-- a comment", "", "count cap"}), "M1:.mode csv|S4:count cap|");
  // Inside a continued statement a '.' line is part of the statement.
  EXPECT_EQ(items({"count knob <-", ".x"}), "S1:count knob <-\n.x|");
}

TEST(ReplInput, EndOfInputCompletesAnOpenStatementAndResetDropsIt) {
  EXPECT_EQ(items({"count knob <-"}), "S1:count knob <-|");
  StatementReader reader;
  EXPECT_TRUE(reader.feed("handle <-").empty());
  EXPECT_TRUE(reader.pending());
  reader.reset();  // Ctrl-C
  EXPECT_FALSE(reader.pending());
  const auto next = reader.feed("count lid");
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].text, "count lid");
}

// A statement's error position becomes one position in the input: its own line
// and column plus where the statement starts (after a ';', on an indented
// continuation line).
TEST(ReplInput, ErrorPositionsAreMadePositionsInTheInput) {
  StatementReader reader;
  std::vector<ReplItem> all;
  for (const std::string& l : {std::string("count cap"), std::string("count lid;  knob nera lamp"), std::string("count knob <-"),
                               std::string("    \"control pannel\" nera lamp")}) {
    for (ReplItem& i : reader.feed(l)) all.push_back(std::move(i));
  }
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[2].text, "knob nera lamp");
  ASSERT_EQ(all[2].columns, std::vector<int>{13});
  auto at = fsg::cli::position_in_input(all[2], "line 1, column 6: unknown predicate 'nera'\n  knob nera lamp\n       ^^^^");
  ASSERT_TRUE(at);
  EXPECT_EQ(at->line, 2);
  EXPECT_EQ(at->column, 18);  // "count lid;  knob nera lamp": 'nera' is the 18th character
  EXPECT_EQ(at->message, "unknown predicate 'nera'\n  knob nera lamp\n       ^^^^");
  EXPECT_EQ(all[3].line, 3);
  EXPECT_EQ(all[3].columns, (std::vector<int>{1, 5}));
  at = fsg::cli::position_in_input(all[3], "line 2, column 18: unknown predicate 'nera'");
  ASSERT_TRUE(at);
  EXPECT_EQ(at->line, 4);
  EXPECT_EQ(at->column, 22);  // the 4 spaces of indentation count
  // No position, or one outside the statement: nothing to place.
  EXPECT_FALSE(fsg::cli::position_in_input(all[3], "no scene 'x'"));
  EXPECT_FALSE(fsg::cli::position_in_input(all[3], "line 3, column 1: x"));
}

TEST(ReplInput, AStatementOfSeveralLinesIsOneHistoryEntry) {
  using fsg::cli::history_entry;
  EXPECT_EQ(history_entry({"count knob <-", "  \"control panel\""}), "count knob <- \"control panel\"");
  EXPECT_EQ(history_entry({"count knob \\", "  near lamp  "}), "count knob near lamp");
  EXPECT_EQ(history_entry({".mode csv"}), ".mode csv");
  // A line break inside a quote is the statement's own: kept.
  EXPECT_EQ(history_entry({"count \"control", "panel\""}), "count \"control\npanel\"");
}

// Tab's words come from where the cursor is (cli/repl_completion.h).
TEST(ReplCompletion, OffersWhatCanComeAtTheCursor) {
  using fsg::cli::complete_at;
  fsg::cli::CompletionVocabulary v;
  v.labels = {"drawer", "knob", "\"control panel\""};
  v.node_refs = {"#1", "cab-1"};
  v.scenes = {"demo_kitchen"};
  v.meta_commands = {".help", ".mode"};
  auto words = [&](const std::string& before) {
    std::string out;
    const auto c = complete_at(before, v);
    for (const std::string& w : c.words) out += (out.empty() ? "" : "|") + w;
    return c.files ? "(files)" : out;
  };
  EXPECT_EQ(words(""), "find|count|explain|show|path|drawer|knob|\"control panel\"|.help|.mode");
  EXPECT_EQ(words("knob <- drawer "),
            "<-|<<-|->|->>|near|next to|on|in|inside|above|below|left of|right of|nearest|farthest from|not");
  EXPECT_EQ(words("knob <- "), "drawer|knob|\"control panel\"|*");
  EXPECT_EQ(words("count "), "drawer|knob|\"control panel\"|*");
  EXPECT_EQ(words("knob near "), "drawer|knob|\"control panel\"|*");
  // A predicate's reference is followed by and / or, not by another predicate.
  EXPECT_EQ(words("knob near drawer "), "<-|<<-|->|->>|and|or|in");
  EXPECT_EQ(words("knob near drawer and "),
            "near|next to|on|in|inside|above|below|left of|right of|nearest|farthest from|not");
  EXPECT_EQ(words("knob[2 from left] "),
            "<-|<<-|->|->>|near|next to|on|in|inside|above|below|left of|right of|nearest|farthest from|not");
  EXPECT_EQ(words("knob next "), "to");
  EXPECT_EQ(words("knob left "), "of");
  EXPECT_EQ(words("knob in "), "scene|drawer|knob|\"control panel\"|*");
  EXPECT_EQ(words("knob in scene "), "demo_kitchen");
  EXPECT_EQ(words("knob in scene demo_kitchen "), "");
  EXPECT_EQ(words("knob["), "top|bottom|leftmost|rightmost|middle|first|last|left|right|column|row|1st|2nd|3rd");
  EXPECT_EQ(words("knob[2 "), "from|]");
  EXPECT_EQ(words("knob[2 from "), "top|bottom|left|right");
  EXPECT_EQ(words("knob <-["), "part|remote|confirmed|provisional|any|p");
  EXPECT_EQ(words("knob {"), "p|score|seen|points|volume|height|x|y|z|id");
  EXPECT_EQ(words("knob {score "), "<|<=|>|>=|=|!=");
  EXPECT_EQ(words("show "), "#1|cab-1");
  EXPECT_EQ(words(".mode "), "table|box|markdown|csv|tsv|json");
  EXPECT_EQ(words(".bail "), "on|off");
  EXPECT_EQ(words(".use "), "demo_kitchen");
  EXPECT_EQ(words(".read "), "(files)");
  // A continued statement: its earlier lines count; after a ';' a new statement starts.
  EXPECT_EQ(words("count knob <-\n"), "drawer|knob|\"control panel\"|*");
  EXPECT_EQ(words("count lid; "), "find|count|explain|show|path|drawer|knob|\"control panel\"|.help|.mode");
}
