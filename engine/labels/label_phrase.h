// One alternative of a label, analysed into head and modifiers ("a modifier
// narrows, the head decides") and, when WordNet knows it, a WordNet lemma.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fsg {

class WordNetNouns;

struct LabelPhrase {
  std::string text;                    // normalize_text of the alternative
  std::vector<std::string> tokens;     // its words
  std::string surface_head;            // the head word as written ("nightstand", "doors")
  std::string head;                    // the head: a WordNet lemma, a compound's last part, or singularised word
  std::vector<std::string> modifiers;  // the other words (sorted, unique, without "of")
  std::vector<std::string> free_modifiers;  // those outside `concept` ("trash bin": none, trash_bin has it)
  std::string concept;                 // WordNet lemma the head resolves to ("" when unknown)
  bool lexicalised{false};             // WordNet knows the whole phrase as one lemma
};

// `alternative` must be one normalised alternative (labels::split_alternatives).
// With WordNet: the whole phrase is looked up first ("chest_of_drawers",
// "remote_control", and closed: "bath tub" -> bathtub); a lexicalised phrase keeps its own head only when WordNet
// confirms it ("doorknob" is-a knob: head knob; "remote control" is not a
// control: one atomic head). Otherwise the longest WordNet suffix that contains
// the head word ("kitchen cabinet" -> cabinet), and closed compounds WordNet
// lacks are split into known words ("nightstand" -> night + stand,
// "trashcan" -> trash_can). Without WordNet: the head word, singularised.
LabelPhrase analyse_phrase(std::string_view alternative, const WordNetNouns* wordnet);

}  // namespace fsg
