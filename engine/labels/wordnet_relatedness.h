// Similarity of two WordNet noun lemmas: Wu-Palmer over domain-weighted
// senses, plus the definition (genus) link. docs/labels.md explains why.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fsg {

class WordNetNouns;

struct ConceptScore {
  double score{0.0};
  std::string detail;  // which senses, and why: synonyms, LCS and wu-palmer, or definition
};

// Senses of `lemma` for this domain: WordNet's order, but noun.artifact senses
// first (labels name man-made things in indoor scenes), at most kMaxSenses.
std::vector<std::uint32_t> domain_senses(const WordNetNouns& wn, const std::string& lemma);

// The genus of a synset's definition: its first words up to the differentia
// ("a small room (or recess) or cabinet used for storage space" -> small room or
// cabinet), singularised, "piece of"/"kind of"/"type of" skipped.
std::vector<std::string> definition_genus(const WordNetNouns& wn, std::uint32_t synset);

// Does the genus contain the words of `lemma` ("cabinet", "chest_of_drawers") in a row?
bool genus_names(const std::vector<std::string>& genus, const std::string& lemma);

// max over sense pairs (i, j) of decay^(i+j) times: 1 for a shared synset;
// kWordNetScale * wu-palmer otherwise; kDefinition when the definition genus
// of one sense names the other lemma.
ConceptScore concept_similarity(const WordNetNouns& wn, const std::string& a, const std::string& b);

}  // namespace fsg
