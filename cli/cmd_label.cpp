// `fsg label sim|top|match`: shows what the label similarity believes
// (docs/labels.md), so people can see and tune it.
#include "cli/command.h"
#include "cli/common.h"
#include "engine/labels/label_embeddings.h"
#include "engine/labels/label_similarity.h"
#include "io/number_text.h"
#include "storage/interchange/hhofg_map.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fsg::cli {
namespace {

using nlohmann::json;

std::string fmt(double x) { return io::fixed(x, 3); }

// The measure the flags ask for: --embeddings FILE, --no-wordnet, else the
// process-wide one (which honours FSG_WORDNET_DIR / FSG_LABEL_EMBEDDINGS).
// FILE may also be the seed paper's map folder: its nodes' CLIP features,
// averaged per label (read_hhofg_label_embeddings), are the vectors.
const LabelSimilarity& measure_for(const Args& a, std::unique_ptr<LabelSimilarity>& owned) {
  if (!a.has("embeddings") && !a.has("no-wordnet")) return LabelSimilarity::shared();
  LabelSettings s = LabelSettings::from_environment();
  if (a.has("no-wordnet")) s.use_wordnet = false;
  std::shared_ptr<const LabelEmbeddings> vectors;
  if (auto e = a.value("embeddings")) {
    if (is_hhofg_map(*e))
      vectors = std::make_shared<const LabelEmbeddings>(LabelEmbeddings::from_pairs(read_hhofg_label_embeddings(*e), *e));
    else
      s.embeddings_file = *e;
  }
  owned = LabelSimilarity::create(s, &std::cerr, vectors);
  return *owned;
}

std::vector<std::string> read_vocabulary(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read vocabulary '" + path + "'");
  json j;
  try {
    j = json::parse(f);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_array()) throw std::runtime_error(path + ": expected a JSON array of label strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string()) throw std::runtime_error(path + ": element " + std::to_string(i) + " is not a string");
    out.push_back(j[i].get<std::string>());
  }
  return out;
}

void need(const Args& a, std::size_t n, const std::string& usage) {
  if (a.positionals().size() != n) throw UsageError("fsg label: usage: fsg label " + usage);
}

int run_sim(const Args& a, const LabelSimilarity& m) {
  need(a, 3, "sim A B [--json]");
  const std::string& x = a.positional(1);
  const std::string& y = a.positional(2);
  const LabelExplanation e = m.explain(x, y);
  if (a.has("json")) {
    print_json({{"a", x},
                {"b", y},
                {"normalized", {normalize_label(x), normalize_label(y)}},
                {"score", e.score},
                {"rule", e.rule},
                {"detail", e.detail},
                {"matches", m.matches(x, y)},
                {"match_threshold", m.match_threshold()},
                {"measure", m.name()}});
    return kExitOk;
  }
  std::cout << fmt(e.score) << "  " << e.rule << "\n  " << e.detail << "\n  measure: " << m.name() << "\n";
  return kExitOk;
}

// The directional query decision (docs/labels.md, "Query matching").
int run_match(const Args& a, const LabelSimilarity& m) {
  need(a, 3, "match TERM LABEL [--json]");
  const std::string& term = a.positional(1);
  const std::string& label = a.positional(2);
  const LabelMatch r = m.match(term, label);
  std::string chain;
  for (const std::string& w : r.chain_modifiers) chain += (chain.empty() ? "'" : ", '") + w + "'";
  if (a.has("json")) {
    print_json({{"term", term},
                {"label", label},
                {"matches", r.matched && r.chain_modifiers.empty()},
                {"chain_modifiers", r.chain_modifiers},
                {"score", r.score},
                {"rule", r.rule},
                {"detail", r.detail},
                {"similarity", m.similarity(term, label)},
                {"match_threshold", m.match_threshold()},
                {"measure", m.name()}});
    return kExitOk;
  }
  if (!r.matched)
    std::cout << "no match  (" << r.rule << ")\n";
  else if (!r.chain_modifiers.empty())
    std::cout << "match if an ancestor of the node matches " << chain << "  (" << fmt(r.score) << " " << r.rule << ")\n";
  else
    std::cout << "match  (" << fmt(r.score) << " " << r.rule << ")\n";
  std::cout << "  " << r.detail << "\n";
  if (r.matched && r.score < 1.0)
    std::cout << "  score: max(similarity " << fmt(m.similarity(term, label)) << ", threshold " << fmt(m.match_threshold())
              << ")\n";
  std::cout << "  measure: " << m.name() << "\n";
  return kExitOk;
}

int run_top(const Args& a, const LabelSimilarity& m) {
  need(a, 3, "top VOCAB.json LABEL [-k K] [--json]");
  const long long k = a.int_or("k", 3);
  if (k < 1) throw UsageError("fsg label: -k must be at least 1");
  const auto vocab = read_vocabulary(a.positional(1));
  const std::string& label = a.positional(2);
  const auto top = m.top_k(label, vocab, static_cast<std::size_t>(k));
  if (a.has("json")) {
    json rows = json::array();
    for (std::size_t i = 0; i < top.size(); ++i) {
      const LabelExplanation e = m.explain(label, top[i].first);
      rows.push_back({{"rank", i + 1}, {"label", top[i].first}, {"score", top[i].second}, {"rule", e.rule},
                      {"detail", e.detail}});
    }
    print_json({{"label", label}, {"k", k}, {"measure", m.name()}, {"results", rows}});
    return kExitOk;
  }
  for (std::size_t i = 0; i < top.size(); ++i)
    std::cout << (i + 1 < 10 ? " " : "") << i + 1 << "  " << fmt(top[i].second) << "  " << top[i].first << "  ("
              << m.explain(label, top[i].first).rule << ")\n";
  std::cout << "measure: " << m.name() << "\n";
  return kExitOk;
}

}  // namespace

Command label_command() {
  CommandSpec spec{"label",
                   "sim A B | match TERM LABEL | top VOCAB.json LABEL [-k K] [--json]",
                   "Label semantics (docs/labels.md). sim: the symmetric similarity of two labels\n"
                   "and why (association, evaluation); match: does node label LABEL satisfy query\n"
                   "term TERM (directional: a kettle satisfies 'pot', a pot not 'kettle'), and why;\n"
                   "top: the K most similar labels of a JSON array of labels.",
                   {{"k", "K", "top: how many (default 3)", 'k'},
                    {"json", "", "print JSON"},
                    {"embeddings", "FILE", "use label embeddings from FILE, or the CLIP features of a reference map folder (cosine)"},
                    {"no-wordnet", "", "use the lexical fallback instead of WordNet"}},
                   1,
                   3};
  return {spec, [](const Args& a) {
            const std::string& sub = a.positional(0);
            if (sub != "sim" && sub != "top" && sub != "match")
              throw UsageError("fsg label: unknown subcommand '" + sub + "' (expected sim, match or top)");
            std::unique_ptr<LabelSimilarity> owned;
            const LabelSimilarity& m = measure_for(a, owned);
            if (sub == "sim") return run_sim(a, m);
            if (sub == "match") return run_match(a, m);
            return run_top(a, m);
          }};
}

}  // namespace fsg::cli
