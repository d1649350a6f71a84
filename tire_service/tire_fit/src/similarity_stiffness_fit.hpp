// The Similarity Method's stiffness from rig data: per load, a pure-slip Magic-Formula-shaped
// curve y = D sin(C atan(B u - E (B u - atan(B u)))) + Sv, u = x + Sh, fitted on its own (its
// stiffness B C D with a delta-method standard error, its peak); then the cornering stiffness
// over load C_Fa(Fz) = c1 sin(2 atan(Fz / c2)) (Pacejka 2012, eq. 4.E25 form) weighted by those
// errors. The per-load curve also gives the full MF fit its start values. Internal to tire_fit.
#pragma once

#include <limits>
#include <vector>

#include "deckhand/tire_fit/mf_fit.hpp"

namespace deckhand::tire_fit::detail {

// Fewest points of the small-slip window for a slope.
inline constexpr int kMinSmallSlipPoints = 3;

// Slope of y over the innermost fifth of the x range (at least kMinSmallSlipPoints points,
// least squares); 0 when undetermined.
double small_slip_slope(const std::vector<double>& x, const std::vector<double>& y);

struct PureSlipFit {
  bool ok = false;
  double p[6] = {0, 0, 0, 0, 0, 0};   // B, C, D, E, Sh, Sv
  double stiffness = 0.0;       // B C D
  double stiffness_se = std::numeric_limits<double>::quiet_NaN();
  double peak = 0.0;            // |D| + |Sv|
  double rms = 0.0;
  int count = 0;
};
// sigma > 0: the noise of y (standard errors from it), else from the residual variance.
PureSlipFit fit_pure_slip(const std::vector<double>& x, const std::vector<double>& y, double sigma,
                          int max_iterations);

// Fits out.c1, out.c2 (and their standard errors) to out.loads (needs >= 2 loads with finite errors).
void fit_stiffness_curve(StiffnessCurveFit& out, int max_iterations);

}  // namespace deckhand::tire_fit::detail
