#include "deckhand/workbench/phases.hpp"
#include "deckhand/numeric/constants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace deckhand::workbench {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using numeric::kPi;
constexpr double kFullTurnDeg = 360.0;

std::vector<double> unwrap_deg(const std::vector<double>& a) {
  std::vector<double> out(a.size(), kNaN);
  double offset = 0.0;
  double last = kNaN;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i])) continue;
    if (std::isfinite(last)) {
      const double step = a[i] + offset - last;
      offset -= kFullTurnDeg * std::round(step / kFullTurnDeg);
    }
    out[i] = a[i] + offset;
    last = out[i];
  }
  return out;
}

void check_len(const std::vector<double>& v, std::size_t n, const char* name) {
  if (!v.empty() && v.size() != n) {
    throw std::invalid_argument(std::string("classify_phases: ") + name + " length differs from time_s");
  }
}
}  // namespace

std::string phase_name(Phase p) {
  switch (p) {
    case Phase::Standstill: return "standstill";
    case Phase::Accelerating: return "accelerating";
    case Phase::SteadyTraverse: return "steady traverse";
    case Phase::CastorSwivel: return "castor swivel";
    case Phase::CastorFlip: return "castor flip";
    case Phase::Reversal: return "reversal";
  }
  return "?";
}

std::vector<double> rate_of_change(const std::vector<double>& t, const std::vector<double>& y,
                                   double half_window_s) {
  const std::size_t n = t.size();
  std::vector<double> r(n, kNaN);
  if (y.size() != n) throw std::invalid_argument("rate_of_change: length mismatch");
  if (n == 0) return r;
  // Linear in n: nearest finite sample at or after / at or before each index, and the
  // window bounds moved monotonically (a long stretch of unmeasured samples, or a high
  // sample rate, must not make this quadratic).
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> next_finite(n + 1, kNone), prev_finite(n, kNone);
  for (std::size_t i = n; i-- > 0;) next_finite[i] = std::isfinite(y[i]) ? i : next_finite[i + 1];
  for (std::size_t i = 0; i < n; ++i) prev_finite[i] = std::isfinite(y[i]) ? i : (i > 0 ? prev_finite[i - 1] : kNone);
  std::size_t left = 0;   // first j with t[i] - t[j] <= h
  std::size_t right = 0;  // last j with t[j] - t[i] <= h
  for (std::size_t i = 0; i < n; ++i) {
    while (left < i && t[i] - t[left] > half_window_s) ++left;
    if (right < i) right = i;
    while (right + 1 < n && t[right + 1] - t[i] <= half_window_s) ++right;
    // Furthest finite samples within [t_i - h, t_i + h] on each side (or i itself).
    std::size_t lo = i, hi = i;
    if (left < i && next_finite[left] < i) lo = next_finite[left];
    if (right > i && prev_finite[right] != kNone && prev_finite[right] > i) hi = prev_finite[right];
    // If one side is empty, fall back to the nearest finite neighbour on that side.
    if (lo == i && i > 0 && prev_finite[i - 1] != kNone) lo = prev_finite[i - 1];
    if (hi == i && next_finite[i + 1] != kNone) hi = next_finite[i + 1];
    if (lo == hi) continue;
    if (lo == i && !std::isfinite(y[i])) continue;
    if (hi == i && !std::isfinite(y[i])) continue;
    if (!std::isfinite(y[lo]) || !std::isfinite(y[hi])) continue;
    r[i] = (y[hi] - y[lo]) / (t[hi] - t[lo]);
  }
  return r;
}

std::vector<Phase> classify_phases(const Kinematics& k, const PhaseThresholds& th) {
  const std::size_t n = k.time_s.size();
  check_len(k.claw_x_m, n, "claw_x_m");
  check_len(k.claw_y_m, n, "claw_y_m");
  check_len(k.heading_deg, n, "heading_deg");
  check_len(k.castor_deg, n, "castor_deg");
  std::vector<Phase> out(n, Phase::SteadyTraverse);
  if (n == 0) return out;
  const bool have_claw = !k.claw_x_m.empty() && !k.claw_y_m.empty();
  std::vector<double> vx(n, kNaN), vy(n, kNaN), speed(n, kNaN), accel(n, kNaN);
  if (have_claw) {
    vx = rate_of_change(k.time_s, k.claw_x_m, th.derivative_half_window_s);
    vy = rate_of_change(k.time_s, k.claw_y_m, th.derivative_half_window_s);
    for (std::size_t i = 0; i < n; ++i) speed[i] = std::hypot(vx[i], vy[i]);
    accel = rate_of_change(k.time_s, speed, th.derivative_half_window_s);
  }
  std::vector<double> heading_rate(n, kNaN);
  if (!k.heading_deg.empty()) {
    heading_rate = rate_of_change(k.time_s, unwrap_deg(k.heading_deg), th.derivative_half_window_s);
  }
  std::vector<double> castor_rate(n, kNaN);
  std::vector<double> castor_unwrapped;
  if (!k.castor_deg.empty()) {
    castor_unwrapped = unwrap_deg(k.castor_deg);
    castor_rate = rate_of_change(k.time_s, castor_unwrapped, th.derivative_half_window_s);
  }
  // Castor swing segments: contiguous samples turning faster than the swivel rate, one sign.
  std::vector<bool> swivel(n, false), flip(n, false);
  for (std::size_t i = 0; i < n;) {
    const double r = castor_rate[i];
    if (!(std::abs(r) > th.castor_swivel_rate_degps)) { ++i; continue; }
    const double sign = r > 0 ? 1.0 : -1.0;
    std::size_t j = i;
    while (j < n && std::abs(castor_rate[j]) > th.castor_swivel_rate_degps && castor_rate[j] * sign > 0) ++j;
    // Swing over the segment, widened by the derivative window at each end.
    double lo = kNaN, hi = kNaN;
    for (std::size_t m = i; m < j; ++m) {
      if (!std::isfinite(castor_unwrapped[m])) continue;
      lo = std::isfinite(lo) ? std::min(lo, castor_unwrapped[m]) : castor_unwrapped[m];
      hi = std::isfinite(hi) ? std::max(hi, castor_unwrapped[m]) : castor_unwrapped[m];
    }
    const double swing = std::isfinite(lo) ? hi - lo : 0.0;
    for (std::size_t m = i; m < j; ++m) {
      swivel[m] = true;
      flip[m] = swing > th.castor_flip_swing_deg;
    }
    i = j;
  }
  const double cos_rev = std::cos(th.reversal_angle_deg * kPi / 180.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (flip[i]) { out[i] = Phase::CastorFlip; continue; }
    if (have_claw) {
      // Velocity direction before and after.
      const double t = k.time_s[i];
      const auto at = [&](double tq) {
        const auto it = std::lower_bound(k.time_s.begin(), k.time_s.end(), tq);
        std::size_t j = static_cast<std::size_t>(it - k.time_s.begin());
        if (j >= n) j = n - 1;
        return j;
      };
      const std::size_t a = at(t - th.reversal_half_window_s);
      const std::size_t b = at(t + th.reversal_half_window_s);
      if (a < i && b > i && speed[a] > th.standstill_speed_mps && speed[b] > th.standstill_speed_mps) {
        const double c = (vx[a] * vx[b] + vy[a] * vy[b]) / (speed[a] * speed[b]);
        if (c < cos_rev) { out[i] = Phase::Reversal; continue; }
      }
    }
    if (swivel[i]) { out[i] = Phase::CastorSwivel; continue; }
    const bool claw_still = have_claw && std::isfinite(speed[i]) && speed[i] < th.standstill_speed_mps;
    const bool not_yawing = !std::isfinite(heading_rate[i]) ||
                            std::abs(heading_rate[i]) < th.standstill_heading_rate_degps;
    if (claw_still && not_yawing) { out[i] = Phase::Standstill; continue; }
    if (std::isfinite(accel[i]) && std::abs(accel[i]) > th.accelerating_mps2) {
      out[i] = Phase::Accelerating;
      continue;
    }
    out[i] = Phase::SteadyTraverse;
  }
  return out;
}

std::vector<FailureWindow> worst_windows(const std::vector<double>& t,
                                         const std::vector<double>& density,
                                         const std::vector<Phase>& phases,
                                         const WindowOptions& options) {
  const std::size_t n = t.size();
  if (density.size() != n || (!phases.empty() && phases.size() != n)) {
    throw std::invalid_argument("worst_windows: length mismatch");
  }
  if (n == 0 || options.top_k == 0) return {};
  // Sample weights dt_i (half the distance to each neighbour).
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double left = i > 0 ? 0.5 * (t[i] - t[i - 1]) : 0.0;
    const double right = i + 1 < n ? 0.5 * (t[i + 1] - t[i]) : 0.0;
    const double d = std::isfinite(density[i]) ? density[i] : 0.0;
    prefix[i + 1] = prefix[i] + d * (left + right);
  }
  const double total = prefix[n];
  struct Cand { std::size_t first, last; double energy; };  // samples [first, last)
  std::vector<Cand> cands;
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (j < i) j = i;
    while (j < n && t[j] < t[i] + options.window_s) ++j;
    cands.push_back({i, j, prefix[j] - prefix[i]});
  }
  std::stable_sort(cands.begin(), cands.end(),
                   [](const Cand& a, const Cand& b) { return a.energy > b.energy; });
  std::vector<FailureWindow> out;
  std::vector<Cand> taken;
  for (const auto& c : cands) {
    if (out.size() >= options.top_k) break;
    if (!(c.energy > 0.0)) break;
    const double s = t[c.first];
    const double e = std::min(s + options.window_s, t.back());  // not past the data
    bool overlaps = false;
    for (const auto& w : out) {
      if (s < w.end_s && w.start_s < e) { overlaps = true; break; }
    }
    if (overlaps) continue;
    FailureWindow w;
    w.start_s = s;
    w.end_s = e;
    w.energy = c.energy;
    w.share = total > 0.0 ? c.energy / total : 0.0;
    if (!phases.empty()) {
      std::array<std::size_t, kPhaseCount> count{};
      for (std::size_t m = c.first; m < c.last; ++m) ++count[static_cast<std::size_t>(phases[m])];
      w.phase = static_cast<Phase>(std::max_element(count.begin(), count.end()) - count.begin());
    }
    out.push_back(w);
  }
  return out;
}

}  // namespace deckhand::workbench
