// WordNet load time against just reading its files, and a similarity call on
// seen labels (cached) against an unseen one and against a bare hash lookup.
// Usage: bench_labels [WORDNET_DIR]
#include "engine/labels/label_files.h"
#include "engine/labels/label_similarity.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The same reading the loader does (one sized read), without any parsing.
std::size_t read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) return 0;
  std::string text(static_cast<std::size_t>(f.tellg()), '\0');
  f.seekg(0);
  f.read(text.data(), static_cast<std::streamsize>(text.size()));
  return text.size();
}

// Labels as detectors and annotators write them.
const std::vector<std::string> kLabels = {
    "handle",         "drawer handle",   "door handle",      "knob",          "button",          "switch",
    "light switch",   "switch panel",    "electric outlet",  "power strip",   "faucet",          "tap",
    "cabinet",        "kitchen cabinet", "cupboard",         "drawer",        "nightstand",      "dresser",
    "chest of drawers / dresser",        "wardrobe",         "door",          "glass door",      "window",
    "fridge",         "oven",            "stove",            "microwave",     "dishwasher",      "washing machine",
    "kettle",         "bottle",          "bottle cap",       "lid",           "lamp",            "ceiling light",
    "chandelier",     "remote",          "remote control",   "television",    "laptop",          "toilet",
    "sink",           "bathtub",         "radiator",         "trash can",     "faucet / knob / handle"};

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : fsg::default_wordnet_dir();

  // 1. Load: baseline = reading the same files into memory.
  std::vector<double> read_s, load_s;
  std::shared_ptr<const fsg::WordNetNouns> wn;
  for (int rep = 0; rep < 5; ++rep) {
    auto t0 = Clock::now();
    const std::size_t bytes = read_all(dir + "/index.noun") + read_all(dir + "/data.noun") + read_all(dir + "/noun.exc");
    read_s.push_back(seconds_since(t0));
    if (bytes == 0) {
      std::fprintf(stderr, "bench_labels: no WordNet files in %s\n", dir.c_str());
      return 1;
    }
    t0 = Clock::now();
    wn = fsg::load_wordnet(dir);
    load_s.push_back(seconds_since(t0));
  }
  std::printf("wordnet load (median of 5)   %8.2f ms   read files only %8.2f ms   ratio %.2f\n",
              1e3 * median(load_s), 1e3 * median(read_s), median(load_s) / median(read_s));

  // 2. Uncached: every pair once on a fresh instance over a freshly loaded WordNet.
  const auto cold_wn = fsg::load_wordnet(dir);
  const fsg::LabelSimilarity cold(cold_wn);
  double sink = 0.0;
  auto t0 = Clock::now();
  std::size_t pairs = 0;
  for (const auto& a : kLabels)
    for (const auto& b : kLabels) sink += cold.similarity(a, b), ++pairs;
  const double uncached_ns = 1e9 * seconds_since(t0) / static_cast<double>(pairs);

  // 3. Cached: the same pairs again, many times.
  constexpr int kReps = 200;
  t0 = Clock::now();
  for (int r = 0; r < kReps; ++r)
    for (const auto& a : kLabels)
      for (const auto& b : kLabels) sink += cold.similarity(a, b);
  const double cached_ns = 1e9 * seconds_since(t0) / static_cast<double>(pairs * kReps);

  // Baseline: a bare unordered_map lookup with a prebuilt key.
  std::unordered_map<std::string, double> map;
  std::vector<std::string> keys;
  for (const auto& a : kLabels)
    for (const auto& b : kLabels) keys.push_back(a + '\x1f' + b), map[keys.back()] = 0.5;
  t0 = Clock::now();
  for (int r = 0; r < kReps; ++r)
    for (const auto& k : keys) sink += map.find(k)->second;
  const double map_ns = 1e9 * seconds_since(t0) / static_cast<double>(keys.size() * kReps);

  std::printf("similarity, unseen pair      %8.0f ns   (%zu pairs, fresh WordNet caches)\n", uncached_ns, pairs);
  std::printf("similarity, seen pair        %8.1f ns   ratio unseen/seen %.0f\n", cached_ns, uncached_ns / cached_ns);
  std::printf("bare unordered_map lookup    %8.1f ns   ratio seen/bare %.2f\n", map_ns, cached_ns / map_ns);
  std::printf("measure: %s   (checksum %.3f)\n", cold.name().c_str(), sink);
  return 0;
}
