// One-parameter polish without derivatives, after a Levenberg-Marquardt fit: a compass search
// (Kolda, Lewis & Torczon, SIAM Review 45(3), 2003, section 3) from x that tries x +- h,
// starting at start_step and halving h after each scale that gives no better point, down to
// min_step. It is for costs that are not smooth at the finite-difference scale, where LM on
// forward differences (and a bracket started at that scale) stops in a dent next to the
// minimum: a kink at the optimum and side minima (deck friction on a sliding deck: where a
// wheel breaks away moves with mu) and the ripple CVODE's step selection leaves on a simulated
// cost (~1e-4 of the range). Only better points are taken: the polish never loses what the
// fit found. The cost is the squared norm of the residual vector.
#pragma once

#include <functional>

#include <Eigen/Dense>

namespace deckhand::workbench {

// Residuals at parameter value v; false where the model fails there (the point is skipped).
using ResidualAt = std::function<bool(double v, Eigen::VectorXd& r)>;

struct Polish1dOptions {
  double lower = 0.0;          // bounds of the parameter
  double upper = 1.0;
  double start_step = 0.0;     // first h (same unit as the parameter)
  double min_step = 0.0;       // the search ends below this h
  int max_evaluations = 32;    // model runs at most
};

struct Polish1dPoint {
  double x = 0.0;              // parameter value
  double rss = 0.0;            // squared norm of its residual
  Eigen::VectorXd residual;
  int evaluations = 0;         // model runs the polish made
};

// Polishes `start` (its rss and residual at x, as the fit left them).
Polish1dPoint polish_1d(const ResidualAt& f, const Polish1dOptions& options, Polish1dPoint start);

}  // namespace deckhand::workbench
