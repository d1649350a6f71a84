#include "deckhand/sim_core/model/input_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace deckhand::sim_core {

TimeSeries::TimeSeries(std::vector<double> times_s, std::vector<double> values, Interpolation interp, double ramp_s)
    : times_s_(std::move(times_s)), values_(std::move(values)), interp_(interp), ramp_s_(ramp_s) {
  if (times_s_.size() != values_.size()) throw std::invalid_argument("TimeSeries: times and values differ in length");
  if (!(ramp_s_ >= 0.0)) throw std::invalid_argument("TimeSeries: ramp time must not be negative");
  for (std::size_t i = 1; i < times_s_.size(); ++i) {
    if (!(times_s_[i] > times_s_[i - 1])) {
      throw std::invalid_argument("TimeSeries: time not strictly increasing at sample " + std::to_string(i));
    }
  }
  if (interp_ == Interpolation::kCubic) {
    // Natural spline: h_(i-1) M_(i-1) + 2 (h_(i-1) + h_i) M_i + h_i M_(i+1) = 6 (d_i - d_(i-1)),
    // d_i = (y_(i+1) - y_i) / h_i, M_0 = M_(n-1) = 0; tridiagonal (Thomas algorithm).
    const std::size_t n = times_s_.size();
    curvature_.assign(n, 0.0);
    if (n < 3) return;
    std::vector<double> diag(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = times_s_[i] - times_s_[i - 1], h1 = times_s_[i + 1] - times_s_[i];
      const double lower = h0;
      diag[i] = 2.0 * (h0 + h1);
      upper[i] = h1;
      rhs[i] = 6.0 * ((values_[i + 1] - values_[i]) / h1 - (values_[i] - values_[i - 1]) / h0);
      // Eliminate the sub-diagonal against row i - 1 (row 0 is M_0 = 0).
      const double f = lower / diag[i - 1];
      diag[i] -= f * upper[i - 1];
      rhs[i] -= f * rhs[i - 1];
    }
    for (std::size_t i = n - 1; i-- > 1;) curvature_[i] = (rhs[i] - upper[i] * curvature_[i + 1]) / diag[i];
  }
}

std::size_t TimeSeries::segment(double t_s) const {
  const auto it = std::upper_bound(times_s_.begin(), times_s_.end(), t_s);
  return static_cast<std::size_t>(it - times_s_.begin()) - 1;
}

namespace {

// Ramped move on a segment of duration T_s: fraction of the change done and its rate
// (1/s) at tau_s into the segment (see the kRamped comment in the header).
struct RampedMove {
  double fraction = 0.0;
  double rate_per_s = 0.0;
};
RampedMove ramped_move(double tau_s, double T_s, double ramp_s) {
  const double r = std::min(ramp_s, 0.5 * T_s);
  const double c = 1.0 / (T_s - r);
  const auto smooth = [](double u) { return u * u * (3.0 - 2.0 * u); };          // s(u)
  const auto smooth_int = [](double u) { return u * u * u * (1.0 - 0.5 * u); };  // int_0^u s
  if (tau_s < r) return {c * r * smooth_int(tau_s / r), c * smooth(tau_s / r)};
  if (tau_s > T_s - r) {
    const double u = (T_s - tau_s) / r;
    return {1.0 - c * r * smooth_int(u), c * smooth(u)};
  }
  return {c * (tau_s - 0.5 * r), c};
}

}  // namespace

double TimeSeries::value(double t_s) const {
  if (times_s_.empty()) return 0.0;
  if (t_s <= times_s_.front()) return values_.front();
  if (t_s >= times_s_.back()) return values_.back();
  const std::size_t i = segment(t_s);
  if (interp_ == Interpolation::kHold) return values_[i];
  if (interp_ == Interpolation::kCubic) {
    const double h = times_s_[i + 1] - times_s_[i];
    const double b = (t_s - times_s_[i]) / h, a = 1.0 - b;
    return a * values_[i] + b * values_[i + 1] +
           ((a * a * a - a) * curvature_[i] + (b * b * b - b) * curvature_[i + 1]) * h * h / 6.0;
  }
  const double T = times_s_[i + 1] - times_s_[i];
  const double w = interp_ == Interpolation::kRamped && ramp_s_ > 0.0
                       ? ramped_move(t_s - times_s_[i], T, ramp_s_).fraction
                       : (t_s - times_s_[i]) / T;
  return values_[i] + w * (values_[i + 1] - values_[i]);
}

double TimeSeries::slope(double t_s) const {
  if (interp_ == Interpolation::kHold || times_s_.size() < 2) return 0.0;
  if (t_s < times_s_.front() || t_s >= times_s_.back()) return 0.0;
  const std::size_t i = segment(t_s);
  const double T = times_s_[i + 1] - times_s_[i];
  if (interp_ == Interpolation::kCubic) {
    const double b = (t_s - times_s_[i]) / T, a = 1.0 - b;
    return (values_[i + 1] - values_[i]) / T +
           ((3.0 * b * b - 1.0) * curvature_[i + 1] - (3.0 * a * a - 1.0) * curvature_[i]) * T / 6.0;
  }
  const double rate = interp_ == Interpolation::kRamped && ramp_s_ > 0.0
                          ? ramped_move(t_s - times_s_[i], T, ramp_s_).rate_per_s
                          : 1.0 / T;
  return (values_[i + 1] - values_[i]) * rate;
}

double Signal::value(double t_s) const {
  double v = constant + series.value(t_s);
  for (const auto& s : sinusoids) v += s.amplitude * std::sin(2.0 * kPi * t_s / s.period_s + s.phase_rad);
  return v;
}

InputSample InputSchedule::evaluate(double t_s) const {
  InputSample in;
  if (drive == DriveMode::kClaw) {
    in.p_DK_D = {claw_x_m.value(t_s), claw_y_m.value(t_s)};
    in.v_DK_D = {claw_x_m.slope(t_s), claw_y_m.slope(t_s)};
  } else {
    in.rsd_cmd_D = {cmd_vx_mps.value(t_s), cmd_vy_mps.value(t_s)};
  }
  in.deck_roll_rad = deck_roll_deg.value(t_s) * kRadPerDeg;
  in.deck_pitch_rad = deck_pitch_deg.value(t_s) * kRadPerDeg;
  in.deck_accel_x_mps2 = deck_accel_x_mps2.value(t_s);
  in.deck_accel_y_mps2 = deck_accel_y_mps2.value(t_s);
  in.deck_accel_z_mps2 = deck_accel_z_mps2.value(t_s);
  in.mu = mu.value(t_s);
  in.brake_left_Nm = brake_left_Nm.value(t_s);
  in.brake_right_Nm = brake_right_Nm.value(t_s);
  return in;
}

std::vector<double> InputSchedule::breakpoints_s() const {
  std::vector<double> t;
  // Sampled series kink at every sample; dense CSV inputs would stop CVODE at every
  // sample, so only series with few samples (scripted waypoints) give breakpoints. A cubic
  // spline has no kink inside its samples; it kinks only where it meets the held ends.
  constexpr std::size_t kMaxBreakpointSamples = 200;
  auto add = [&](const TimeSeries& s) {
    if (s.interpolation() == TimeSeries::Interpolation::kCubic) {
      if (!s.empty()) {
        t.push_back(s.times_s().front());
        t.push_back(s.times_s().back());
      }
      return;
    }
    if (s.times_s().size() <= kMaxBreakpointSamples) t.insert(t.end(), s.times_s().begin(), s.times_s().end());
  };
  add(claw_x_m);
  add(claw_y_m);
  add(cmd_vx_mps);
  add(cmd_vy_mps);
  add(mu.series);
  add(brake_left_Nm.series);
  add(brake_right_Nm.series);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

}  // namespace deckhand::sim_core
