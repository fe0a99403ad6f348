// The output modes of the REPL's .mode and the read commands' --format, on a
// table with the awkward cells: spaces, commas, quotes, a pipe, a tab, UTF-8,
// an empty last cell.
#include "query/text_table.h"

#include <gtest/gtest.h>

using fsg::ql::OutputMode;
using fsg::ql::render_table;
using fsg::ql::TextTable;

namespace {
const TextTable kTable{{"id", "label", "note"},
                       {{"1", "light switch", "a, b"}, {"12", "t\xC3\xB6pf", "say \"hi\" | bye"}, {"3", "tab\there", ""}}};
}  // namespace

TEST(TextTable, AlignedColumnsCountCodePointsAndLeaveNoTrailingSpaces) {
  EXPECT_EQ(render_table(kTable, OutputMode::Table),
            "id  label         note\n"
            "1   light switch  a, b\n"
            "12  t\xC3\xB6pf          say \"hi\" | bye\n"
            "3   tab\there\n");
  EXPECT_EQ(render_table(kTable, OutputMode::Table, false),
            "1   light switch  a, b\n"
            "12  t\xC3\xB6pf          say \"hi\" | bye\n"
            "3   tab\there\n");
}

TEST(TextTable, CsvQuotesWhatNeedsQuoting) {
  EXPECT_EQ(render_table(kTable, OutputMode::Csv),
            "id,label,note\n"
            "1,light switch,\"a, b\"\n"
            "12,t\xC3\xB6pf,\"say \"\"hi\"\" | bye\"\n"
            "3,tab\there,\n");
  EXPECT_EQ(render_table({{"a"}, {{" padded"}, {"line\nbreak"}}}, OutputMode::Csv, false),
            "\" padded\"\n\"line\nbreak\"\n");
}

TEST(TextTable, TsvTurnsTabsAndLineBreaksIntoSpaces) {
  EXPECT_EQ(render_table(kTable, OutputMode::Tsv),
            "id\tlabel\tnote\n"
            "1\tlight switch\ta, b\n"
            "12\tt\xC3\xB6pf\tsay \"hi\" | bye\n"
            "3\ttab here\t\n");
}

TEST(TextTable, MarkdownEscapesPipes) {
  EXPECT_EQ(render_table(kTable, OutputMode::Markdown),
            "| id  | label        | note            |\n"
            "| --- | ------------ | --------------- |\n"
            "| 1   | light switch | a, b            |\n"
            "| 12  | t\xC3\xB6pf         | say \"hi\" \\| bye |\n"
            "| 3   | tab\there     |                 |\n");
}

TEST(TextTable, BoxDrawsLines) {
  const TextTable t{{"id", "label"}, {{"1", "knob"}, {"12", "t\xC3\xB6pf"}}};
  EXPECT_EQ(render_table(t, OutputMode::Box),
            "\u250c\u2500\u2500\u2500\u2500\u252c\u2500\u2500\u2500\u2500\u2500\u2500\u2500\u2510\n"
            "\u2502 id \u2502 label \u2502\n"
            "\u251c\u2500\u2500\u2500\u2500\u253c\u2500\u2500\u2500\u2500\u2500\u2500\u2500\u2524\n"
            "\u2502 1  \u2502 knob  \u2502\n"
            "\u2502 12 \u2502 t\xC3\xB6pf  \u2502\n"
            "\u2514\u2500\u2500\u2500\u2500\u2534\u2500\u2500\u2500\u2500\u2500\u2500\u2500\u2518\n");
}

TEST(TextTable, ModeNames) {
  EXPECT_EQ(fsg::ql::output_mode_list(), "table, box, markdown, csv, tsv or json");
  for (const char* name : {"table", "box", "markdown", "csv", "tsv", "json"})
    EXPECT_EQ(fsg::ql::to_string(*fsg::ql::parse_output_mode(name)), std::string(name));
  EXPECT_FALSE(fsg::ql::parse_output_mode("column"));
  EXPECT_THROW(render_table(kTable, OutputMode::Json), std::invalid_argument);
}
