#include "cli/repl_completion.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace fsg::cli {
namespace {

const std::vector<std::string> kArrows = {"<-", "<<-", "->", "->>"};
// Predicates as they are typed (docs/query-language.md); two-word ones whole.
const std::vector<std::string> kPredicates = {"near",  "next to",  "on",      "in",      "inside",      "above",
                                              "below", "left of",  "right of", "nearest", "farthest from"};
const std::vector<std::string> kAttributes = {"p", "score", "seen", "points", "volume", "height", "x", "y", "z", "id"};
const std::vector<std::string> kComparisons = {"<", "<=", ">", ">=", "=", "!="};
const std::vector<std::string> kSelectorWords = {"top",   "bottom", "leftmost", "rightmost", "middle", "first",
                                                 "last",  "left",   "right",    "column",    "row",    "1st",
                                                 "2nd",   "3rd"};
const std::vector<std::string> kEdgeWords = {"part", "remote", "confirmed", "provisional", "any", "p"};
const std::vector<std::string> kStatements = {"find", "count", "explain", "show", "path"};
const std::vector<std::string> kModes = {"table", "box", "markdown", "csv", "tsv", "json"};

struct Token {
  enum Kind { Word, String, Number, NodeRef, Arrow, Punct } kind;
  std::string text;  // lower-case for words
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A rough lexer: enough to know where the cursor is (unterminated strings end the text).
std::vector<Token> lex(const std::string& s) {
  std::vector<Token> out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (std::isspace(c)) {
      ++i;
    } else if (c == '"' || c == '\'') {
      std::size_t j = i + 1;
      while (j < s.size() && s[j] != s[i]) j += s[j] == '\\' ? 2 : 1;
      out.push_back({Token::String, s.substr(i, j + 1 - i)});
      i = j + 1;
    } else if (c == '#') {
      std::size_t j = i + 1;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && !std::strchr("[](){},;", s[j])) ++j;
      out.push_back({Token::NodeRef, s.substr(i, j - i)});
      i = j;
    } else if (s.compare(i, 3, "<<-") == 0 || s.compare(i, 3, "->>") == 0) {
      out.push_back({Token::Arrow, s.substr(i, 3)});
      i += 3;
    } else if (s.compare(i, 2, "<-") == 0 || s.compare(i, 2, "->") == 0) {
      out.push_back({Token::Arrow, s.substr(i, 2)});
      i += 2;
    } else if (s.compare(i, 3, "\xE2\x86\x90") == 0 || s.compare(i, 3, "\xE2\x86\x92") == 0) {  // ← →
      out.push_back({Token::Arrow, s.substr(i, 3)});
      i += 3;
    } else if (std::isdigit(c) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
      out.push_back({Token::Number, s.substr(i, j - i)});
      i = j;
    } else if (std::isalpha(c) || c == '_' || c >= 0x80 || c == '.') {
      std::size_t j = i + 1;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' ||
                              static_cast<unsigned char>(s[j]) >= 0x80))
        ++j;
      out.push_back({Token::Word, lower(s.substr(i, j - i))});
      i = j;
    } else {
      std::size_t n = 1;
      if (i + 1 < s.size() && std::strchr("<>!=", s[i]) && s[i + 1] == '=') n = 2;
      out.push_back({Token::Punct, s.substr(i, n)});
      i += n;
    }
  }
  return out;
}

bool is(const Token& t, const char* text) { return (t.kind == Token::Word || t.kind == Token::Punct) && t.text == text; }

bool predicate_word(const std::string& w) {
  for (const char* p : {"near", "on", "in", "inside", "above", "below", "nearest", "to", "of", "from"})
    if (w == p) return true;
  return false;
}

std::vector<std::string> join(std::initializer_list<const std::vector<std::string>*> parts) {
  std::vector<std::string> out;
  for (const auto* p : parts) out.insert(out.end(), p->begin(), p->end());
  return out;
}

// A term may start here: a label, '*', '(' (a reference chain).
std::vector<std::string> term_start(const CompletionVocabulary& v) {
  std::vector<std::string> out = v.labels;
  out.push_back("*");
  return out;
}

}  // namespace

Completion complete_at(const std::string& before, const CompletionVocabulary& v) {
  // Only the statement being typed counts: the text after its last ';'.
  std::vector<Token> all = lex(before);
  std::vector<Token> t;
  for (const Token& k : all) {
    if (is(k, ";")) t.clear();
    else t.push_back(k);
  }
  if (t.empty()) {
    // The start of a line: a statement word, a bare query's first term, or a meta command.
    return {join({&kStatements, &v.labels, &v.meta_commands}), false};
  }
  // A meta command's argument.
  if (t[0].kind == Token::Word && t[0].text.size() > 1 && t[0].text[0] == '.') {
    if (t.size() > 1) return {};
    const std::string& m = t[0].text;
    if (m == ".mode") return {kModes, false};
    if (m == ".headers" || m == ".bail" || m == ".timer") return {{"on", "off"}, false};
    if (m == ".use" || m == ".schema" || m == ".labels") return {v.scenes, false};
    if (m == ".read" || m == ".output" || m == ".once") return {{}, true};
    return {};
  }
  // Open brackets: where the cursor is.
  std::vector<std::size_t> open;  // indices of unclosed [ { (
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (is(t[i], "[") || is(t[i], "{") || is(t[i], "(")) open.push_back(i);
    else if ((is(t[i], "]") || is(t[i], "}") || is(t[i], ")")) && !open.empty()) open.pop_back();
  }
  const Token& last = t.back();
  if (!open.empty() && is(t[open.back()], "{")) {  // {attribute op number, ...}
    if (is(last, "{") || is(last, ",") || is(last, "and")) return {kAttributes, false};
    if (last.kind == Token::Word) return {kComparisons, false};
    if (last.kind == Token::Number) return {{",", "and", "}"}, false};
    return {};
  }
  if (!open.empty() && is(t[open.back()], "[")) {
    const bool edge = open.back() > 0 && t[open.back() - 1].kind == Token::Arrow;  // <-[remote] ...
    if (edge) {
      if (is(last, "[") || is(last, ",")) return {kEdgeWords, false};
      if (last.kind == Token::Word) return {join({&kComparisons}), false};
      return {{",", "]"}, false};
    }
    if (is(last, "[")) return {kSelectorWords, false};
    if (is(last, "from")) return {{"top", "bottom", "left", "right"}, false};
    if (is(last, "top") || is(last, "bottom")) return {{"left", "right", "row", "]"}, false};
    if (last.kind == Token::Number) return {{"from", "]"}, false};
    return {{"]"}, false};
  }
  // Node references.
  if (t.size() == 1 && (is(last, "show") || is(last, "path"))) return {v.node_refs, false};
  // `in scene NAME`.
  if (is(last, "scene") && t.size() >= 2 && is(t[t.size() - 2], "in")) return {v.scenes, false};
  // Nothing follows a scene clause but the end.
  if (t.size() >= 3 && is(t[t.size() - 3], "in") && is(t[t.size() - 2], "scene")) return {};
  // A term comes next.
  if (last.kind == Token::Arrow || is(last, "find") || is(last, "count") || is(last, "of") || is(last, "(") ||
      is(last, "near") || is(last, "on") || is(last, "inside") || is(last, "above") || is(last, "below") ||
      is(last, "to") || is(last, "from")) {
    return {term_start(v), false};
  }
  if (is(last, "explain")) {
    std::vector<std::string> out = {"find", "count"};
    const auto more = term_start(v);
    out.insert(out.end(), more.begin(), more.end());
    return {out, false};
  }
  if (is(last, "in")) {  // a predicate, or the scene clause
    std::vector<std::string> out = {"scene"};
    const auto more = term_start(v);
    out.insert(out.end(), more.begin(), more.end());
    return {out, false};
  }
  if (is(last, "next") || is(last, "nearest")) {
    std::vector<std::string> out = {"to"};
    if (is(last, "nearest")) {
      const auto more = term_start(v);
      out.insert(out.end(), more.begin(), more.end());
    }
    return {out, false};
  }
  if (is(last, "farthest")) return {{"from"}, false};
  if (is(last, "left") || is(last, "right")) return {{"of"}, false};
  if (is(last, "and") || is(last, "or") || is(last, "not")) {
    std::vector<std::string> out = kPredicates;
    out.push_back("not");
    return {out, false};
  }
  // After a term: is it a predicate's reference (a predicate since the last arrow)?
  bool in_predicate = false;
  int depth = 0;  // selector and filter words ("2 from left") are no predicates
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (is(t[i], "[") || is(t[i], "{")) ++depth;
    else if (is(t[i], "]") || is(t[i], "}")) --depth;
    else if (depth > 0) continue;
    else if (t[i].kind == Token::Arrow) in_predicate = false;
    else if (t[i].kind == Token::Word && predicate_word(t[i].text)) in_predicate = true;
  }
  std::vector<std::string> out = kArrows;
  if (in_predicate) {
    out.insert(out.end(), {"and", "or"});
  } else {
    out.insert(out.end(), kPredicates.begin(), kPredicates.end());
    out.push_back("not");
  }
  if (std::find(out.begin(), out.end(), "in") == out.end()) out.push_back("in");
  return {out, false};
}

}  // namespace fsg::cli
