// Open-vocabulary label similarity shared by node association (the J term),
// query label matching and the evaluation's top-k label hits. The measure,
// its constants and the thresholds are explained in docs/labels.md.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fsg {

class WordNetNouns;
class LabelEmbeddings;

// Why two labels got their score. rule: "identical", "alternative", "head noun",
// "wordnet", "embedding" or "lexical fallback".
struct LabelExplanation {
  double score;
  std::string rule;
  std::string detail;
};

// Query-side matching (directional): does a node label satisfy a query term?
struct LabelMatch {
  bool matched{false};  // the label names the term's concept or a more specific one
  double score{0.0};    // when matched: max(similarity, match threshold), 1 when identical; else 0
  // Modifiers of the term the label lacks ("oven" for term "oven door", label
  // "door"): the match holds only for a node with an ancestor that matches
  // each of them on its own (the query engine checks the graph).
  std::vector<std::string> chain_modifiers;
  std::string rule;    // "identical", "same head", "synonym", "is-a", "definition", "embedding"
  std::string detail;  // why (also why not)
};

// The constants of the measure (docs/labels.md explains each).
namespace label_constants {
constexpr double kMatchThreshold = 0.75;   // matches(): similarity >= this
constexpr double kNarrowing = 0.9;         // same head, one side adds modifiers ("drawer handle" vs "handle")
constexpr double kOtherModifiers = 0.8;    // same head, different modifiers ("door handle" vs "drawer handle")
constexpr double kWordNetScale = 0.8;      // distinct concepts: kWordNetScale * wu-palmer
constexpr double kDefinition = 0.8;        // one sense's definition is "a <the other> ..." (genus link)
constexpr double kSenseDecay = 0.85;       // weight of the i-th sense (0-based, artifacts first): decay^i
constexpr std::size_t kMaxSenses = 8;      // senses considered per word
constexpr double kFallbackScale = 0.8;     // lexical fallback: kFallbackScale * trigram dice of the heads
}  // namespace label_constants

struct LabelSettings {
  bool use_wordnet = true;
  std::string wordnet_dir;      // "" = default_wordnet_dir() ($FSG_WORDNET_DIR or /usr/share/wordnet)
  std::string embeddings_file;  // "" = none; else cosine of these vectors where both labels have one
  // FSG_WORDNET_DIR, FSG_LABEL_EMBEDDINGS (FSG_NO_WORDNET=1 forces the fallback).
  static LabelSettings from_environment();
};

class LabelSimilarity {
 public:
  // Process-wide instance from LabelSettings::from_environment(). WordNet that
  // cannot be read gives one warning line on stderr and the lexical fallback;
  // an unreadable embeddings file likewise warns and is ignored. Thread-safe.
  static const LabelSimilarity& shared();

  // Builds from settings. A WordNet problem writes one warning line to
  // `warnings` (when not null) and falls back; an embeddings file that cannot
  // be read or parsed throws std::runtime_error naming the file and line.
  // `embeddings`, when given, is used instead of settings.embeddings_file
  // (vectors a front end supplies in memory: LabelEmbeddings::from_pairs).
  static std::unique_ptr<LabelSimilarity> create(const LabelSettings& settings, std::ostream* warnings,
                                                 std::shared_ptr<const LabelEmbeddings> embeddings = nullptr);
  // The documented lexical fallback (no WordNet, no embeddings).
  static std::unique_ptr<LabelSimilarity> lexical_fallback();

  // wordnet == nullptr: the lexical fallback. embeddings may be null.
  explicit LabelSimilarity(std::shared_ptr<const WordNetNouns> wordnet,
                           std::shared_ptr<const LabelEmbeddings> embeddings = nullptr,
                           std::string wordnet_warning = "");
  ~LabelSimilarity();
  LabelSimilarity(const LabelSimilarity&) = delete;
  LabelSimilarity& operator=(const LabelSimilarity&) = delete;

  // In [0, 1], symmetric, cached (a repeated pair costs one hash lookup).
  double similarity(std::string_view a, std::string_view b) const;
  LabelExplanation explain(std::string_view a, std::string_view b) const;

  // Query-side matching, directional (docs/labels.md, "Query matching"): the
  // label matches the term when, for some alternative of each, its head names
  // the term's head concept or a narrower one (the same head word, or WordNet:
  // synonym, hypernym closure, definition genus of the main senses) and it has
  // the term's modifiers ("oven door" vs "cabinet door": no). A label that
  // only lacks some of them ("door" for "oven door") matches on condition
  // (LabelMatch::chain_modifiers). A full match is preferred to a conditional
  // one. Association and evaluation keep the symmetric similarity().
  LabelMatch match(std::string_view term, std::string_view label) const;
  // match() with no condition left.
  bool matches(std::string_view term, std::string_view label) const;
  double match_threshold() const { return label_constants::kMatchThreshold; }

  // The k most similar vocabulary entries, best first; ties put the entry
  // spelled exactly like `label` first, then entries sharing one of its
  // normalised alternatives, then vocabulary order.
  std::vector<std::pair<std::string, double>> top_k(std::string_view label, const std::vector<std::string>& vocabulary,
                                                    std::size_t k) const;
  // Evaluation helper: is `target` within the top k of `vocabulary` for
  // `label`? Tied scores share a rank: true when fewer than k entries score
  // strictly higher than `target` does.
  bool in_top_k(std::string_view label, std::string_view target, const std::vector<std::string>& vocabulary,
                std::size_t k) const;

  // The evaluation's label hit (method.md): `target` is within the top k of
  // `vocabulary` for `label` (in_top_k) or similarity(label, target) > threshold.
  // Nodes: k = 3, threshold 0.75; triplet endpoints: k = 5, threshold 0.70.
  bool vocabulary_hit(std::string_view label, std::string_view target, const std::vector<std::string>& vocabulary,
                      std::size_t k, double threshold) const;

  // Names the measure; every evaluation report prints it.
  std::string name() const;
  bool has_wordnet() const;
  bool has_embeddings() const;
  // Non-empty when WordNet was asked for but could not be loaded.
  const std::string& wordnet_warning() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::string normalize_label(std::string_view label);

}  // namespace fsg
