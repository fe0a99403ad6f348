#include "query/text_table.h"

#include "query/errors.h"

#include <algorithm>
#include <climits>
#include <cmath>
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

// The first `n` code points of s.
std::string utf8_prefix(const std::string& s, std::size_t n) {
  std::size_t i = 0, seen = 0;
  for (; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue;
    if (seen++ == n) break;
  }
  return s.substr(0, i);
}

std::string cut(const std::string& s, std::size_t width) {
  if (utf8_length(s) <= width) return s;
  return width <= 3 ? utf8_prefix(s, width) : utf8_prefix(s, width - 3) + "...";
}

// Printed width of a line with these column widths (Table: two spaces between
// columns; Box: "│ " + " │ " between + " │").
std::size_t line_width(const std::vector<std::size_t>& w, OutputMode mode) {
  std::size_t sum = 0;
  for (std::size_t x : w) sum += x;
  const std::size_t gaps = w.empty() ? 0 : w.size() - 1;
  return mode == OutputMode::Box ? sum + 3 * gaps + 4 : sum + 2 * gaps;
}

constexpr std::size_t kFloorWidth = 8;  // a cut column keeps at least this (or its header's width)
const std::string kElided = "...";

}  // namespace

TextTable fit_to_width(const TextTable& table, OutputMode mode, bool headers, std::size_t max_width) {
  if (max_width == 0 || (mode != OutputMode::Table && mode != OutputMode::Box) || table.columns.empty()) return table;
  if (line_width(widths(table, headers), mode) <= max_width) return table;
  TextTable t = table;  // with the compact forms
  for (std::size_t r = 0; r < t.rows.size() && r < t.compact.size(); ++r)
    for (std::size_t c = 0; c < t.rows[r].size() && c < t.compact[r].size(); ++c)
      if (!t.compact[r][c].empty()) t.rows[r][c] = t.compact[r][c];
  std::vector<std::size_t> natural = widths(t, headers);
  if (line_width(natural, mode) <= max_width) return t;
  const std::size_t n = t.columns.size();
  std::vector<std::size_t> floor(n);
  for (std::size_t c = 0; c < n; ++c)
    floor[c] = std::min(natural[c], std::max(kFloorWidth, headers ? utf8_length(t.columns[c]) : 0));
  // Leave out middle columns while even the floors do not fit.
  std::vector<bool> kept(n, true);
  std::size_t kept_count = n;
  auto layout = [&](const std::vector<std::size_t>& w) {  // kept columns' widths, "..." where some are left out
    std::vector<std::size_t> out;
    bool gap = false;
    for (std::size_t c = 0; c < n; ++c) {
      if (kept[c]) {
        if (gap) out.push_back(kElided.size());
        gap = false;
        out.push_back(w[c]);
      } else {
        gap = true;
      }
    }
    if (gap) out.push_back(kElided.size());
    return out;
  };
  auto priority = [&](std::size_t c) { return c < t.priority.size() ? t.priority[c] : 0; };
  auto leave_one_out = [&](bool only_below_top) {
    int lowest = INT_MAX, top = INT_MIN;
    for (std::size_t c = 0; c < n; ++c)
      if (kept[c]) lowest = std::min(lowest, priority(c)), top = std::max(top, priority(c));
    if (kept_count <= 1 || (only_below_top && lowest == top)) return false;
    std::size_t best = n;
    double best_d = 1e18;
    for (std::size_t c = 0; c < n; ++c) {
      if (!kept[c] || priority(c) != lowest) continue;
      const double d = std::abs(static_cast<double>(c) - (static_cast<double>(n) - 1) / 2);
      if (d <= best_d) best_d = d, best = c;
    }
    kept[best] = false;
    --kept_count;
    return true;
  };
  while (line_width(layout(natural), mode) > max_width && leave_one_out(true)) {
  }
  while (line_width(layout(floor), mode) > max_width && leave_one_out(false)) {
  }
  // Shrink the widest kept columns, one code point at a time, down to their floors.
  std::vector<std::size_t> w = natural;
  while (line_width(layout(w), mode) > max_width) {
    std::size_t widest = n;
    for (std::size_t c = 0; c < n; ++c)
      if (kept[c] && w[c] > floor[c] && (widest == n || w[c] > w[widest])) widest = c;
    if (widest == n) break;
    --w[widest];
  }
  if (kept_count == 1 && line_width(layout(w), mode) > max_width) {  // one column: cut it to the limit
    const std::size_t extra = line_width(layout(w), mode) - max_width;
    for (std::size_t c = 0; c < n; ++c)
      if (kept[c]) w[c] = std::max<std::size_t>(4, w[c] > extra ? w[c] - extra : 0);
  }
  TextTable out;
  auto fit_row = [&](const std::vector<std::string>& cells) {
    std::vector<std::string> row;
    bool gap = false;
    for (std::size_t c = 0; c < n; ++c) {
      if (!kept[c]) {
        gap = true;
        continue;
      }
      if (gap) row.push_back(kElided);
      gap = false;
      row.push_back(cut(cells[c], w[c]));
    }
    if (gap) row.push_back(kElided);
    return row;
  };
  out.columns = fit_row(t.columns);
  for (const auto& r : t.rows) out.rows.push_back(fit_row(r));
  return out;
}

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

std::string render_table(const TextTable& table, OutputMode mode, bool headers, std::size_t max_width) {
  const TextTable t = fit_to_width(table, mode, headers, max_width);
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
