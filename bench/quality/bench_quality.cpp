// bench_quality SUITE_DIR [--config FILE] [--misses]: the full method and its three ablations
// on the simulator's benchmark suite (scripts/make-bench-suite.sh, issue-4
// suite: kitchen, bedroom, tabletop), printed as the paper's ablation tables:
// node recall O/C/U/tabletop/overall, triplet recall hierarchical/tabletop/
// overall, micro-averaged over the sequences, plus ingest speed. The ratio
// column's baseline is the full method in the same process.
//
// Each variant runs exactly what `fsg ingest SEQ [--ablation A]` runs
// (run_ingest into a fresh store), and each scene is scored exactly as
// `fsg eval DB --gt SEQ/gt.json` scores it (fsg_eval with the project's label
// similarity). --config FILE: engine settings (JSON, as `fsg ingest --config`)
// under every variant. --misses lists, per variant, the ground-truth edges whose
// matched child does not hang under the match of its parent.
// --fit-calibration FILE NAME: the full method only, in two passes over every
// suite given: with no calibration map, fitting the isotonic map of its
// P(exists) and candidate z pooled over them; then under that map, fitting
// the isotonic map of the answer probabilities of the rows of queries formed
// from the ground truth (a product of the mapped factors). Written to FILE as
// a "calibration" section named NAME (scripts/fit-calibration.sh runs it on
// the held-out suite).
#include "engine/eval/calibration.h"
#include "engine/eval/evaluation.h"
#include "engine/labels/label_similarity.h"
#include "fsg/query.h"
#include "query/eval/answer_samples.h"
#include "ingest/pipeline/ingest_run.h"
#include "storage/interchange/graph_json.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace fsg;
namespace fs = std::filesystem;

struct Sequence {
  std::string name;
  std::string dir;
  SceneGraph truth;
};

struct Variant {
  std::string name;
  EngineConfig config;
};

std::vector<Sequence> load_suite(const std::string& dir) {
  std::vector<Sequence> suite;
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a folder");
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const fs::path gt = e.path() / "gt.json";
    if (!e.is_directory() || !fs::exists(gt)) continue;
    std::vector<SceneGraph> graphs = read_graph_json_file(gt.string());
    if (graphs.size() != 1) throw std::runtime_error(gt.string() + ": expected one ground-truth scene");
    suite.push_back({e.path().filename().string(), e.path().string(), std::move(graphs.front())});
  }
  std::sort(suite.begin(), suite.end(), [](const Sequence& a, const Sequence& b) { return a.name < b.name; });
  if (suite.empty())
    throw std::runtime_error(dir + ": no sequence with a gt.json; make the suite with scripts/make-bench-suite.sh " + dir);
  return suite;
}

// Reads every file of the suite once, so that the first variant does not pay
// for a cold page cache and the speed ratios compare like with like.
void warm_page_cache(const std::vector<Sequence>& suite) {
  std::vector<char> buf(1 << 16);
  for (const Sequence& s : suite)
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(s.dir)) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path(), std::ios::binary);
      while (in.read(buf.data(), static_cast<std::streamsize>(buf.size()))) {
      }
    }
}

std::vector<Variant> variants(const EngineConfig& base) {
  std::vector<Variant> v(7, Variant{"", base});
  v[0].name = "full";
  v[1].name = "Assoc-OpenFG";
  v[1].config.ablation = Ablation::AssocOpenFG;
  v[2].name = "No-GO-Count";
  v[2].config.ablation = Ablation::NoGoCount;
  v[3].name = "2D-Hierarchy";
  v[3].config.ablation = Ablation::Hierarchy2D;
  // The project's extensions switched off one at a time (docs/method.md):
  // the paper's centroid gate instead of the node's visible part; no
  // reconciliation; and the paper's graph (neither, nothing tentative).
  v[4].name = "-visible";
  v[4].config.association.visible_centroid = VisibleCentroid::Never;
  v[5].name = "-reconcile";
  v[5].config.reconcile.enabled = false;
  v[6].name = "paper";
  v[6].config.association.visible_centroid = VisibleCentroid::Never;
  v[6].config.reconcile.enabled = false;
  v[6].config.existence.tentative_below = 0;
  return v;
}

// The node-matching view of a missed triplet: the triplet protocol matches
// triplets on its own, so this is a diagnostic, not the metric.
void print_misses(const Sequence& s, const SceneGraph& predicted, const eval::EvalReport& r) {
  std::map<NodeId, NodeId> match(r.node_matches.begin(), r.node_matches.end());
  std::map<NodeId, std::vector<NodeId>> parents;
  for (const Edge& e : predicted.edges) parents[e.child_id].push_back(e.parent_id);
  for (std::size_t t = 0; t < s.truth.edges.size(); ++t) {
    const Edge& e = s.truth.edges[t];
    const Node* child = s.truth.find_node(e.child_id);
    const Node* parent = s.truth.find_node(e.parent_id);
    const auto mc = match.find(e.child_id);
    const auto mp = match.find(e.parent_id);
    const bool triplet_hit = t < r.triplet_hits.size() && r.triplet_hits[t];
    std::string why;
    if (mc == match.end()) why = "child not matched";
    else if (mp == match.end()) why = "parent not matched";
    else {
      const std::vector<NodeId>& ps = parents[mc->second];
      if (std::find(ps.begin(), ps.end(), mp->second) != ps.end()) {
        if (triplet_hit) continue;
        why = "matched";
      } else {
        const Node* got = ps.empty() ? nullptr : predicted.find_node(ps.front());
        why = "predicted parent: " +
              (got ? "#" + std::to_string(got->id) + " " + got->label + " (" + to_string(got->role) + ")"
                   : std::string("none"));
      }
      why += " [#" + std::to_string(mc->second) + " <- #" + std::to_string(mp->second) + "]";
    }
    std::printf("    %-12s %s %lld <- %s %lld (%s): %s; triplet %s\n", s.name.c_str(),
                parent ? parent->label.c_str() : "?", static_cast<long long>(e.parent_id),
                child ? child->label.c_str() : "?", static_cast<long long>(e.child_id), to_string(e.kind),
                why.c_str(), triplet_hit ? "hit" : "MISSED");
  }
}

// The paper's overall triplet recall on FunGraph3D for the variants it reports
// (../shared/docs/method.md), printed beside the measured one.
std::string paper_triplets(const std::string& variant) {
  if (variant == "full") return "55.6";
  if (variant == "2D-Hierarchy") return "49.2";
  if (variant == "No-GO-Count") return "47.1";
  if (variant == "Assoc-OpenFG") return "40.9";
  return "";
}

// Per-sequence spread of a score: each sequence of a suite has its own seed, so
// the minimum and median over sequences say whether an average hides a bad seed.
struct Spread {
  std::vector<double> values;
  void add(double v) { values.push_back(v); }
  std::string text() const {
    if (values.empty()) return "-";
    std::vector<double> v = values;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
    char b[32];
    std::snprintf(b, sizeof b, "%.1f/%.1f", v.front(), median);
    return b;
  }
};

// One variant's scores over a suite: micro-averaged, and spread over sequences.
struct Scores {
  eval::EvalReport total;
  Spread precision, matched;
  void add(const eval::EvalReport& r) {
    eval::accumulate(total, r);
    precision.add(r.node_precision());
    if (r.matched_triplets.total > 0) matched.add(r.matched_triplets.percent());
  }
};

std::string ece(const std::vector<eval::CalibrationSample>& samples) {
  if (samples.empty()) return "-";
  char b[16];
  std::snprintf(b, sizeof b, "%.3f", eval::reliability(samples).expected_calibration_error);
  return b;
}

std::vector<CalibrationPoint> points(const std::vector<eval::CalibrationSample>& samples) {
  std::vector<CalibrationPoint> out;
  for (const eval::CalibrationSample& s : samples) out.push_back({s.probability, s.outcome});
  return out;
}

std::vector<eval::CalibrationSample> through(std::vector<eval::CalibrationSample> v, const CalibrationCurve& curve) {
  for (eval::CalibrationSample& s : v) s.probability = curve.apply(s.probability);
  return v;
}

// The map of P(exists) and z fitted on the model's own numbers (pass 1), with
// the pool's reliability before and after it (in-sample).
CalibrationConfig fit_factors(const std::string& name, const eval::CalibrationSamples& pool) {
  CalibrationConfig c;
  c.name = name;
  c.existence = fit_isotonic(points(pool.existence));
  c.edges = fit_isotonic(points(pool.edges));
  std::printf("\nfitted P(exists) and z on %zu and %zu samples: ECE %s/%s before, %s/%s after "
              "(in-sample; z mapped per entry)\n",
              pool.existence.size(), pool.edges.size(), ece(pool.existence).c_str(), ece(pool.edges).c_str(),
              ece(through(pool.existence, c.existence)).c_str(), ece(through(pool.edges, c.edges)).c_str());
  return c;
}

// The answer map fitted on the rows' probabilities under the factors' map (pass 2).
CalibrationConfig fit_answers(CalibrationConfig c, const eval::AnswerSamples& answers) {
  // Rows of chains only: a single term's probability is not mapped (the query
  // library maps chains of two or more terms); every sample here is one.
  c.answers = fit_isotonic(points(answers.rows));
  std::printf("fitted the answer map on %zu rows of %zu queries: ECE %s before, %s after (in-sample)\n",
              answers.rows.size(), answers.queries, ece(answers.rows).c_str(),
              ece(through(answers.rows, c.answers)).c_str());
  return c;
}

void write_fit(const std::string& file, const CalibrationConfig& c) {
  std::ofstream out(file);
  out << calibration_to_json(c) << "\n";
  if (!out) throw std::runtime_error(file + ": cannot write the fitted calibration");
  std::printf("written '%s' to %s (%zu + %zu + %zu knots)\n", c.name.c_str(), file.c_str(), c.existence.x.size(),
              c.edges.x.size(), c.answers.x.size());
}

std::string pct(const eval::Recall& r) {
  char b[16];
  if (r.total == 0) return "-";
  std::snprintf(b, sizeof b, "%.1f", r.percent());
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
    std::fprintf(stderr,
                 "usage: bench_quality SUITE_DIR... [--config FILE] [--misses] [--reliability] [--variant NAME]...\n"
                 "       [--fit-calibration FILE NAME]\n"
                 "(make SUITE_DIR with scripts/make-bench-suite.sh [--profile realistic])\n");
    return 2;
  }
  bool misses = false, reliability = false;
  std::string config_file, fit_file, fit_name;
  std::vector<std::string> only, suites;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--misses") == 0) misses = true;
    else if (std::strcmp(argv[i], "--reliability") == 0) reliability = true;
    else if (std::strcmp(argv[i], "--variant") == 0 && i + 1 < argc) only.push_back(argv[++i]);
    else if (std::strcmp(argv[i], "--config") == 0 && i + 1 < argc) config_file = argv[++i];
    else if (std::strcmp(argv[i], "--fit-calibration") == 0 && i + 2 < argc) {
      fit_file = argv[++i];
      fit_name = argv[++i];
    }
    else if (argv[i][0] != '-') suites.push_back(argv[i]);
    else {
      std::fprintf(stderr, "bench_quality: unknown argument '%s'\n", argv[i]);
      return 2;
    }
  }
  if (suites.empty()) {
    std::fprintf(stderr, "bench_quality: no SUITE_DIR given\n");
    return 2;
  }
  try {
    EngineConfig base;
    if (!config_file.empty()) {
      base = read_engine_config(config_file);
      std::printf("engine settings under every variant: %s\n", config_file.c_str());
    }
    const fs::path tmp = fs::temp_directory_path() / ("fsg-bench-quality-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    const LabelSimilarity& labels = LabelSimilarity::shared();
    // Every suite under every variant asked for; the full variant's samples
    // pooled into `pool` / `answer_pool` when given (--fit-calibration).
    const auto run_suites = [&](const EngineConfig& config, eval::CalibrationSamples* pool,
                                eval::AnswerSamples* answer_pool) {
    for (const std::string& suite_dir : suites) {
    const std::vector<Sequence> suite = load_suite(suite_dir);
    warm_page_cache(suite);
    std::printf("\nbench_quality: %zu sequences from %s; labels: %s\n", suite.size(), suite_dir.c_str(), labels.name().c_str());
    std::printf("\n%-14s | %5s %7s | %11s %12s | %6s %6s %6s %8s %7s | %6s %8s %7s %5s | %5s %5s %4s | %17s | %s\n",
                "method", "prec.", "matched", "prec.min/md", "match.min/md", "O", "C", "U", "tabletop", "overall", "hier.",
                "tabletop", "overall", "paper", "false", "w.par", "tent", "ECE ex/edge/ans", "ingest frames/s (vs full)");
    std::printf("---------------+---------------+--------------------------+-------------------------------------------+"
                "--------------------------------+-----------------+-------------------+--------------------\n");
    double full_fps = 0;
    const auto line = [](const std::string& name, const Scores& s, const std::string& calibration, const std::string& speed) {
      const eval::EvalReport& t = s.total;
      std::printf("%-14s | %5.1f %7s | %11s %12s | %6s %6s %6s %8s %7s | %6s %8s %7s %5s | %5zu %4.0f%% %4zu | %17s | %s\n",
                  name.c_str(), t.node_precision(), pct(t.matched_triplets).c_str(), s.precision.text().c_str(),
                  s.matched.text().c_str(), pct(t.objects).c_str(), pct(t.carriers).c_str(), pct(t.units).c_str(),
                  pct(t.tabletop_nodes).c_str(), pct(t.nodes_overall).c_str(), pct(t.hierarchical).c_str(),
                  pct(t.tabletop_triplets).c_str(), pct(t.triplets_overall).c_str(), paper_triplets(name).c_str(),
                  t.false_nodes, 100 * t.wrong_parent_rate(), t.tentative_nodes, calibration.c_str(), speed.c_str());
    };
    for (const Variant& v : variants(config)) {
      if (!only.empty() && std::find(only.begin(), only.end(), v.name) == only.end()) continue;
      const fs::path db = tmp / "quality.db";
      fs::remove(db);
      fs::remove(tmp / "quality.db-wal");
      fs::remove(tmp / "quality.db-shm");
      Store store = Store::open(db.string(), OpenOptions{OpenOptions::Mode::Create});
      Scores headline, with_tentative;
      eval::CalibrationSamples calibration;
      eval::AnswerSamples answers;
      std::size_t frames = 0;
      double seconds = 0;
      if (misses) std::printf("  %s misses:\n", v.name.c_str());
      for (const Sequence& s : suite) {
        IngestRunOptions o;
        o.sequence = s.dir;
        o.scene = s.name;
        o.config = v.config;
        const IngestSummary sum = run_ingest(store, o);
        frames += sum.frames_processed;
        seconds += sum.seconds;
        const SceneGraph predicted = store.read_scene_graph(sum.scene_id, false);
        eval::EvalSettings settings;
        const eval::EvalReport r = eval::evaluate(predicted, s.truth, labels, settings);
        if (misses) print_misses(s, predicted, r);
        headline.add(r);
        // Calibration asks about every stored probability, tentative nodes included.
        settings.include_tentative = true;
        const eval::EvalReport t = eval::evaluate(predicted, s.truth, labels, settings);
        with_tentative.add(t);
        eval::append(calibration, eval::calibration_samples(predicted, s.truth, t));
        // Answer probabilities: queries from the ground truth's labels, through the query library.
        const ql::Database qdb = ql::Database::open(db.string());
        if (!qdb.ok()) throw std::runtime_error(qdb.error());
        ql::Connection connection = qdb.connect();
        eval::append(answers, eval::answer_samples(connection, s.name, s.truth, t));
      }
      for (const std::string& e : answers.errors) std::fprintf(stderr, "bench_quality: answer query %s\n", e.c_str());

      if (pool) eval::append(*pool, calibration);
      if (answer_pool) eval::append(*answer_pool, answers);
      const double fps = double(frames) / seconds;
      if (v.name == "full") full_fps = fps;
      char speed[64];
      std::snprintf(speed, sizeof speed, "%6.1f (%.2fx)", fps, full_fps > 0 ? fps / full_fps : 1.0);
      const std::string ece_text =
          ece(calibration.existence) + "/" + ece(calibration.edges) + "/" + ece(answers.rows);
      line(v.name, headline, ece_text, speed);
      if (v.name == "full") {  // the only row printed with tentative nodes
        line("  +tentative", with_tentative, "", "");
        const eval::EvalReport& total = headline.total;
        std::printf("%-14s | ground truth: %zu nodes, %zu triplets (%zu hierarchical, %zu tabletop); %zu frames\n", "",
                    total.nodes_overall.total, total.triplets_overall.total, total.hierarchical.total,
                    total.tabletop_triplets.total, frames);
      }
      if (reliability)
        std::printf("  %s: reliability of P(exists)\n%s  %s: reliability of candidate parents (z)\n%s", v.name.c_str(),
                    eval::reliability_table(eval::reliability(calibration.existence)).c_str(), v.name.c_str(),
                    eval::reliability_table(eval::reliability(calibration.edges)).c_str());
      if (reliability) {
        std::printf("  %s: reliability of answer probabilities (%zu rows of %zu queries)\n%s", v.name.c_str(),
                    answers.rows.size(), answers.queries, eval::reliability_table(eval::reliability(answers.rows)).c_str());
        for (const auto& [shape, rows] : answers.by_shape)
          std::printf("  %s: answers %-12s ECE %s over %zu rows\n", v.name.c_str(), shape.c_str(), ece(rows).c_str(),
                      rows.size());
      }
      std::fflush(stdout);
    }
    }
    };
    if (fit_file.empty()) {
      run_suites(base, nullptr, nullptr);
    } else {
      // Pass 1: the model's own P(exists) and z (the identity map), fitted.
      // Pass 2: the suites again under that map, for the answer map: the
      // answer probability is a product of the mapped factors.
      only = {"full"};
      base.calibration = CalibrationConfig{};
      eval::CalibrationSamples pool;
      std::printf("\npass 1 of 2: P(exists) and candidate z under the identity map\n");
      run_suites(base, &pool, nullptr);
      base.calibration = fit_factors(fit_name, pool);
      eval::AnswerSamples answers;
      std::printf("\npass 2 of 2: answer probabilities under the fitted P(exists) and z map\n");
      run_suites(base, nullptr, &answers);
      write_fit(fit_file, fit_answers(base.calibration, answers));
    }
    fs::remove_all(tmp);
    std::printf("\nprec.: node precision, 1 - false / predicted nodes; matched: %% of GT edges whose matched child hangs\n"
                "under the matched parent (a duplicate never helps), micro-averaged over the sequences;\n"
                "prec.min/md, match.min/md: the minimum and median over the sequences (each has its own seed);\n"
                "then the paper's node and triplet recalls;\n"
                "paper: the paper's overall triplet recall on FunGraph3D for that variant (real data).\n"
                "false: predicted nodes matched to no ground-truth node; w.par: matched units under the wrong parent;\n"
                "tent: tentative nodes, left out of the predictions as queries leave them out (+tentative: kept).\n"
                "ECE ex/edge/ans: expected calibration error of the stored P(exists), candidate-parent z and the answer\n"
                "probability of the rows of queries formed from the ground truth's labels, tentative\n"
                "nodes included (docs/evaluation.md, \"Calibration\"; --reliability prints the diagrams).\n"
                "Ingest frames/s: whole `fsg ingest` (PNG decoding, engine, store) at the suite's 320x240.\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_quality: %s\n", e.what());
    return 1;
  }
  return 0;
}
