#include "engine/simplex_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace fsg {
namespace {

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

TEST(Simplex, LogZSolvesLogZPlusZ) {
  EXPECT_NEAR(solve_log_z(1.0), 0.0, 1e-15);               // z = 1: 0 + 1
  EXPECT_NEAR(solve_log_z(1.0 + std::exp(1.0)), 1.0, 1e-14);
  EXPECT_NEAR(solve_log_z(-5000.0), -5000.0, 1e-9);        // z underflows, log z does not
  const double w = solve_log_z(3000.0);
  EXPECT_NEAR(w + std::exp(w), 3000.0, 1e-9);
}

TEST(Simplex, SymmetricEvidenceGivesUniform) {
  const auto s = solve_entropy_quadratic({0, 0}, {0, 0});
  EXPECT_NEAR(s.z[0], 0.5, 1e-14);
  EXPECT_NEAR(s.z[1], 0.5, 1e-14);
}

TEST(Simplex, SatisfiesKktAndMatchesBruteForceGrid) {
  const std::vector<double> L = {1.2, 0.3, -0.5};
  const std::vector<double> p = {0.2, 0.7, 0.1};
  const auto s = solve_entropy_quadratic(L, p);
  EXPECT_NEAR(sum(s.z), 1.0, 1e-14);
  // log z_o + z_o - (L_o + p_o - 1) is the same for every o.
  const double nu0 = std::log(s.z[0]) + s.z[0] - (L[0] + p[0] - 1);
  for (int o = 1; o < 3; ++o) EXPECT_NEAR(std::log(s.z[o]) + s.z[o] - (L[o] + p[o] - 1), nu0, 1e-12);
  // Brute force: every point of a 1/1000 grid on the simplex.
  double best = -1e300;
  std::vector<double> arg;
  const int n = 1000;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const std::vector<double> z = {double(i) / n, double(j) / n, double(n - i - j) / n};
      const double f = entropy_quadratic_objective(z, L, p);
      if (f > best) { best = f; arg = z; }
    }
  EXPECT_GE(entropy_quadratic_objective(s.z, L, p), best - 1e-12);
  for (int o = 0; o < 3; ++o) EXPECT_NEAR(s.z[o], arg[o], 1.5e-3);
}

TEST(Simplex, StaysFiniteForHugeEvidence) {
  const std::vector<double> L = {5000, -5000, 4990, 0};
  const auto s = solve_entropy_quadratic(L, {0.25, 0.25, 0.25, 0.25});
  EXPECT_NEAR(sum(s.z), 1.0, 1e-14);
  for (std::size_t o = 0; o < L.size(); ++o) {
    EXPECT_TRUE(std::isfinite(s.z[o]));
    EXPECT_TRUE(std::isfinite(s.log_z[o]));
    EXPECT_GE(s.z[o], 0.0);
  }
  EXPECT_NEAR(s.z[0], 1.0 - std::exp(-9.0), 1e-5);  // z_2 = e^(log z_0 + z_0 - z_2 - 10) ~ e^-9
  // The runner-up sits about 10 below in log space: log z_2 = log z_0 + z_0 - z_2 - 10 + (p_2 - p_0)
  EXPECT_NEAR(s.log_z[2], s.log_z[0] + s.z[0] - s.z[2] - 10.0, 1e-9);
  EXPECT_NEAR(s.log_z[1], -10000.0 + s.log_z[0] + s.z[0] - s.z[1], 1e-6);
  const auto k = solve_kl(L, {0.25, 0.25, 0.25, 0.25}, 0.1, 0.05, 1e-6);
  EXPECT_NEAR(sum(k.z), 1.0, 1e-14);
  for (double x : k.log_z) EXPECT_TRUE(std::isfinite(x));
}

TEST(Simplex, KlClosedForm) {
  // z ∝ exp(L / 0.15) p^(1/3): L = {0.15, 0}, p uniform -> z_0 = e / (1 + e).
  const auto k = solve_kl({0.15, 0.0}, {0.5, 0.5}, 0.1, 0.05, 1e-6);
  EXPECT_NEAR(k.z[0], std::exp(1.0) / (1 + std::exp(1.0)), 1e-14);
  // p enters with power lambda_T / (lambda_H + lambda_T) = 1/3: p = {1/9, 8/9}, L = 0 -> z ∝ {1, 2}
  const auto q = solve_kl({0.0, 0.0}, {1.0 / 9, 8.0 / 9}, 0.1, 0.05, 1e-6);
  EXPECT_NEAR(q.z[0], 1.0 / 3.0, 1e-12);
}

TEST(Simplex, RejectsBadInput) {
  EXPECT_THROW(solve_entropy_quadratic({}, {}), std::invalid_argument);
  EXPECT_THROW(solve_entropy_quadratic({1, NAN}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(solve_entropy_quadratic({1}, {0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace fsg
