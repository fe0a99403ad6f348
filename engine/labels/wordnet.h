// The WordNet 3.0 noun hierarchy, parsed from the text of index.noun,
// data.noun and noun.exc (the Princeton "wndb" format). Pure: the files are
// read (mapped) by label_files.h; this class only parses text.
//
// Load is cheap on purpose: the constructor only records where each
// index.noun line starts (the file is sorted, so lookups binary-search it) and
// keeps data.noun as one text whose byte offsets are the synset ids. A synset
// is parsed on first use and cached, so the 15 MB of data.noun are never read
// whole: mapped from the file, only the pages of the synsets used are touched.
// Thread-safe.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fsg {

class WordNetNouns {
 public:
  struct Synset {
    std::uint32_t offset{0};          // byte offset in data.noun: the synset id
    int lexfile{0};                   // lexicographer file; 6 = noun.artifact
    std::vector<std::string> words;   // lemmas, lowercase, "_" between words
    std::vector<std::uint32_t> hypernyms;  // "@" and "@i" pointers
    std::string gloss;                // definition and examples
  };
  static constexpr int kArtifactLexfile = 6;

  // Throws std::runtime_error naming the file and line when the text is not
  // WordNet (no index entries, or the first synset of data.noun does not parse).
  WordNetNouns(std::string index_noun, std::string data_noun, std::string noun_exc);
  // The same over text someone else holds (a mapped file): the three views
  // must stay valid as long as `owner` lives, which this object keeps.
  WordNetNouns(std::string_view index_noun, std::string_view data_noun, std::string_view noun_exc,
               std::shared_ptr<const void> owner);
  ~WordNetNouns();
  WordNetNouns(const WordNetNouns&) = delete;
  WordNetNouns& operator=(const WordNetNouns&) = delete;

  std::size_t lemma_count() const;

  // Synset offsets of an exact lemma ("chest_of_drawers"), WordNet's sense
  // order (most frequent first); empty when absent.
  std::vector<std::uint32_t> senses(std::string_view lemma) const;
  bool has(std::string_view lemma) const { return !senses(lemma).empty(); }

  // WordNet's morphy for nouns: the lemma itself, else an exception from
  // noun.exc, else the detachment rules (-s, -ses, -xes, -zes, -ches, -shes,
  // -men, -ies) applied to the last word; a form counts only if it is in the
  // index. "" when nothing is.
  std::string morphy(std::string_view lemma) const;
  // morphy without its first step: the base form of an inflected word even
  // when the inflected form is a lemma too ("drawers" -> drawer, although
  // WordNet also has drawers, the underwear). "" when there is none.
  std::string base_form(std::string_view lemma) const;

  // Throws std::runtime_error("data.noun: ...") when no synset starts there.
  const Synset& synset(std::uint32_t offset) const;

  // Shortest number of hypernym links from `offset` to a root, plus one (a
  // root has depth 1, as in NLTK).
  int depth(std::uint32_t offset) const;
  // True when `ancestor` is `offset` or reachable by hypernym links.
  bool is_ancestor(std::uint32_t ancestor, std::uint32_t offset) const;

  // Wu & Palmer (1994) in the form 2 d(c) / (len(a, c) + len(b, c) + 2 d(c)),
  // maximised over common ancestors c (this handles multiple inheritance).
  // 1 for the same synset, 0 when they share no ancestor. `lcs` receives c.
  double wu_palmer(std::uint32_t a, std::uint32_t b, std::uint32_t* lcs = nullptr) const;

  // "handle.n.01"-style name: first lemma and its position in that lemma's senses.
  std::string synset_name(std::uint32_t offset) const;

 private:
  struct State;
  void index_texts();  // both constructors: line starts, sorting, the first-entry checks
  std::unique_ptr<State> s_;
};

}  // namespace fsg
