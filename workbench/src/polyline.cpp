#include "deckhand/workbench/polyline.hpp"

#include <cmath>
#include <stdexcept>

namespace deckhand::workbench {

namespace {
// All samples strictly between a and b within tol of the chord a-b?
bool chord_fits(const std::vector<double>& t, const std::vector<double>& y, std::size_t a, std::size_t b, double tol) {
  const double slope = (y[b] - y[a]) / (t[b] - t[a]);
  for (std::size_t k = a + 1; k < b; ++k) {
    if (std::abs(y[a] + slope * (t[k] - t[a]) - y[k]) > tol) return false;
  }
  return true;
}
}  // namespace

Polyline simplify_polyline(const std::vector<double>& t, const std::vector<double>& y, double tol) {
  if (t.size() != y.size()) throw std::invalid_argument("simplify_polyline: length mismatch");
  if (!(tol >= 0.0)) throw std::invalid_argument("simplify_polyline: tolerance must be >= 0");
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (!(t[k] > t[k - 1])) throw std::invalid_argument("simplify_polyline: times not strictly increasing");
  }
  Polyline out;
  if (t.empty()) return out;
  std::size_t a = 0;
  out.time_s.push_back(t[0]);
  out.values.push_back(y[0]);
  while (a + 1 < t.size()) {
    // Grow the segment by doubling, then bisect for the longest chord that fits.
    std::size_t good = a + 1, step = 1;
    while (good + step < t.size() && chord_fits(t, y, a, good + step, tol)) {
      good += step;
      step *= 2;
    }
    std::size_t lo = good, hi = std::min(good + step, t.size() - 1);
    while (hi > lo + 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (chord_fits(t, y, a, mid, tol)) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    if (hi == t.size() - 1 && hi > lo && chord_fits(t, y, a, hi, tol)) lo = hi;
    a = lo;
    out.time_s.push_back(t[a]);
    out.values.push_back(y[a]);
  }
  return out;
}

}  // namespace deckhand::workbench
