// Simplification of a sampled, piecewise-linearly interpolated series: the fewest knots
// (a subset of the samples, first and last kept) whose linear interpolation stays within
// `tolerance` of every original sample (greedy: each segment is extended while all samples
// it spans are within the tolerance of its chord). A smoothed RSD claw path is straight on
// its legs: driving the model with the simplified path lets the integrator take long steps
// there instead of stopping at the velocity kink of every logged sample. Pure function.
#pragma once

#include <vector>

namespace deckhand::workbench {

struct Polyline {
  std::vector<double> time_s;
  std::vector<double> values;
};

// `time_s` strictly increasing, same length as `y`, tolerance >= 0. Throws
// std::invalid_argument otherwise.
Polyline simplify_polyline(const std::vector<double>& time_s, const std::vector<double>& y, double tolerance);

}  // namespace deckhand::workbench
