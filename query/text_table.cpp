#include "query/text_table.h"

#include "query/errors.h"

#include <stdexcept>

namespace fsg::ql {
namespace {

constexpr OutputMode kModes[] = {OutputMode::Table, OutputMode::Box, OutputMode::Markdown,
                                 OutputMode::Csv,   OutputMode::Tsv, OutputMode::Json};

std::string pad(const std::string& s, std::size_t width, const std::string& fill = " ") {
  std::string out = s;
  for (std::size_t n = utf8_length(s); n < width; ++n) out += fill;
  return out;
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos && (s.empty() || (s.front() != ' ' && s.back() != ' ')))
    return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string tsv_cell(std::string s) {
  for (char& c : s)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

std::vector<std::size_t> widths(const TextTable& t, bool headers) {
  std::vector<std::size_t> w(t.columns.size(), 0);
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (headers) w[c] = utf8_length(t.columns[c]);
    for (const auto& row : t.rows) w[c] = std::max(w[c], utf8_length(row[c]));
  }
  return w;
}

// One line of cells joined by `sep`, with `left`/`right` borders.
std::string line(const std::vector<std::string>& cells, const std::vector<std::size_t>& w, const std::string& left,
                 const std::string& sep, const std::string& right, bool pad_last) {
  std::string out = left;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const bool last = c + 1 == cells.size();
    out += (last && !pad_last) ? cells[c] : pad(cells[c], w[c]);
    if (!last) out += sep;
  }
  return out + right + "\n";
}

std::string rule(const std::vector<std::size_t>& w, const std::string& left, const std::string& cross,
                 const std::string& right) {
  std::string out = left;
  for (std::size_t c = 0; c < w.size(); ++c) out += repeat("\u2500", w[c] + 2) + (c + 1 < w.size() ? cross : "");
  return out + right + "\n";
}

}  // namespace

const char* to_string(OutputMode m) {
  switch (m) {
    case OutputMode::Table: return "table";
    case OutputMode::Box: return "box";
    case OutputMode::Markdown: return "markdown";
    case OutputMode::Csv: return "csv";
    case OutputMode::Tsv: return "tsv";
    case OutputMode::Json: return "json";
  }
  return "table";
}

std::optional<OutputMode> parse_output_mode(std::string_view name) {
  for (OutputMode m : kModes)
    if (name == to_string(m)) return m;
  return std::nullopt;
}

std::string output_mode_list() {
  std::string out;
  const std::size_t n = sizeof kModes / sizeof kModes[0];
  for (std::size_t i = 0; i < n; ++i) out += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + to_string(kModes[i]);
  return out;
}

std::string render_table(const TextTable& t, OutputMode mode, bool headers) {
  std::string out;
  switch (mode) {
    case OutputMode::Table: {
      // Trailing cells are not padded: an empty last column leaves no spaces behind.
      const auto w = widths(t, headers);
      auto trimmed = [](std::string s) {  // s ends with "\n"
        const std::size_t end = s.find_last_not_of(" \n");
        return s.substr(0, end == std::string::npos ? 0 : end + 1) + "\n";
      };
      if (headers) out += trimmed(line(t.columns, w, "", "  ", "", false));
      for (const auto& row : t.rows) out += trimmed(line(row, w, "", "  ", "", false));
      return out;
    }
    case OutputMode::Box: {
      const auto w = widths(t, headers);
      out += rule(w, "\u250c", "\u252c", "\u2510");
      if (headers) {
        out += line(t.columns, w, "\u2502 ", " \u2502 ", " \u2502", true);
        out += rule(w, "\u251c", "\u253c", "\u2524");
      }
      for (const auto& row : t.rows) out += line(row, w, "\u2502 ", " \u2502 ", " \u2502", true);
      return out + rule(w, "\u2514", "\u2534", "\u2518");
    }
    case OutputMode::Markdown: {
      TextTable esc = t;
      for (auto& c : esc.columns) c = markdown_cell(c);
      for (auto& row : esc.rows)
        for (auto& c : row) c = markdown_cell(c);
      auto w = widths(esc, true);
      for (auto& x : w) x = std::max<std::size_t>(x, 3);
      if (headers) {
        out += line(esc.columns, w, "| ", " | ", " |", true);
        std::vector<std::string> dashes;
        for (std::size_t x : w) dashes.push_back(std::string(x, '-'));
        out += line(dashes, w, "| ", " | ", " |", true);
      }
      for (const auto& row : esc.rows) out += line(row, w, "| ", " | ", " |", true);
      return out;
    }
    case OutputMode::Csv:
    case OutputMode::Tsv: {
      const bool csv = mode == OutputMode::Csv;
      auto emit = [&](const std::vector<std::string>& cells) {
        for (std::size_t c = 0; c < cells.size(); ++c)
          out += (c ? (csv ? "," : "\t") : "") + (csv ? csv_cell(cells[c]) : tsv_cell(cells[c]));
        out += "\n";
      };
      if (headers) emit(t.columns);
      for (const auto& row : t.rows) emit(row);
      return out;
    }
    case OutputMode::Json: break;
  }
  throw std::invalid_argument("render_table: json is not a table mode");
}

}  // namespace fsg::ql
