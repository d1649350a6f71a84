// InputSchedule: every time-dependent input of a run (claw trajectory or RSD velocity
// commands, deck attitude and acceleration, deck friction, brake torques) as pure
// functions of simulation time. Built once from a scenario (sim_core/io/scenario_file.hpp)
// or a measurement's input columns; evaluate() does not allocate.
// Frames: claw position p_DK_D and velocity in the deck frame D (x fwd, y stbd, z down).
// Deck roll positive = starboard side down; deck pitch positive = bow up.
#pragma once

#include <vector>

#include "deckhand/sim_core/model/planar.hpp"

namespace deckhand::sim_core {

// A sampled signal, held constant outside the samples. Between samples:
//  kLinear: linear interpolation; kHold: zero-order hold;
//  kRamped: a move from sample to sample whose rate blends in and out with a smoothstep
//    over ramp_s at each end (a carriage cannot step its velocity). On a segment of
//    duration T with r = min(ramp_s, T/2), tau the time into it and s(u) = 3u^2 - 2u^3:
//      rate = c s(tau/r) (ramp in), c (cruise), c s((T - tau)/r) (ramp out),
//      c = (value change) / (T - r)   (each ramp covers r/2 of cruise travel),
//    so every sample is reached exactly at its time; rate is C1 (acceleration continuous,
//    zero at the ends of each segment), the value C2. ramp_s = 0 is kLinear.
//  kCubic: the natural cubic spline through the samples (second derivative zero at the
//    first and last sample; de Boor, A Practical Guide to Splines, 1978, ch. IV): value C2,
//    rate C1, so a dense smoothed measurement drives the model without kinks and the
//    integrator needs no stop at its samples (breakpoints_s() skips it).
class TimeSeries {
 public:
  enum class Interpolation { kLinear, kHold, kRamped, kCubic };
  TimeSeries() = default;
  // Throws std::invalid_argument if sizes differ, times are not strictly increasing or
  // ramp_s is negative (ramp_s is used by kRamped only).
  TimeSeries(std::vector<double> times_s, std::vector<double> values, Interpolation interp, double ramp_s = 0.0);
  bool empty() const { return times_s_.empty(); }
  double value(double t_s) const;
  double slope(double t_s) const;  // d value / dt (0 for hold and outside the samples)
  const std::vector<double>& times_s() const { return times_s_; }
  const std::vector<double>& values() const { return values_; }
  double ramp_s() const { return ramp_s_; }
  Interpolation interpolation() const { return interp_; }

 private:
  // Index of the segment [t_i, t_i+1) holding t_s (inside the samples).
  std::size_t segment(double t_s) const;
  std::vector<double> times_s_;
  std::vector<double> values_;
  Interpolation interp_ = Interpolation::kLinear;
  double ramp_s_ = 0.0;
  std::vector<double> curvature_;  // kCubic: second derivative at each sample
};

struct Sinusoid {
  double amplitude = 0.0;
  double period_s = 1.0;
  double phase_rad = 0.0;  // value = amplitude sin(2 pi t / period + phase)
};

// constant + sampled series + sum of sinusoids.
struct Signal {
  double constant = 0.0;
  TimeSeries series;
  std::vector<Sinusoid> sinusoids;
  double value(double t_s) const;
};

enum class DriveMode { kClaw, kCommand };

struct InputSample {
  Vec2 p_DK_D;               // claw position (claw mode)
  Vec2 v_DK_D;               // claw velocity (claw mode)
  Vec2 rsd_cmd_D;            // RSD velocity command (command mode), m/s
  double deck_roll_rad = 0.0;
  double deck_pitch_rad = 0.0;
  double deck_accel_x_mps2 = 0.0;  // deck (ship) acceleration, deck axes, z down
  double deck_accel_y_mps2 = 0.0;
  double deck_accel_z_mps2 = 0.0;
  double mu = 0.0;
  double brake_left_Nm = 0.0;
  double brake_right_Nm = 0.0;
};

struct InputSchedule {
  DriveMode drive = DriveMode::kClaw;
  TimeSeries claw_x_m, claw_y_m;          // claw mode (linear, or ramped for scripted legs)
  TimeSeries cmd_vx_mps, cmd_vy_mps;      // command mode (hold)
  Signal deck_roll_deg, deck_pitch_deg;
  Signal deck_accel_x_mps2, deck_accel_y_mps2, deck_accel_z_mps2;
  Signal mu;
  Signal brake_left_Nm, brake_right_Nm;

  InputSample evaluate(double t_s) const;
  // Times where an input has a kink or a jump (the integrator stops there), sorted.
  std::vector<double> breakpoints_s() const;
};

}  // namespace deckhand::sim_core
