#include "deckhand/workbench/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace deckhand::workbench {

namespace {
constexpr int kMaxTerms = 1000000;      // the series needs ~ a few sqrt(a) terms
constexpr double kRelTol = 1e-15;       // convergence of series / continued fraction
constexpr double kTiny = 1e-300;        // Lentz's guard against division by zero

// Q(a, x) = 1 - P(a, x) by its continued fraction (valid and fast for x >= a + 1):
// Q = x^a e^-x / Gamma(a) * 1 / (x+1-a - 1(1-a)/(x+3-a - 2(2-a)/(x+5-a - ...))),
// evaluated with the modified Lentz method.
double upper_gamma_q_cf(double a, double x) {
  const double log_prefactor = -x + a * std::log(x) - std::lgamma(a);
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxTerms; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kRelTol) break;
  }
  return std::min(1.0, std::exp(log_prefactor) * h);
}
}  // namespace

double regularized_gamma_p(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0)) throw std::invalid_argument("regularized_gamma_p: need a > 0, x >= 0");
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  const double log_prefactor = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    // P = x^a e^-x / Gamma(a+1) * sum_n x^n / ((a+1)...(a+n))
    double term = 1.0 / a;
    double sum = term;
    for (int n = 1; n < kMaxTerms; ++n) {
      term *= x / (a + n);
      sum += term;
      if (term < sum * kRelTol) break;
    }
    return std::min(1.0, sum * std::exp(log_prefactor));
  }
  return std::max(0.0, 1.0 - upper_gamma_q_cf(a, x));
}

double chi_square_cdf(double x, double dof) {
  if (x <= 0.0) return 0.0;
  return regularized_gamma_p(0.5 * dof, 0.5 * x);
}

double chi_square_upper_tail(double x, double dof) {
  if (x <= 0.0) return 1.0;
  const double a = 0.5 * dof;
  const double hx = 0.5 * x;
  if (hx < a + 1.0) return 1.0 - regularized_gamma_p(a, hx);
  return upper_gamma_q_cf(a, hx);  // no cancellation in the far tail
}

double chi_square_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) throw std::invalid_argument("chi_square_quantile: needs 0 < p < 1 and dof > 0");
  double lo = 0.0;
  double hi = std::max(1.0, dof);
  while (chi_square_cdf(hi, dof) < p) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return p[i] < p[j]; });
  std::vector<double> adj(m, 1.0);
  double running = 0.0;
  for (std::size_t r = 0; r < m; ++r) {
    const double v = std::min(1.0, static_cast<double>(m - r) * p[order[r]]);
    running = std::max(running, v);
    adj[order[r]] = running;
  }
  return adj;
}

double integrated_autocorrelation_time(const double* x, std::size_t n, double window_factor) {
  if (n < 3) return 1.0;
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += x[i];
  mean /= static_cast<double>(n);
  double c0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) c0 += (x[i] - mean) * (x[i] - mean);
  if (!(c0 > 0.0)) return 1.0;
  double tau = 1.0;
  for (std::size_t k = 1; k < n; ++k) {
    double ck = 0.0;
    for (std::size_t i = 0; i + k < n; ++i) ck += (x[i] - mean) * (x[i + k] - mean);
    tau += 2.0 * ck / c0;
    if (static_cast<double>(k) >= window_factor * tau) break;
  }
  return std::clamp(tau, 1.0, static_cast<double>(n));
}

}  // namespace deckhand::workbench
