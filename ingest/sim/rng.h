// A small seeded random generator with its own distributions, so that the
// simulator's output is byte-identical across standard libraries (the
// std:: distributions are implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>

namespace fsg::sim {

// splitmix64: mixes (seed, stream...) into independent generator seeds.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
inline std::uint64_t mix64(std::uint64_t a, std::uint64_t b) { return mix64(mix64(a) ^ (b * 0xd6e8feb86659fd93ULL)); }
inline std::uint64_t mix64(std::uint64_t a, std::uint64_t b, std::uint64_t c) { return mix64(mix64(a, b), c); }

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(mix64(seed)) {}
  std::uint64_t next() {  // splitmix64 sequence
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }  // [lo, hi]
  bool chance(double p) { return uniform() < p; }
  double normal(double mean = 0.0, double sigma = 1.0) {  // Box-Muller
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  int poisson(double lambda) {  // Knuth; lambda is small here
    const double l = std::exp(-lambda);
    int k = 0;
    double p = uniform();
    while (p > l && k < 1000) {
      ++k;
      p *= uniform();
    }
    return k;
  }

 private:
  std::uint64_t s_;
};

// The generator of a persistent draw: the same along blocks of `length` of a
// coordinate (frame index, or degrees of viewing direction), each key with its
// own phase so that blocks of different instances do not switch together. A
// failure mode drawn from it is on for whole blocks, not frame by frame.
inline Rng block_rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t key, double coordinate, double length) {
  const std::uint64_t k = mix64(seed, stream, key);
  const double phase = static_cast<double>(k >> 11) * (1.0 / 9007199254740992.0);
  const double b = std::floor(coordinate / (length > 0 ? length : 1.0) + phase);
  return Rng(mix64(k, static_cast<std::uint64_t>(static_cast<std::int64_t>(b))));
}

}  // namespace fsg::sim
