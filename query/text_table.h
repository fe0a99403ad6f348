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
  // Optional, one per column: when the table must fit a width, columns of a
  // lower priority are left out first (empty: all alike).
  std::vector<int> priority = {};
  // Optional, like `rows`: a shorter form of a cell ("" where none), used for
  // the whole column when the table must fit a width (a path without its
  // relation texts) before anything is left out or cut.
  std::vector<std::vector<std::string>> compact = {};
};

// Table: columns separated by two spaces, padded to the widest cell (counted
// in code points), no trailing spaces. Box: Unicode box drawing. Markdown: a
// pipe table (| in cells escaped). Csv: RFC 4180 quoting. Tsv: tab separated,
// tabs and line breaks in cells become spaces. `headers` false leaves out the
// header line (and the Markdown rule under it). Json is not a table mode:
// render_table throws std::invalid_argument for it.
// `max_width` (Table and Box only; 0: no limit) fits the lines into that many
// columns, as duckdb does in a narrow terminal: fit_to_width below.
std::string render_table(const TextTable& table, OutputMode mode, bool headers = true, std::size_t max_width = 0);

// The table cut to print in `max_width` columns in `mode` (Table or Box; other
// modes and 0 return it unchanged), as duckdb does:
//  0. columns with compact forms take them;
//  1. while the columns at their full width do not fit and some column has a
//     lower priority than others, one of the lowest priority is left out;
//  2. while even every column at its floor (its natural width, at most
//     max(its header, 8) code points) does not fit, one more is left out;
//  3. the widest remaining columns give up a code point at a time, down to
//     their floors, and their longer cells end in "...".
// Left out: the lowest priority first, among those the one nearest the middle
// (ties: the right one); a "..." column stands where columns were left out. A
// single column wider than the limit is cut to it (at least 4 code points).
TextTable fit_to_width(const TextTable& table, OutputMode mode, bool headers, std::size_t max_width);

}  // namespace fsg::ql
