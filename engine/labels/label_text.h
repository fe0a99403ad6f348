// Pure text handling for free-text labels: normalisation, " / " alternatives,
// tokens, the head noun of a compound. No WordNet here (see wordnet.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fsg {

// Lowercase; "_" and "-" become spaces; other punctuation is dropped (except
// "/", which separates alternatives); whitespace collapsed; alternatives
// re-joined with " / " (empty and repeated ones dropped, order kept); the head
// token of each alternative singularised by the heuristic rules of
// labels::singular_heuristic. "Chest-of-Drawers/ Dressers" -> "chest of drawers / dresser".
std::string normalize_label(std::string_view label);

namespace labels {

// normalize_label without the plural rule, for one alternative or a whole label.
std::string normalize_text(std::string_view text);

// The normalised (normalize_text) alternatives of a label, in order, without
// empty or repeated ones. "faucet / knob / handle" -> {faucet, knob, handle}.
std::vector<std::string> split_alternatives(std::string_view label);

// Space-separated tokens of normalised text.
std::vector<std::string> tokenize(std::string_view normalized);

// Index of the head token: English compounds are head-final ("drawer handle"
// -> handle), except "X of Y" where X heads ("chest of drawers" -> chest).
// Requires a non-empty token list.
std::size_t head_index(const std::vector<std::string>& tokens);

// English noun plural -> singular without a dictionary: -ies -> -y;
// -sses/-ches/-shes/-xes/-zes drop "es"; -ss/-us/-is and words of <= 3 letters
// stay; any other final -s is dropped. ("doors" -> door, "batteries" -> battery).
std::string singular_heuristic(std::string_view word);

// Dice coefficient of the character trigrams of " a " and " b " (padded), in
// [0, 1]; words longer than 64 bytes are compared by their first 64.
double trigram_dice(std::string_view a, std::string_view b);

}  // namespace labels
}  // namespace fsg
