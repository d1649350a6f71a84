// Resampling a model time series onto a measurement's sample times.
//
// Linear interpolation between the two model samples that bracket each query time.
// No extrapolation: a query before the first or after the last model sample gives NaN,
// and so does a query inside a gap (a bracketing model sample that is NaN, or two model
// samples further apart than `max_gap_s`). NaN results are excluded from every metric.
// Query times may be unevenly spaced and in any order.
#pragma once

#include <limits>
#include <vector>

namespace deckhand::workbench {

struct TimeSeries {
  std::vector<double> time_s;  // strictly increasing
  std::vector<double> values;  // same length; NaN = no value
};

// Throws std::invalid_argument if `model` times are not strictly increasing or the
// lengths differ. `max_gap_s`: model samples further apart than this are a gap.
std::vector<double> resample_linear(const TimeSeries& model, const std::vector<double>& query_s,
                                    double max_gap_s = std::numeric_limits<double>::infinity());

// The same for an angle in degrees (angles.hpp): the model series is unwrapped first, so
// that a wrap from +180 to -180 between two samples is not interpolated straight across;
// the result is on the unwrapped branch (compare takes the error on the circle).
std::vector<double> resample_angle_deg(const TimeSeries& model, const std::vector<double>& query_s,
                                       double max_gap_s = std::numeric_limits<double>::infinity());

}  // namespace deckhand::workbench
