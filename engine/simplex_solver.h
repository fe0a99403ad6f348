// Stage 3 solvers: the per-child candidate distribution z over the simplex.
//
// The paper's objective (solved exactly):
//   max_z  Σ z_o L_o + H(z) - ½ Σ (z_o - p_o)²,   H(z) = -Σ z log z,  p = z_prev
// Stationarity with one multiplier for Σ z = 1 gives, per candidate,
//   log z_o + z_o = L_o + p_o - 1 + ν
// so z_o = g(L_o + p_o - 1 + ν) with g the inverse of w -> log w + w
// (a Lambert-W form, increasing), and ν is the one root of Σ g(...) = 1. The
// root lies in a bracket of width ~log n whatever |L| is (every z_o <= 1 and
// the largest >= 1/n), and g is evaluated in log space, so the solution stays
// finite and exact for |L| in the thousands. The objective is strictly concave,
// so the stationary point is the maximum.
//
// The reference's KL variant: z ∝ exp(L / (λ_H + λ_T)) p^(λ_T / (λ_H + λ_T)).
#pragma once

#include <vector>

namespace fsg {

struct SimplexSolution {
  std::vector<double> z;      // sums to 1
  std::vector<double> log_z;  // finite even where z underflows to 0
};

// p may hold zeros (new candidates). Sizes must match and be non-zero.
SimplexSolution solve_entropy_quadratic(const std::vector<double>& L, const std::vector<double>& p);
SimplexSolution solve_kl(const std::vector<double>& L, const std::vector<double>& p, double lambda_h,
                         double lambda_t, double p_floor);

// The paper's objective at z (for tests and diagnostics); z_o = 0 contributes 0 entropy.
double entropy_quadratic_objective(const std::vector<double>& z, const std::vector<double>& L,
                                   const std::vector<double>& p);

// w with w + exp(w) = a (i.e. log z for log z + z = a).
double solve_log_z(double a);

double logit(double x);

}  // namespace fsg
