#include "engine/labels/wordnet_isa.h"

#include "engine/labels/label_similarity.h"
#include "engine/labels/wordnet.h"
#include "engine/labels/wordnet_relatedness.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>
#include <vector>

namespace fsg {
namespace {

using namespace label_constants;

// The hypernym path from `from` up to `to` ("kettle.n.01 -> pot.n.01"), empty
// when `to` is not an ancestor. Breadth first, so the path is a shortest one;
// bounded like WordNetNouns' own closure against corrupt files.
std::vector<std::uint32_t> hypernym_path(const WordNetNouns& wn, std::uint32_t from, std::uint32_t to) {
  std::unordered_map<std::uint32_t, std::uint32_t> parent{{from, from}};
  std::deque<std::uint32_t> todo{from};
  while (!todo.empty() && parent.size() < 512) {
    const std::uint32_t cur = todo.front();
    todo.pop_front();
    if (cur == to) {
      std::vector<std::uint32_t> path{to};
      for (std::uint32_t c = to; c != from;) path.push_back(c = parent.at(c));
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (const std::uint32_t h : wn.synset(cur).hypernyms)
      if (parent.emplace(h, cur).second) todo.push_back(h);
  }
  return {};
}

// Does a head of the genus name `lemma`? The genus "small room or cabinet" has
// the heads room and cabinet: its parts split at "or" / "and", each part's last
// words. (Any word of the genus would read "furniture holding one or more
// electric light bulbs", lamp.n.02, as a kind of light.)
bool genus_head_names(const std::vector<std::string>& genus, const std::string& lemma) {
  std::vector<std::string> words;
  for (std::size_t i = 0; i <= genus.size(); ++i) {
    if (i < genus.size() && genus[i] != "or" && genus[i] != "and") {
      words.push_back(genus[i]);
      continue;
    }
    if (!words.empty() && genus_names(words, lemma)) {
      std::string tail = lemma;
      std::replace(tail.begin(), tail.end(), '_', ' ');
      const std::size_t n = static_cast<std::size_t>(std::count(tail.begin(), tail.end(), ' ')) + 1;
      if (words.size() >= n && genus_names({words.end() - static_cast<std::ptrdiff_t>(n), words.end()}, lemma))
        return true;
    }
    words.clear();
  }
  return false;
}

// How many senses of each side can take part: decay^i >= threshold.
std::size_t usable(std::size_t n) {
  std::size_t k = 0;
  while (k < n && std::pow(kSenseDecay, static_cast<double>(k)) >= kMatchThreshold) ++k;
  return k;
}

}  // namespace

IsA wordnet_is_a(const WordNetNouns& wn, const std::string& specific, const std::string& general) {
  const auto ss = domain_senses(wn, specific), gs = domain_senses(wn, general);
  if (ss.empty() || gs.empty()) return {false, "is-a", "'" + (ss.empty() ? specific : general) + "' is not in WordNet"};
  // Synonyms: one synset for a sense pair weighing at least the threshold
  // (symmetric, so they match both ways).
  const std::size_t ns = usable(ss.size()), ng = usable(gs.size());
  for (std::size_t i = 0; i < ns; ++i)
    for (std::size_t j = 0; j < ng; ++j)
      if (ss[i] == gs[j] && std::pow(kSenseDecay, static_cast<double>(i + j)) >= kMatchThreshold)
        return {true, "synonym", "both name " + wn.synset_name(ss[i])};
  // A kind of: the label (specific) by its main sense; the term by any sense
  // weighing at least the threshold.
  const std::uint32_t s0 = ss.front();
  for (std::size_t j = 0; j < ng; ++j) {
    const auto path = hypernym_path(wn, s0, gs[j]);
    if (!path.empty()) {
      std::string chain;
      for (const std::uint32_t p : path) chain += (chain.empty() ? "" : " -> ") + wn.synset_name(p);
      return {true, "is-a", wn.synset_name(s0) + " is a kind of " + wn.synset_name(gs[j]) + " (" + chain + ")"};
    }
  }
  if (genus_head_names(definition_genus(wn, s0), general))
    return {true, "definition", wn.synset_name(s0) + " is defined as a kind of '" + general + "'"};
  return {false, "is-a", wn.synset_name(s0) + " (the main sense of '" + specific + "') is not a kind of '" + general + "'"};
}

}  // namespace fsg
