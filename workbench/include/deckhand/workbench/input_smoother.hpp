// Smoothing of a noisy measured input before it drives the model. A claw position logged
// with 0.2 mm of noise, interpolated linearly, has a velocity noise of ~30 mm/s at 100 Hz,
// which the stiff claw damper (1.5e5 N s/m) turns into kilonewtons of probe force and CVODE
// into tiny steps at every sample. The input is a measurement too: it is estimated from its
// samples with their declared noise sigma.
//
// Method: fixed-interval Rauch-Tung-Striebel smoother (Rauch, Tung and Striebel, AIAA J. 3,
// 1965) on a constant-acceleration model with white jerk, state x = [p, v, a],
//   F(h) = [1 h h^2/2; 0 1 h; 0 0 1],
//   Q(h) = q [h^5/20 h^4/8 h^3/6; h^4/8 h^3/3 h^2/2; h^3/6 h^2/2 h]
// (Bar-Shalom, Li and Kirubarajan, Estimation with Applications to Tracking, 2001, sec. 6.2),
// measurement y_k = p_k + e_k, e_k ~ N(0, sigma^2), uneven sample times allowed; only the
// noise sigma has to be known:
//  1. one jerk power spectral density q0 [unit^2/s^5] for the record, the maximum of the
//     innovations likelihood (prediction-error decomposition) over a log grid;
//  2. (adaptive) a path with quiet legs and short blends (an RSD claw) needs hard smoothing
//     on the legs and none at the blends, which one q cannot give: the acceleration
//     increments get an l1 penalty lambda sum |a_k - a_(k-1)| (trend filtering, Kim, Koh,
//     Boyd and Gorinevsky, SIAM Review 51, 2009: a piecewise-quadratic path with few knots),
//     solved by iteratively reweighted smoothing (process noise q_k = |da_k| / (lambda h_k),
//     floored at q_floor_fraction q0), lambda by two-fold cross-validation over a log grid
//     (fit the even samples, predict the odd ones, and back; the discrepancy principle
//     oversmooths the blends).
// Pure function: no I/O, no state.
#pragma once

#include <vector>

namespace deckhand::workbench {

struct SmootherOptions {
  // Search grid of q / sigma^2 [1/s^5]: 10^lo .. 10^hi in steps of 10^step.
  double log10_q_lo = -4.0;
  double log10_q_hi = 10.0;
  double log10_q_step = 0.25;
  bool adaptive = true;            // step 2 (false: the one-q RTS smoother of step 1)
  int irls_iterations = 8;         // reweighting passes per lambda
  double lambda_decades_below = 4.0;  // cross-validation grid of lambda about lambda0 (q_k ~ q0)
  double lambda_decades_above = 8.0;
  double lambda_step_decades = 0.5;
  double q_floor_fraction = 1e-6;  // smallest q_k relative to q0
};

struct SmoothedInput {
  std::vector<double> values;    // smoothed positions at the sample times
  std::vector<double> rates;     // smoothed first derivative at the sample times
  double jerk_psd = 0.0;         // largest q_k (unit^2 / s^5)
  double residual_rms = 0.0;     // RMS of y - smoothed (about sigma when the model fits)
};

// `time_s` strictly increasing, `y` finite, same length, at least 3 samples, sigma > 0.
// Throws std::invalid_argument otherwise.
SmoothedInput smooth_input(const std::vector<double>& time_s, const std::vector<double>& y, double sigma,
                           const SmootherOptions& options = {});

}  // namespace deckhand::workbench
