#include "engine/labels/label_similarity.h"

#include "engine/labels/label_embeddings.h"
#include "engine/labels/label_files.h"
#include "engine/labels/label_phrase.h"
#include "engine/labels/label_text.h"
#include "engine/labels/wordnet.h"
#include "engine/labels/wordnet_isa.h"
#include "engine/labels/wordnet_relatedness.h"
#include "io/number_text.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <unordered_map>

namespace fsg {
namespace {

using namespace label_constants;


std::string join_words(const std::vector<std::string>& w) {
  std::string out;
  for (const auto& s : w) out += (out.empty() ? "" : " ") + s;
  return out;
}

bool contains(const std::vector<std::string>& sorted, const std::string& x) {
  return std::binary_search(sorted.begin(), sorted.end(), x);
}

// Keeps caches from growing without bound on endless free text.
constexpr std::size_t kMaxCachedPairs = 1u << 20;
constexpr std::size_t kMaxCachedLabels = 1u << 16;

}  // namespace

struct LabelSimilarity::Impl {
  std::shared_ptr<const WordNetNouns> wn;
  std::shared_ptr<const LabelEmbeddings> emb;
  std::string warning;

  mutable std::shared_mutex phrases_mu;
  mutable std::unordered_map<std::string, std::shared_ptr<const std::vector<LabelPhrase>>> phrases;
  mutable std::shared_mutex pairs_mu;
  mutable std::unordered_map<std::string, double> pairs;

  std::shared_ptr<const std::vector<LabelPhrase>> analyse(std::string_view label) const {
    const std::string key(label);
    {
      std::shared_lock<std::shared_mutex> lock(phrases_mu);
      if (auto it = phrases.find(key); it != phrases.end()) return it->second;
    }
    auto alts = std::make_shared<std::vector<LabelPhrase>>();
    for (const std::string& alt : labels::split_alternatives(label)) {
      try {
        alts->push_back(analyse_phrase(alt, wn.get()));
      } catch (const std::exception&) {
        alts->push_back(analyse_phrase(alt, nullptr));  // a corrupt WordNet entry: judge this one lexically
      }
    }
    std::unique_lock<std::shared_mutex> lock(phrases_mu);
    if (phrases.size() >= kMaxCachedLabels) phrases.clear();
    return phrases.emplace(key, std::move(alts)).first->second;
  }

  // Modifiers m and n agree when equal, or when WordNet puts them in one
  // synset that is the first domain sense of at least one ("tv" and
  // "television": television_receiver). Later-sense overlaps do not count.
  bool modifier_synonyms(const std::string& m, const std::string& n) const {
    if (!wn) return false;
    try {
      const std::string a = wn->morphy(m), b = wn->morphy(n);
      if (a.empty() || b.empty()) return false;
      const auto sa = domain_senses(*wn, a), sb = domain_senses(*wn, b);
      if (sa.empty() || sb.empty()) return false;
      return std::find(sb.begin(), sb.end(), sa.front()) != sb.end() ||
             std::find(sa.begin(), sa.end(), sb.front()) != sa.end();
    } catch (const std::exception&) {
      return false;
    }
  }

  // Is every modifier of `a` equal or synonymous to one of `b`? Records the synonym pairs used.
  bool covered(const std::vector<std::string>& a, const std::vector<std::string>& b,
               std::vector<std::string>& synonyms) const {
    for (const std::string& m : a) {
      if (std::binary_search(b.begin(), b.end(), m)) continue;
      const auto it = std::find_if(b.begin(), b.end(), [&](const std::string& n) { return modifier_synonyms(m, n); });
      if (it == b.end()) return false;
      synonyms.push_back(std::min(m, *it) + " ~ " + std::max(m, *it));
    }
    return true;
  }

  // Two single alternatives, without embeddings.
  LabelExplanation phrase_pair(const LabelPhrase& p, const LabelPhrase& q) const {
    if (p.text == q.text) return {1.0, "identical", "'" + p.text + "'"};
    if (p.head == q.head && p.modifiers == q.modifiers)
      return {1.0, "identical", "same head '" + p.head + "' and modifiers after normalisation"};
    // Modifier agreement: equal 1, one side narrowing kNarrowing, else kOtherModifiers;
    // the score is head relation x modifier agreement (so exactly these for the same head).
    // Between different heads only modifiers outside the WordNet lemmas count:
    // trash_bin already means what "trash" adds to "bin".
    const bool same_head = p.head == q.head;
    const auto& pm = same_head ? p.modifiers : p.free_modifiers;
    const auto& qm = same_head ? q.modifiers : q.free_modifiers;
    std::vector<std::string> synonyms;  // "tv ~ television"
    const bool p_in_q = covered(pm, qm, synonyms);
    const bool q_in_p = covered(qm, pm, synonyms);
    const double cap = (p_in_q && q_in_p) ? 1.0 : (p_in_q || q_in_p) ? kNarrowing : kOtherModifiers;
    std::vector<std::string> extra, unused;
    if (p_in_q != q_in_p)
      for (const std::string& m : p_in_q ? qm : pm)
        if (!covered({m}, p_in_q ? pm : qm, unused)) extra.push_back(m);
    std::string mods_text = (p_in_q && q_in_p)   ? "modifiers agree"
                            : (p_in_q || q_in_p) ? "'" + join_words(extra) + "' narrows"
                                                 : "different modifiers '" + join_words(pm) + "' / '" +
                                                       join_words(qm) + "'";
    if (!synonyms.empty()) {
      std::sort(synonyms.begin(), synonyms.end());
      synonyms.erase(std::unique(synonyms.begin(), synonyms.end()), synonyms.end());
      mods_text += " (WordNet synonyms: " + join_words(synonyms) + ")";
    }
    if (same_head) return {cap, "head noun", "same head '" + p.head + "'; " + mods_text};
    LabelExplanation head;
    if (wn && !p.concept.empty() && !q.concept.empty()) {
      try {
        const ConceptScore c = concept_similarity(*wn, p.concept, q.concept);
        head = {c.score, "wordnet", c.detail};
      } catch (const std::exception& e) {
        head = {kFallbackScale * labels::trigram_dice(p.head, q.head), "lexical fallback",
                std::string("WordNet entry unreadable (") + e.what() + "); trigram dice of the heads"};
      }
    } else {
      const double d = labels::trigram_dice(p.head, q.head);
      head = {kFallbackScale * d, "lexical fallback",
              "trigram dice of heads '" + p.head + "' and '" + q.head + "' " + io::fixed(d, 3) + " x " + io::fixed(kFallbackScale, 3) +
                  (wn ? " (not in WordNet)" : "")};
    }
    if (cap < 1.0) {
      head.detail += "; x " + io::fixed(cap, 3) + " for modifiers: " + mods_text;
      head.score *= cap;
    }
    return head;
  }

  // Two alternatives, embeddings first.
  LabelExplanation alt_pair(const LabelPhrase& p, const LabelPhrase& q) const {
    if (emb && p.text != q.text)
      if (const auto c = emb->cosine(p.text, q.text))
        return {*c, "embedding", "cosine of '" + p.text + "' and '" + q.text + "' in " + emb->source()};
    return phrase_pair(p, q);
  }

  // Directional match of one alternative of a term against one of a label.
  LabelMatch phrase_match(const LabelPhrase& t, const LabelPhrase& l) const {
    if (t.text == l.text) return {true, 1.0, {}, "identical", "'" + t.text + "'"};
    const bool same_head = t.head == l.head;
    LabelMatch head{true, 0.0, {}, "same head", "same head '" + t.head + "'"};
    if (!same_head) {
      // "switch" vs "switch panel", "door" vs "door handle": the head decides.
      const bool names_a_modifier = contains(l.modifiers, t.head) || contains(l.modifiers, t.surface_head) ||
                                    contains(l.modifiers, t.text);
      if (names_a_modifier && !l.lexicalised)
        return {false, 0.0, {}, "same head", "'" + t.text + "' names a modifier of '" + l.text + "', whose head is '" +
                                                 l.head + "'"};
      if (const auto c = emb ? emb->cosine(t.text, l.text) : std::nullopt) {
        // Vectors know no direction: the same concept when close enough.
        const bool close = *c >= kMatchThreshold;
        return {close, 0.0, {}, "embedding",
                "cosine of '" + t.text + "' and '" + l.text + "' " + io::fixed(*c, 3) + (close ? " >= " : " < ") +
                    io::fixed(kMatchThreshold, 3) + " (embeddings are not directional)"};
      }
      // The head nouns decide: "door handle" is a handle narrowed by "door",
      // although WordNet's doorhandle (= doorknob) is a kind of knob.
      if (!wn || t.concept.empty() || l.concept.empty())
        return {false, 0.0, {}, "same head",
                "different heads '" + t.head + "' and '" + l.head + "'" + (wn ? " (not both in WordNet)" : "")};
      IsA r;
      try {
        r = wordnet_is_a(*wn, l.head, t.head);
        if (!r.holds) {
          const IsA back = wordnet_is_a(*wn, t.head, l.head);
          if (back.holds) r.detail += "; the other way round: " + back.detail;
        }
      } catch (const std::exception& e) {
        return {false, 0.0, {}, "is-a", std::string("WordNet entry unreadable (") + e.what() + ")"};
      }
      if (!r.holds) return {false, 0.0, {}, r.rule, r.detail};
      head = {true, 0.0, {}, r.rule, r.detail};
    }
    // Modifiers: the label must have the term's (it may add its own: a narrower
    // kind). Between different heads only modifiers outside the lemmas count.
    const auto& tm = same_head ? t.modifiers : t.free_modifiers;
    const auto& lm = same_head ? l.modifiers : l.free_modifiers;
    std::vector<std::string> missing, extra, unused;
    for (const std::string& m : tm)
      if (!covered({m}, l.modifiers, unused)) missing.push_back(m);
    for (const std::string& m : lm)
      if (!covered({m}, tm, unused)) extra.push_back(m);
    if (missing.empty()) {
      if (!extra.empty()) head.detail += "; '" + join_words(extra) + "' narrows";
      return head;
    }
    if (!extra.empty())
      return {false, 0.0, {}, head.rule,
              head.detail + "; different modifiers '" + join_words(missing) + "' / '" + join_words(extra) + "'"};
    head.chain_modifiers = missing;
    head.detail += "; the label lacks '" + join_words(missing) + "': it matches a node with an ancestor matching it";
    return head;
  }

  LabelExplanation explain(std::string_view a, std::string_view b) const {
    const std::string na = normalize_label(a), nb = normalize_label(b);
    if (na.empty() || nb.empty()) return {0.0, "identical", "an empty label matches nothing"};
    if (na == nb) return {1.0, "identical", "'" + na + "'"};
    if (emb)
      if (const auto c = emb->cosine(a, b))
        return {*c, "embedding", "cosine of '" + na + "' and '" + nb + "' in " + emb->source()};
    const auto pa = analyse(a), pb = analyse(b);
    const bool several = pa->size() > 1 || pb->size() > 1;
    LabelExplanation best{-1.0, "", ""};
    for (const LabelPhrase& p : *pa)
      for (const LabelPhrase& q : *pb) {
        LabelExplanation e = alt_pair(p, q);
        // On a tie an identical alternative is the better reason to give.
        const bool better = e.score > best.score ||
                            (e.score == best.score && e.rule == "identical" && best.rule != "alternative");
        if (!better) continue;
        if (several) {
          if (e.rule == "identical") e.rule = "alternative";
          e.detail = "alternative '" + p.text + "' vs '" + q.text + "': " + e.detail;
        }
        best = std::move(e);
      }
    return best;
  }

  double similarity(std::string_view a, std::string_view b) const {
    if (b < a) std::swap(a, b);
    // One reused buffer per thread: a cached call allocates nothing.
    thread_local std::string key;
    key.assign(a);
    key += '\x1f';
    key.append(b);
    {
      std::shared_lock<std::shared_mutex> lock(pairs_mu);
      if (auto it = pairs.find(key); it != pairs.end()) return it->second;
    }
    const double s = std::clamp(explain(a, b).score, 0.0, 1.0);
    std::unique_lock<std::shared_mutex> lock(pairs_mu);
    if (pairs.size() >= kMaxCachedPairs) pairs.clear();
    pairs.emplace(key, s);
    return s;
  }
};

LabelSettings LabelSettings::from_environment() {
  LabelSettings s;
  if (const char* e = std::getenv("FSG_WORDNET_DIR"); e && *e) s.wordnet_dir = e;
  if (const char* e = std::getenv("FSG_LABEL_EMBEDDINGS"); e && *e) s.embeddings_file = e;
  if (const char* e = std::getenv("FSG_NO_WORDNET"); e && std::string(e) == "1") s.use_wordnet = false;
  return s;
}

LabelSimilarity::LabelSimilarity(std::shared_ptr<const WordNetNouns> wordnet,
                                 std::shared_ptr<const LabelEmbeddings> embeddings, std::string wordnet_warning)
    : impl_(std::make_unique<Impl>()) {
  impl_->wn = std::move(wordnet);
  impl_->emb = std::move(embeddings);
  impl_->warning = std::move(wordnet_warning);
}

LabelSimilarity::~LabelSimilarity() = default;

std::unique_ptr<LabelSimilarity> LabelSimilarity::create(const LabelSettings& settings, std::ostream* warnings,
                                                         std::shared_ptr<const LabelEmbeddings> embeddings) {
  std::shared_ptr<const WordNetNouns> wn;
  std::string warning;
  if (settings.use_wordnet) {
    const std::string dir = settings.wordnet_dir.empty() ? default_wordnet_dir() : settings.wordnet_dir;
    try {
      wn = load_wordnet(dir);
    } catch (const std::exception& e) {
      warning = std::string("fsg: warning: WordNet not loaded (") + e.what() +
                "); label similarity uses the lexical fallback (docs/labels.md)";
      if (warnings) *warnings << warning << "\n";
    }
  }
  std::shared_ptr<const LabelEmbeddings> emb = std::move(embeddings);
  if (!emb && !settings.embeddings_file.empty()) emb = load_label_embeddings(settings.embeddings_file);
  return std::make_unique<LabelSimilarity>(std::move(wn), std::move(emb), std::move(warning));
}

std::unique_ptr<LabelSimilarity> LabelSimilarity::lexical_fallback() {
  return std::make_unique<LabelSimilarity>(nullptr, nullptr);
}

const LabelSimilarity& LabelSimilarity::shared() {
  static const std::unique_ptr<LabelSimilarity> instance = [] {
    LabelSettings s = LabelSettings::from_environment();
    try {
      return create(s, &std::cerr);
    } catch (const std::exception& e) {
      std::cerr << "fsg: warning: label embeddings not loaded (" << e.what() << "); ignoring FSG_LABEL_EMBEDDINGS\n";
      s.embeddings_file.clear();
      return create(s, &std::cerr);
    }
  }();
  return *instance;
}

double LabelSimilarity::similarity(std::string_view a, std::string_view b) const { return impl_->similarity(a, b); }

LabelExplanation LabelSimilarity::explain(std::string_view a, std::string_view b) const {
  LabelExplanation e = impl_->explain(a, b);
  e.score = std::clamp(e.score, 0.0, 1.0);
  return e;
}

LabelMatch LabelSimilarity::match(std::string_view term, std::string_view label) const {
  const std::string nt = normalize_label(term), nl = normalize_label(label);
  if (nt.empty() || nl.empty()) return {false, 0.0, {}, "identical", "an empty label matches nothing"};
  if (nt == nl) return {true, 1.0, {}, "identical", "'" + nt + "'"};
  const auto ts = impl_->analyse(term), ls = impl_->analyse(label);
  const bool several = ts->size() > 1 || ls->size() > 1;
  // Best: a full match, else the conditional one with the fewest modifiers left.
  std::optional<LabelMatch> best;
  std::string why_not;
  for (const LabelPhrase& t : *ts)
    for (const LabelPhrase& l : *ls) {
      LabelMatch m = impl_->phrase_match(t, l);
      if (several) m.detail = "alternative '" + t.text + "' vs '" + l.text + "': " + m.detail;
      if (!m.matched) {
        why_not += (why_not.empty() ? "" : "; ") + m.detail;
        if (!best) best = m;
        continue;
      }
      if (m.rule == "identical") m.rule = "alternative", m.score = 1.0;
      // Fewer conditions first, then an identical alternative (score 1) first.
      const auto rank = [](const LabelMatch& x) { return std::make_pair(x.chain_modifiers.size(), -x.score); };
      if (!best || !best->matched || rank(m) < rank(*best)) best = m;
    }
  if (!best->matched) {
    best->detail = why_not;
    return *best;
  }
  // A match scores its similarity, and never less than the threshold
  // (a head-noun or is-a match can score lower on the relatedness measure).
  if (best->score < 1.0) best->score = std::max(similarity(term, label), kMatchThreshold);
  return *best;
}

bool LabelSimilarity::matches(std::string_view term, std::string_view label) const {
  const LabelMatch m = match(term, label);
  return m.matched && m.chain_modifiers.empty();
}

std::vector<std::pair<std::string, double>> LabelSimilarity::top_k(std::string_view label,
                                                                   const std::vector<std::string>& vocabulary,
                                                                   std::size_t k) const {
  struct Row {
    std::size_t index;
    double score;
    bool exact;         // spelled exactly like `label`
    bool shares_words;  // has an alternative with the same normalised words
  };
  const auto alternatives = [](std::string_view l) {
    std::vector<std::string> out;
    const std::string n = normalize_label(l);
    for (std::size_t start = 0; start <= n.size();) {
      const std::size_t end = std::min(n.find(" / ", start), n.size());
      out.push_back(n.substr(start, end - start));
      start = end + 3;
    }
    return out;
  };
  const auto mine = alternatives(label);
  std::vector<Row> rows;
  rows.reserve(vocabulary.size());
  for (std::size_t i = 0; i < vocabulary.size(); ++i) {
    const auto theirs = alternatives(vocabulary[i]);
    const bool shares = std::any_of(theirs.begin(), theirs.end(), [&](const std::string& t) {
      return std::find(mine.begin(), mine.end(), t) != mine.end();
    });
    rows.push_back({i, similarity(label, vocabulary[i]), vocabulary[i] == label, shares});
  }
  // Ties: the exact spelling, then a shared alternative (stronger evidence than
  // a synonym at the same score), then vocabulary order.
  std::stable_sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) {
    if (x.score != y.score) return x.score > y.score;
    if (x.exact != y.exact) return x.exact;
    return x.shares_words && !y.shares_words;
  });
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t i = 0; i < rows.size() && i < k; ++i) out.emplace_back(vocabulary[rows[i].index], rows[i].score);
  return out;
}

bool LabelSimilarity::in_top_k(std::string_view label, std::string_view target,
                               const std::vector<std::string>& vocabulary, std::size_t k) const {
  if (k == 0) return false;
  const double t = similarity(label, target);
  std::size_t higher = 0;
  for (const std::string& v : vocabulary)
    if (similarity(label, v) > t) ++higher;
  return higher < k;
}

bool LabelSimilarity::vocabulary_hit(std::string_view label, std::string_view target,
                                     const std::vector<std::string>& vocabulary, std::size_t k,
                                     double threshold) const {
  return similarity(label, target) > threshold || in_top_k(label, target, vocabulary, k);
}

std::string LabelSimilarity::name() const {
  std::string base = impl_->wn ? "wordnet-3.0 wu-palmer + head noun" : "lexical fallback (trigram dice) + head noun";
  if (impl_->emb) return "embeddings:" + impl_->emb->source() + " (cosine; uncovered labels: " + base + ")";
  return base;
}

bool LabelSimilarity::has_wordnet() const { return impl_->wn != nullptr; }
bool LabelSimilarity::has_embeddings() const { return impl_->emb != nullptr; }
const std::string& LabelSimilarity::wordnet_warning() const { return impl_->warning; }

}  // namespace fsg
