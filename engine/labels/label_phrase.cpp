#include "engine/labels/label_phrase.h"

#include "engine/labels/label_similarity.h"
#include "engine/labels/label_text.h"
#include "engine/labels/wordnet.h"

#include <algorithm>

namespace fsg {
namespace {

// sep '\0' joins without a separator.
std::string join(const std::vector<std::string>& toks, std::size_t from, std::size_t to, char sep) {
  std::string out;
  for (std::size_t i = from; i < to; ++i) {
    if (i > from && sep != '\0') out += sep;
    out += toks[i];
  }
  return out;
}

std::vector<std::uint32_t> first_senses(const WordNetNouns& wn, const std::string& lemma) {
  auto s = wn.senses(lemma);
  if (s.size() > label_constants::kMaxSenses) s.resize(label_constants::kMaxSenses);
  return s;
}

// Does WordNet place some sense of `whole` below some sense of `head`?
bool confirms_head(const WordNetNouns& wn, const std::string& whole, const std::string& head) {
  if (head.empty() || head == whole) return false;
  for (const std::uint32_t w : first_senses(wn, whole))
    for (const std::uint32_t h : first_senses(wn, head))
      if (w != h && wn.is_ancestor(h, w)) return true;
  return false;
}

bool has_artifact_sense(const WordNetNouns& wn, const std::string& lemma) {
  if (lemma.empty()) return false;
  for (const std::uint32_t s : first_senses(wn, lemma))
    if (wn.synset(s).lexfile == WordNetNouns::kArtifactLexfile) return true;
  return false;
}

// Labels name countable things: a plural reads as the plural of its singular
// ("drawers" -> drawer) before it reads as a plural-only lemma.
std::string lemma_of(const WordNetNouns& wn, const std::string& phrase) {
  std::string base = wn.base_form(phrase);
  return base.empty() ? wn.morphy(phrase) : base;
}

struct Split {
  std::string prefix, head, joined;  // joined: the "a_b" lemma when WordNet has it
};

// "nightstand" -> night + stand; "trashcan" -> trash_can. Longest known head first.
bool split_compound(const WordNetNouns& wn, const std::string& word, Split& out) {
  constexpr std::size_t kMinPart = 3;
  constexpr std::size_t kMaxWord = 32;  // longer is not a compound word; keeps splitting cheap
  if (word.size() < 2 * kMinPart || word.size() > kMaxWord) return false;
  for (std::size_t p = kMinPart; p + kMinPart <= word.size(); ++p) {
    const std::string prefix = word.substr(0, p), suffix = word.substr(p);
    const std::string joined = lemma_of(wn, prefix + "_" + suffix);
    if (!joined.empty()) {
      out = {prefix, "", joined};
      return true;
    }
    const std::string head = lemma_of(wn, suffix);
    if (!head.empty() && !wn.morphy(prefix).empty()) {
      out = {prefix, head, ""};
      return true;
    }
  }
  return false;
}

}  // namespace

LabelPhrase analyse_phrase(std::string_view alternative, const WordNetNouns* wordnet) {
  LabelPhrase p;
  p.text = std::string(alternative);
  p.tokens = labels::tokenize(alternative);
  if (p.tokens.empty()) return p;
  const std::size_t h = labels::head_index(p.tokens);
  const std::size_t n = p.tokens.size();
  p.surface_head = p.tokens[h];
  std::vector<std::string> mods;
  for (std::size_t i = 0; i < n; ++i)
    if (i != h && p.tokens[i] != "of") mods.push_back(p.tokens[i]);

  std::vector<std::string> absorbed;  // modifiers that are part of the WordNet lemma
  auto finish = [&]() {
    std::sort(mods.begin(), mods.end());
    mods.erase(std::unique(mods.begin(), mods.end()), mods.end());
    std::sort(absorbed.begin(), absorbed.end());
    std::set_difference(mods.begin(), mods.end(), absorbed.begin(), absorbed.end(),
                        std::back_inserter(p.free_modifiers));
    p.modifiers = std::move(mods);
    return p;
  };

  if (!wordnet) {
    p.head = labels::singular_heuristic(p.surface_head);
    return finish();
  }
  const WordNetNouns& wn = *wordnet;

  // A phrase WordNet knows as one lemma (from the whole, or from a suffix that
  // contains the head word). Words before the suffix are modifiers.
  // WordNet's multiword lemmas are short; looking up at most the last 8 words
  // keeps a pathological label linear.
  constexpr std::size_t kMaxLemmaWords = 8;
  for (std::size_t i = n > kMaxLemmaWords ? n - kMaxLemmaWords : 0; i <= h; ++i) {
    std::string lemma = lemma_of(wn, join(p.tokens, i, n, '_'));
    // Open and closed spellings of a compound are one word: "bath tub" is bathtub.
    if (lemma.empty() && n - i > 1) lemma = lemma_of(wn, join(p.tokens, i, n, '\0'));
    if (lemma.empty()) continue;
    // Domain prior: "kitchen cabinet" is WordNet's body of advisers only; a
    // multiword lemma with no artifact sense loses to a head word that has one.
    if (n - i > 1 && !has_artifact_sense(wn, lemma) && has_artifact_sense(wn, lemma_of(wn, p.tokens[h]))) continue;
    p.concept = lemma;
    p.lexicalised = (i == 0);
    mods.clear();
    for (std::size_t j = 0; j < i; ++j) mods.push_back(p.tokens[j]);
    const bool multiword = n - i > 1;
    const std::string word_head = lemma_of(wn, p.tokens[h]);
    Split split;
    if (multiword && confirms_head(wn, lemma, word_head)) {
      p.head = word_head;
      for (std::size_t j = i; j < n; ++j)
        if (j != h && p.tokens[j] != "of") mods.push_back(p.tokens[j]), absorbed.push_back(p.tokens[j]);
    } else if (!multiword && split_compound(wn, p.tokens[h], split) && !split.head.empty() &&
               confirms_head(wn, lemma, split.head)) {
      p.head = split.head;  // "doorknob": head knob, modifier door
      mods.push_back(split.prefix);
      absorbed.push_back(split.prefix);
    } else {
      p.head = lemma;  // atomic: "remote_control"
    }
    return finish();
  }

  // The head word is not in WordNet: a closed compound of known words?
  Split split;
  if (split_compound(wn, p.surface_head, split)) {
    if (!split.joined.empty()) {
      p.concept = p.head = split.joined;  // "trashcan" -> trash_can
      p.lexicalised = (n == 1);
    } else {
      p.concept = p.head = split.head;  // "nightstand" -> stand, narrowed by "night"
      mods.push_back(split.prefix);
    }
    return finish();
  }
  p.head = labels::singular_heuristic(p.surface_head);
  return finish();
}

}  // namespace fsg
