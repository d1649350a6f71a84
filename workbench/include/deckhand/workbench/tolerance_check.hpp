// Tolerance check: where a model run is not converged in its integration tolerance.
//
// The same model is run twice on a measurement, at the runner's CVODE rtol and at a tighter
// one (compare runs rtol / kToleranceCheckFactor). Where the two model series differ by more
// than a fraction of a channel's noise sigma (else of its RMS error), what the comparison
// says there is about the integrator or a sensitive stretch of the dynamics (a sliding tire
// on the falling side of its force curve: docs/physics.md 7.3, point 9), not about the
// physics: a fit or a verdict on that stretch is not reproducible.
// Pure: works on two CompareResults of the same measurement (same sample times).
#pragma once

#include <string>
#include <vector>

#include "deckhand/workbench/compare.hpp"

namespace deckhand::workbench {

// How much tighter the second run is.
constexpr double kToleranceCheckFactor = 100.0;

struct ToleranceCheckOptions {
  double sensitive_fraction = 0.5;  // flag where |model_a - model_b| > this x sigma
  double merge_gap_s = 0.5;         // flagged samples closer than this form one window
};

struct SensitiveWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  std::string worst_column;        // channel with the largest difference / sigma in the window
  double worst_difference = 0.0;   // its largest |model_a - model_b|, channel units
  double worst_over_sigma = 0.0;   // the same over the channel's sigma
};

struct ToleranceCheck {
  std::vector<SensitiveWindow> windows;   // in time order; empty: converged everywhere
  std::string worst_column;               // over the whole run
  double worst_difference = 0.0;
  double worst_over_sigma = 0.0;
};

// a, b: compare() of the same measurement against the model at two tolerances. Channels are
// matched by column; samples where either model value is missing are skipped. Throws
// std::invalid_argument if the two do not share their sample times.
ToleranceCheck tolerance_check(const CompareResult& a, const CompareResult& b,
                               const ToleranceCheckOptions& options = {});

}  // namespace deckhand::workbench
