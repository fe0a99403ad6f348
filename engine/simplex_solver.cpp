#include "engine/simplex_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsg {

double logit(double x) { return std::log(x / (1.0 - x)); }

double solve_log_z(double a) {
  // Newton on f(w) = w + e^w - a (convex, increasing): started right of the
  // root it converges monotonically.
  double w = a <= 1.0 ? a : std::log(a);
  for (int i = 0; i < 100; ++i) {
    const double e = std::exp(w);
    const double step = (w + e - a) / (1.0 + e);
    w -= step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(w))) break;
  }
  return w;
}

namespace {

void check(const std::vector<double>& L, const std::vector<double>& p) {
  if (L.empty() || L.size() != p.size()) throw std::invalid_argument("simplex solver: L and z_prev must have the same non-zero size");
  for (std::size_t i = 0; i < L.size(); ++i)
    if (!std::isfinite(L[i]) || !std::isfinite(p[i]) || p[i] < 0)
      throw std::invalid_argument("simplex solver: non-finite evidence or negative z_prev at candidate " + std::to_string(i));
}

void normalise(SimplexSolution& s) {
  double sum = 0;
  for (double z : s.z) sum += z;
  const double ls = std::log(sum);
  for (std::size_t i = 0; i < s.z.size(); ++i) {
    s.z[i] /= sum;
    s.log_z[i] -= ls;
  }
}

}  // namespace

SimplexSolution solve_entropy_quadratic(const std::vector<double>& L, const std::vector<double>& p) {
  check(L, p);
  const std::size_t n = L.size();
  std::vector<double> b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = L[i] + p[i] - 1.0;
  const double bmax = *std::max_element(b.begin(), b.end());
  // Work with c_i = b_i - bmax <= 0 and the shift t = bmax + ν: a_i = c_i + t.
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = b[i] - bmax;
  const double dn = double(n);
  double lo = std::log(1.0 / dn) + 1.0 / dn, hi = 1.0;  // bracket of t
  auto total = [&](double t, double* deriv) {
    double s = 0, d = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = std::exp(solve_log_z(c[i] + t));
      s += z;
      d += z / (1.0 + z);
    }
    if (deriv) *deriv = d;
    return s - 1.0;
  };
  double t = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    double d = 0;
    const double f = total(t, &d);
    if (f > 0) hi = t; else lo = t;
    if (std::abs(f) < 1e-15 || hi - lo < 1e-16) break;
    double next = t - f / d;  // Newton, kept inside the bracket
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    t = next;
  }
  SimplexSolution s;
  s.z.resize(n);
  s.log_z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.log_z[i] = solve_log_z(c[i] + t);
    s.z[i] = std::exp(s.log_z[i]);
  }
  normalise(s);
  return s;
}

SimplexSolution solve_kl(const std::vector<double>& L, const std::vector<double>& p, double lambda_h,
                         double lambda_t, double p_floor) {
  check(L, p);
  if (!(lambda_h + lambda_t > 0)) throw std::invalid_argument("simplex solver: lambda_h + lambda_t must be positive");
  const std::size_t n = L.size();
  const double lam = lambda_h + lambda_t, a = lambda_t / lam;
  SimplexSolution s;
  s.log_z.resize(n);
  s.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.log_z[i] = L[i] / lam + a * std::log(std::max(p[i], p_floor));
  const double m = *std::max_element(s.log_z.begin(), s.log_z.end());
  double sum = 0;
  for (double x : s.log_z) sum += std::exp(x - m);
  const double lse = m + std::log(sum);
  for (std::size_t i = 0; i < n; ++i) {
    s.log_z[i] -= lse;
    s.z[i] = std::exp(s.log_z[i]);
  }
  return s;
}

double entropy_quadratic_objective(const std::vector<double>& z, const std::vector<double>& L,
                                   const std::vector<double>& p) {
  double f = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    f += z[i] * L[i] - 0.5 * (z[i] - p[i]) * (z[i] - p[i]);
    if (z[i] > 0) f -= z[i] * std::log(z[i]);
  }
  return f;
}

}  // namespace fsg
