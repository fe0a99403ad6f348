#include "engine/labels/label_text.h"

#include <algorithm>
#include <set>

namespace fsg {
namespace labels {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// One alternative: lowercase, separators to spaces, collapse. Bytes >= 0x80
// (UTF-8) are kept as they are so non-ASCII labels still compare by identity.
std::string clean_alternative(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool pending_space = false;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    const bool keep = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c >= 0x80;
    if (c >= 'A' && c <= 'Z') {
      if (pending_space && !out.empty()) out += ' ';
      pending_space = false;
      out += static_cast<char>(c - 'A' + 'a');
    } else if (keep) {
      if (pending_space && !out.empty()) out += ' ';
      pending_space = false;
      out += ch;
    } else if (c == '\'') {
      // "men's" -> "mens": an apostrophe joins, it does not separate.
    } else {
      pending_space = true;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> split_alternatives(std::string_view label) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= label.size()) {
    const std::size_t slash = label.find('/', start);
    const std::size_t end = slash == std::string_view::npos ? label.size() : slash;
    std::string alt = clean_alternative(label.substr(start, end - start));
    if (!alt.empty() && std::find(out.begin(), out.end(), alt) == out.end()) out.push_back(std::move(alt));
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return out;
}

std::string normalize_text(std::string_view text) {
  std::string out;
  for (const std::string& alt : split_alternatives(text)) {
    if (!out.empty()) out += " / ";
    out += alt;
  }
  return out;
}

std::vector<std::string> tokenize(std::string_view normalized) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < normalized.size()) {
    while (i < normalized.size() && normalized[i] == ' ') ++i;
    std::size_t j = i;
    while (j < normalized.size() && normalized[j] != ' ') ++j;
    if (j > i) out.emplace_back(normalized.substr(i, j - i));
    i = j;
  }
  return out;
}

std::size_t head_index(const std::vector<std::string>& tokens) {
  for (std::size_t i = 1; i + 1 < tokens.size(); ++i)
    if (tokens[i] == "of") return i - 1;
  return tokens.size() - 1;
}

std::string singular_heuristic(std::string_view word) {
  std::string w(word);
  if (w.size() <= 3) return w;
  if (ends_with(w, "ies") && w.size() > 4) return w.substr(0, w.size() - 3) + "y";
  if (ends_with(w, "sses") || ends_with(w, "ches") || ends_with(w, "shes") || ends_with(w, "xes") ||
      ends_with(w, "zes"))
    return w.substr(0, w.size() - 2);
  if (ends_with(w, "ss") || ends_with(w, "us") || ends_with(w, "is")) return w;
  if (ends_with(w, "s")) return w.substr(0, w.size() - 1);
  return w;
}

double trigram_dice(std::string_view a, std::string_view b) {
  if (a == b) return 1.0;
  // Words are short; a pathological one is compared by its first kMaxChars.
  constexpr std::size_t kMaxChars = 64;
  a = a.substr(0, kMaxChars);
  b = b.substr(0, kMaxChars);
  auto grams = [](std::string_view s) {
    const std::string padded = " " + std::string(s) + " ";
    std::multiset<std::string> g;
    for (std::size_t i = 0; i + 3 <= padded.size(); ++i) g.insert(padded.substr(i, 3));
    return g;
  };
  const auto ga = grams(a), gb = grams(b);
  if (ga.empty() || gb.empty()) return 0.0;
  std::vector<std::string> common;
  std::set_intersection(ga.begin(), ga.end(), gb.begin(), gb.end(), std::back_inserter(common));
  return 2.0 * static_cast<double>(common.size()) / static_cast<double>(ga.size() + gb.size());
}

}  // namespace labels

std::string normalize_label(std::string_view label) {
  std::string out;
  std::vector<std::string> seen;
  for (const std::string& alt : labels::split_alternatives(label)) {
    std::vector<std::string> toks = labels::tokenize(alt);
    const std::size_t h = labels::head_index(toks);
    toks[h] = labels::singular_heuristic(toks[h]);
    std::string joined;
    for (const std::string& t : toks) joined += (joined.empty() ? "" : " ") + t;
    if (std::find(seen.begin(), seen.end(), joined) != seen.end()) continue;
    seen.push_back(joined);
    if (!out.empty()) out += " / ";
    out += joined;
  }
  return out;
}

}  // namespace fsg
