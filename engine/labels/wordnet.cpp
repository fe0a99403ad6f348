#include "engine/labels/wordnet.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace fsg {

namespace {

std::string_view line_at(std::string_view text, std::size_t pos) {
  const std::size_t end = text.find('\n', pos);
  return text.substr(pos, (end == std::string_view::npos ? text.size() : end) - pos);
}

std::string_view first_field(std::string_view line) { return line.substr(0, line.find(' ')); }

// Space-separated fields of one line.
std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

template <typename T>
bool parse_number(std::string_view s, T& out, int base = 10) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out, base);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Lines of a wndb file that are entries (the license header lines start with a space).
std::vector<std::uint32_t> entry_line_starts(std::string_view text) {
  std::vector<std::uint32_t> starts;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (text[pos] != ' ' && text[pos] != '\n') starts.push_back(static_cast<std::uint32_t>(pos));
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  return starts;
}

// The three texts a WordNetNouns built from strings owns.
struct OwnedTexts {
  std::string index, data, exc;
};

}  // namespace

struct WordNetNouns::State {
  std::shared_ptr<const void> owner;  // keeps the texts below alive
  std::string_view index, data, exc;
  std::vector<std::uint32_t> index_lines;  // sorted by lemma
  std::vector<std::uint32_t> exc_lines;    // sorted by inflected form
  mutable std::mutex mu;
  mutable std::unordered_map<std::uint32_t, Synset> synsets;
  mutable std::unordered_map<std::uint32_t, std::vector<std::pair<std::uint32_t, int>>> ancestors;
  mutable std::unordered_map<std::uint32_t, int> depths;

  Synset parse_synset(std::uint32_t offset) const {
    auto fail = [&](const std::string& why) {
      return std::runtime_error("data.noun: synset at byte offset " + std::to_string(offset) + ": " + why);
    };
    if (offset >= data.size() || (offset > 0 && data[offset - 1] != '\n')) throw fail("no line starts there");
    const std::string_view line = line_at(data, offset);
    const std::size_t bar = line.find(" | ");
    const auto f = fields(line.substr(0, bar));
    Synset s;
    s.offset = offset;
    std::uint32_t own = 0;
    if (f.size() < 4 || !parse_number(f[0], own) || own != offset) throw fail("offset field does not match");
    if (!parse_number(f[1], s.lexfile)) throw fail("bad lexicographer file number");
    std::size_t wcnt = 0;
    if (!parse_number(f[3], wcnt, 16)) throw fail("bad word count");
    std::size_t p = 4;
    for (std::size_t i = 0; i < wcnt; ++i, p += 2) {
      if (p + 1 >= f.size()) throw fail("truncated word list");
      std::string w(f[p]);
      // Adjective markers such as "(a)" never occur on nouns, but strip them anyway.
      if (const auto paren = w.find('('); paren != std::string::npos) w.erase(paren);
      std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      s.words.push_back(std::move(w));
    }
    std::size_t pcnt = 0;
    if (p >= f.size() || !parse_number(f[p], pcnt)) throw fail("bad pointer count");
    ++p;
    for (std::size_t i = 0; i < pcnt; ++i, p += 4) {
      if (p + 3 >= f.size()) throw fail("truncated pointer list");
      std::uint32_t target = 0;
      if ((f[p] == "@" || f[p] == "@i") && f[p + 2] == "n" && parse_number(f[p + 1], target))
        s.hypernyms.push_back(target);
    }
    if (bar != std::string_view::npos) s.gloss = std::string(line.substr(bar + 3));
    while (!s.gloss.empty() && (s.gloss.back() == ' ' || s.gloss.back() == '\r')) s.gloss.pop_back();
    return s;
  }

  const Synset& get(std::uint32_t offset) const {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (auto it = synsets.find(offset); it != synsets.end()) return it->second;
    }
    Synset parsed = parse_synset(offset);
    std::lock_guard<std::mutex> lock(mu);
    // Nodes of an unordered_map never move, so the reference stays valid.
    return synsets.emplace(offset, std::move(parsed)).first->second;
  }

  // Every ancestor (itself included) with its shortest hypernym distance.
  std::vector<std::pair<std::uint32_t, int>> ancestors_of(std::uint32_t offset) const {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (auto it = ancestors.find(offset); it != ancestors.end()) return it->second;
    }
    std::vector<std::pair<std::uint32_t, int>> out{{offset, 0}};
    std::deque<std::pair<std::uint32_t, int>> todo{{offset, 0}};
    while (!todo.empty() && out.size() < 512) {  // 512: far above WordNet's real fan-in; guards corrupt files
      const auto [cur, dist] = todo.front();
      todo.pop_front();
      for (const std::uint32_t h : get(cur).hypernyms) {
        if (std::any_of(out.begin(), out.end(), [&](const auto& a) { return a.first == h; })) continue;
        out.emplace_back(h, dist + 1);  // breadth first: the first visit is the shortest
        todo.emplace_back(h, dist + 1);
      }
    }
    std::lock_guard<std::mutex> lock(mu);
    ancestors.emplace(offset, out);
    return out;
  }

  int depth_of(std::uint32_t offset) const {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (auto it = depths.find(offset); it != depths.end()) return it->second;
    }
    // Shortest path to a root: the nearest ancestor that has no hypernyms.
    int best = 1;
    for (const auto& [anc, dist] : ancestors_of(offset))
      if (get(anc).hypernyms.empty()) {
        best = dist + 1;
        break;  // ancestors_of is in breadth-first order
      }
    std::lock_guard<std::mutex> lock(mu);
    depths.emplace(offset, best);
    return best;
  }
};

WordNetNouns::WordNetNouns(std::string index_noun, std::string data_noun, std::string noun_exc)
    : s_(std::make_unique<State>()) {
  auto owned = std::make_shared<OwnedTexts>();
  owned->index = std::move(index_noun);
  owned->data = std::move(data_noun);
  owned->exc = std::move(noun_exc);
  s_->index = owned->index;
  s_->data = owned->data;
  s_->exc = owned->exc;
  s_->owner = std::move(owned);
  index_texts();
}

WordNetNouns::WordNetNouns(std::string_view index_noun, std::string_view data_noun, std::string_view noun_exc,
                           std::shared_ptr<const void> owner)
    : s_(std::make_unique<State>()) {
  s_->owner = std::move(owner);
  s_->index = index_noun;
  s_->data = data_noun;
  s_->exc = noun_exc;
  index_texts();
}

void WordNetNouns::index_texts() {
  s_->index_lines = entry_line_starts(s_->index);
  s_->exc_lines = entry_line_starts(s_->exc);
  if (s_->index_lines.empty()) throw std::runtime_error("index.noun: no entries");
  const auto by_lemma = [](const std::string_view* text) {
    return [text](std::uint32_t a, std::uint32_t b) {
      return first_field(line_at(*text, a)) < first_field(line_at(*text, b));
    };
  };
  // The Princeton files are byte-sorted already; sorting keeps lookups right
  // for any hand-made or re-sorted copy.
  if (!std::is_sorted(s_->index_lines.begin(), s_->index_lines.end(), by_lemma(&s_->index)))
    std::sort(s_->index_lines.begin(), s_->index_lines.end(), by_lemma(&s_->index));
  if (!std::is_sorted(s_->exc_lines.begin(), s_->exc_lines.end(), by_lemma(&s_->exc)))
    std::sort(s_->exc_lines.begin(), s_->exc_lines.end(), by_lemma(&s_->exc));
  // Validate the first entry of each file now, so a wrong directory fails at load.
  const auto first = fields(line_at(s_->index, s_->index_lines.front()));
  if (first.size() < 6 || first[1] != "n")
    throw std::runtime_error("index.noun: line at byte " + std::to_string(s_->index_lines.front()) +
                             " is not a noun index entry");
  const auto data_lines = entry_line_starts(s_->data.substr(0, std::min<std::size_t>(s_->data.size(), 65536)));
  if (data_lines.empty()) throw std::runtime_error("data.noun: no synsets");
  s_->parse_synset(data_lines.front());  // throws "data.noun: ..." when it is not WordNet
}

WordNetNouns::~WordNetNouns() = default;

std::size_t WordNetNouns::lemma_count() const { return s_->index_lines.size(); }

std::vector<std::uint32_t> WordNetNouns::senses(std::string_view lemma) const {
  const auto& text = s_->index;
  const auto it = std::lower_bound(s_->index_lines.begin(), s_->index_lines.end(), lemma,
                                   [&](std::uint32_t pos, std::string_view key) {
                                     return first_field(line_at(text, pos)) < key;
                                   });
  if (it == s_->index_lines.end()) return {};
  const auto f = fields(line_at(text, *it));
  if (f.empty() || f[0] != lemma) return {};
  // lemma pos synset_cnt p_cnt [ptr_symbol...] sense_cnt tagsense_cnt synset_offset...
  std::size_t synset_cnt = 0, p_cnt = 0;
  if (f.size() < 4 || !parse_number(f[2], synset_cnt) || !parse_number(f[3], p_cnt)) return {};
  const std::size_t first = 4 + p_cnt + 2;
  std::vector<std::uint32_t> out;
  for (std::size_t i = first; i < f.size() && out.size() < synset_cnt; ++i) {
    std::uint32_t off = 0;
    if (parse_number(f[i], off)) out.push_back(off);
  }
  return out;
}

std::string WordNetNouns::morphy(std::string_view lemma) const {
  if (lemma.empty()) return "";
  if (has(lemma)) return std::string(lemma);
  return base_form(lemma);
}

std::string WordNetNouns::base_form(std::string_view lemma) const {
  if (lemma.empty()) return "";
  const std::size_t us = lemma.rfind('_');
  const std::string prefix(us == std::string_view::npos ? "" : lemma.substr(0, us + 1));
  const std::string_view last = us == std::string_view::npos ? lemma : lemma.substr(us + 1);
  // noun.exc: "inflected base [base...]"
  const auto& exc = s_->exc;
  const auto it = std::lower_bound(s_->exc_lines.begin(), s_->exc_lines.end(), last,
                                   [&](std::uint32_t pos, std::string_view key) {
                                     return first_field(line_at(exc, pos)) < key;
                                   });
  if (it != s_->exc_lines.end()) {
    const auto f = fields(line_at(exc, *it));
    if (!f.empty() && f[0] == last)
      for (std::size_t i = 1; i < f.size(); ++i)
        if (has(prefix + std::string(f[i]))) return prefix + std::string(f[i]);
  }
  static const std::pair<std::string_view, std::string_view> rules[] = {
      {"s", ""}, {"ses", "s"}, {"xes", "x"}, {"zes", "z"}, {"ches", "ch"}, {"shes", "sh"}, {"men", "man"}, {"ies", "y"}};
  for (const auto& [suffix, repl] : rules) {
    if (last.size() < suffix.size() || last.substr(last.size() - suffix.size()) != suffix) continue;
    const std::string stem = std::string(last.substr(0, last.size() - suffix.size())) + std::string(repl);
    if (stem.empty()) continue;
    const std::string base = prefix + stem;
    if (has(base)) return base;
  }
  return "";
}

const WordNetNouns::Synset& WordNetNouns::synset(std::uint32_t offset) const { return s_->get(offset); }

int WordNetNouns::depth(std::uint32_t offset) const { return s_->depth_of(offset); }

bool WordNetNouns::is_ancestor(std::uint32_t ancestor, std::uint32_t offset) const {
  const auto anc = s_->ancestors_of(offset);
  return std::any_of(anc.begin(), anc.end(), [&](const auto& a) { return a.first == ancestor; });
}

double WordNetNouns::wu_palmer(std::uint32_t a, std::uint32_t b, std::uint32_t* lcs) const {
  if (a == b) {
    if (lcs) *lcs = a;
    return 1.0;
  }
  const auto aa = s_->ancestors_of(a);
  const auto bb = s_->ancestors_of(b);
  double best = 0.0;
  for (const auto& [ca, da] : aa)
    for (const auto& [cb, db] : bb) {
      if (ca != cb) continue;
      const double d = s_->depth_of(ca);
      const double score = 2.0 * d / (da + db + 2.0 * d);
      if (score > best) {
        best = score;
        if (lcs) *lcs = ca;
      }
    }
  return best;
}

std::string WordNetNouns::synset_name(std::uint32_t offset) const {
  const Synset& s = synset(offset);
  if (s.words.empty()) return std::to_string(offset);
  const auto all = senses(s.words.front());
  const auto pos = std::find(all.begin(), all.end(), offset);
  const std::size_t n = pos == all.end() ? 0 : static_cast<std::size_t>(pos - all.begin()) + 1;
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02zu", n);
  return s.words.front() + ".n." + buf;
}

}  // namespace fsg
