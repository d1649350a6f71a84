#include "deckhand/workbench/resample.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deckhand/workbench/angles.hpp"

namespace deckhand::workbench {

std::vector<double> resample_linear(const TimeSeries& model, const std::vector<double>& query_s,
                                    double max_gap_s) {
  const auto& t = model.time_s;
  const auto& y = model.values;
  if (t.size() != y.size()) throw std::invalid_argument("resample_linear: time/value lengths differ");
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      throw std::invalid_argument("resample_linear: model times not strictly increasing");
    }
  }
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> out(query_s.size(), kNaN);
  if (t.empty()) return out;
  for (std::size_t q = 0; q < query_s.size(); ++q) {
    const double tq = query_s[q];
    if (!(tq >= t.front() && tq <= t.back())) continue;  // outside (or NaN): no extrapolation
    // First model sample with time > tq; the bracket is [hi-1, hi].
    const auto it = std::upper_bound(t.begin(), t.end(), tq);
    const std::size_t hi = static_cast<std::size_t>(it - t.begin());
    if (hi == t.size()) {  // tq == last sample time
      out[q] = y.back();
      continue;
    }
    const std::size_t lo = hi - 1;
    if (tq == t[lo]) {
      out[q] = y[lo];
      continue;
    }
    if (t[hi] - t[lo] > max_gap_s) continue;
    if (std::isnan(y[lo]) || std::isnan(y[hi])) continue;
    const double w = (tq - t[lo]) / (t[hi] - t[lo]);
    out[q] = (1.0 - w) * y[lo] + w * y[hi];
  }
  return out;
}

std::vector<double> resample_angle_deg(const TimeSeries& model, const std::vector<double>& query_s,
                                       double max_gap_s) {
  return resample_linear(TimeSeries{model.time_s, unwrap_deg(model.values)}, query_s, max_gap_s);
}

}  // namespace deckhand::workbench
