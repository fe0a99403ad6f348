// The directional relation of two WordNet noun lemmas that query matching
// needs (docs/labels.md, "Query matching"): does `specific` name the concept
// of `general` or a narrower one? Asking for a pot is satisfied by a kettle
// (kettle.n.01 is a kind of pot.n.01), asking for a kettle is not satisfied by
// a pot.
#pragma once

#include <string>

namespace fsg {

class WordNetNouns;

struct IsA {
  bool holds{false};
  std::string rule;    // "synonym", "is-a" or "definition" when it holds
  std::string detail;  // the senses and the hypernym path, or why not
};

// Synonyms first: the two share a synset for a sense pair (i, j) (domain
// senses: artifacts first) whose weight kSenseDecay^(i+j) is at least
// kMatchThreshold (symmetric: tv / television both ways). Else `specific` (a
// node label's head) is judged by its main sense, its first domain sense (a
// knob is first a knob, not knob.n.02 "a round handle"), and `general` (the
// query term's head) by each sense j with kSenseDecay^j >= kMatchThreshold
// (its first two): it holds when the main sense has that sense among its
// hypernym ancestors ("is-a"), or its definition genus has a head naming the
// general lemma ("definition": cupboard.n.01 is "a small room or cabinet", so
// a cupboard is a kind of cabinet; a cabinet is not a kind of cupboard).
IsA wordnet_is_a(const WordNetNouns& wn, const std::string& specific, const std::string& general);

}  // namespace fsg
