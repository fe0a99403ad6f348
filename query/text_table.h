// A grid of text cells and the output modes it prints in: aligned columns,
// box drawing, Markdown, CSV and TSV (the modes of the REPL's `.mode` and of
// `--format` on the CLI's read commands; JSON is printed by its owner).
// Knows nothing about queries: anything with rows and named columns uses it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fsg::ql {

enum class OutputMode { Table, Box, Markdown, Csv, Tsv, Json };

// "table", "box", "markdown", "csv", "tsv", "json".
const char* to_string(OutputMode m);
std::optional<OutputMode> parse_output_mode(std::string_view name);
// "table, box, markdown, csv, tsv or json" (for messages).
std::string output_mode_list();
// CSV and TSV are for programs: no notes or explanations mixed into them.
inline bool machine_readable(OutputMode m) {
  return m == OutputMode::Csv || m == OutputMode::Tsv || m == OutputMode::Json;
}

struct TextTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // each as long as `columns`
};

// Table: columns separated by two spaces, padded to the widest cell (counted
// in code points), no trailing spaces. Box: Unicode box drawing. Markdown: a
// pipe table (| in cells escaped). Csv: RFC 4180 quoting. Tsv: tab separated,
// tabs and line breaks in cells become spaces. `headers` false leaves out the
// header line (and the Markdown rule under it). Json is not a table mode:
// render_table throws std::invalid_argument for it.
std::string render_table(const TextTable& table, OutputMode mode, bool headers = true);

}  // namespace fsg::ql
