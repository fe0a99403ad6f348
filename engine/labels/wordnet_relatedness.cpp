#include "engine/labels/wordnet_relatedness.h"

#include "engine/labels/label_similarity.h"
#include "engine/labels/label_text.h"
#include "engine/labels/wordnet.h"
#include "io/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fsg {
namespace {


std::vector<std::string> lemma_words(const std::string& lemma) {
  std::string spaced = lemma;
  std::replace(spaced.begin(), spaced.end(), '_', ' ');
  return labels::tokenize(spaced);
}

}  // namespace

bool genus_names(const std::vector<std::string>& genus, const std::string& lemma) {
  const auto words = lemma_words(lemma);
  if (words.empty() || words.size() > genus.size()) return false;
  for (std::size_t i = 0; i + words.size() <= genus.size(); ++i)
    if (std::equal(words.begin(), words.end(), genus.begin() + static_cast<std::ptrdiff_t>(i))) return true;
  return false;
}

std::vector<std::uint32_t> domain_senses(const WordNetNouns& wn, const std::string& lemma) {
  std::vector<std::uint32_t> all = wn.senses(lemma);
  std::stable_partition(all.begin(), all.end(), [&](std::uint32_t s) {
    return wn.synset(s).lexfile == WordNetNouns::kArtifactLexfile;
  });
  if (all.size() > label_constants::kMaxSenses) all.resize(label_constants::kMaxSenses);
  return all;
}

std::vector<std::string> definition_genus(const WordNetNouns& wn, std::uint32_t synset) {
  const std::string& gloss = wn.synset(synset).gloss;
  // The definition ends at the first ';' or example quote; parentheses are asides.
  std::string def;
  int depth = 0;
  for (const char c : gloss) {
    if (c == ';' || c == '"') break;
    if (c == '(') ++depth;
    else if (c == ')') depth = std::max(0, depth - 1);
    else if (depth == 0) def += c;
  }
  static const char* const kDeterminers[] = {"a", "an", "the", "any", "one", "some", "either"};
  static const char* const kStops[] = {"for", "that", "which", "who", "whose", "where", "when", "used", "with",
                                       "consisting", "in", "on", "at", "to", "from", "by", "designed", "having",
                                       "made", "containing", "resembling", "serving", "providing", "usually",
                                       "often", "especially", "typically", "as", "like", "into", "through"};
  static const char* const kOfNouns[] = {"piece", "kind", "type", "sort", "form", "variety", "article", "item"};
  auto in = [](const std::string& w, const auto& list) {
    return std::any_of(std::begin(list), std::end(list), [&](const char* s) { return w == s; });
  };
  const auto words = labels::tokenize(labels::normalize_text(def));
  std::vector<std::string> genus;
  std::size_t i = 0;
  while (i < words.size() && in(words[i], kDeterminers)) ++i;
  for (; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "of") {
      // "a piece of furniture": the genus is what follows.
      if (!genus.empty() && in(genus.back(), kOfNouns)) {
        genus.clear();
        continue;
      }
      break;
    }
    if (in(w, kStops)) break;
    if (in(w, kDeterminers)) continue;
    genus.push_back(labels::singular_heuristic(w));
  }
  return genus;
}

ConceptScore concept_similarity(const WordNetNouns& wn, const std::string& a, const std::string& b) {
  using namespace label_constants;
  ConceptScore best;
  const auto sa = domain_senses(wn, a), sb = domain_senses(wn, b);
  const std::string a_word = labels::singular_heuristic(a), b_word = labels::singular_heuristic(b);
  for (std::size_t i = 0; i < sa.size(); ++i) {
    const double wi = std::pow(kSenseDecay, static_cast<double>(i));
    if (wi * 1.0 <= best.score) break;  // later senses can only score less
    for (std::size_t j = 0; j < sb.size(); ++j) {
      const double w = wi * std::pow(kSenseDecay, static_cast<double>(j));
      if (w <= best.score) break;
      if (sa[i] == sb[j]) {
        best = {w, "synonyms: both name " + wn.synset_name(sa[i]) + " (sense weight " + io::fixed(w, 3) + ")"};
        continue;
      }
      std::uint32_t lcs = 0;
      const double wup = wn.wu_palmer(sa[i], sb[j], &lcs);
      const double s = kWordNetScale * wup * w;
      if (s > best.score)
        best = {s, wn.synset_name(sa[i]) + " ~ " + wn.synset_name(sb[j]) + " via " + wn.synset_name(lcs) +
                       ": wu-palmer " + io::fixed(wup, 3) + " x " + io::fixed(kWordNetScale, 3) + " x sense weight " + io::fixed(w, 3)};
    }
  }
  // Definition links: "cupboard: a small room or cabinet used for storage".
  auto definition = [&](const std::vector<std::uint32_t>& senses, const std::string& other) {
    for (std::size_t i = 0; i < senses.size(); ++i) {
      const double s = kDefinition * std::pow(kSenseDecay, static_cast<double>(i));
      if (s <= best.score) break;
      if (genus_names(definition_genus(wn, senses[i]), other))
        best = {s, "definition: " + wn.synset_name(senses[i]) + " is defined as a kind of '" + other + "' x sense weight " +
                       io::fixed(s / kDefinition, 3)};
    }
  };
  definition(sa, b);
  definition(sb, a);
  return best;
}

}  // namespace fsg
