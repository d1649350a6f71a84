// Small statistics helpers for diagnose: chi-square distribution, Holm's correction,
// the integrated autocorrelation time of a residual series.
#pragma once

#include <cstddef>
#include <vector>

namespace deckhand::workbench {

// Regularised lower incomplete gamma P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0.
// Series for x < a + 1, continued fraction (modified Lentz) otherwise.
double regularized_gamma_p(double a, double x);

// Chi-square distribution with `dof` degrees of freedom: CDF and upper tail P(X >= x).
double chi_square_cdf(double x, double dof);
double chi_square_upper_tail(double x, double dof);
// The x with chi_square_cdf(x, dof) = p, 0 < p < 1 (bisection on the CDF to 1e-12 relative).
double chi_square_quantile(double p, double dof);

// Holm-Bonferroni step-down adjusted p-values (Holm 1979, Scand. J. Statist. 6:65-70):
// sort ascending, p_adj(i) = max_{j<=i} min(1, (m - j) p_(j)) with j from 0; returned in
// the input order. Rejecting where p_adj < alpha controls the family-wise error at alpha.
std::vector<double> holm_adjust(const std::vector<double>& p_values);

// Integrated autocorrelation time tau = 1 + 2 sum_{k=1..M} rho_k of x[0..n) (mean removed,
// rho_k the sample autocorrelation), with Sokal's automatic window: the smallest M with
// M >= window_factor tau(M) (Sokal, Monte Carlo Methods in Statistical Mechanics, 1996;
// Madras and Sokal, J. Stat. Phys. 50, 1988). n / tau is the effective sample size: the
// number of independent samples that carry the same information about a mean. Clamped to
// [1, n]; 1 for n < 3 or a constant series.
double integrated_autocorrelation_time(const double* x, std::size_t n, double window_factor = 5.0);

}  // namespace deckhand::workbench
