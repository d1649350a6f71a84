// Brake torque on a wheel: dry friction of the pads, T = -T_b sgn(Omega), the sign smoothed as
// tanh(Omega / kBrakeRegularisationSpin_radps) for the stiff integrator (a continuous Jacobian).
// The one law of every brake torque (the scenario's brakes, the brake_drag effect).
// Hold: under a held moment M < T_b the wheel creeps at Omega = w_reg atanh(M / T_b) (0 as w_reg -> 0).
#pragma once

#include <cmath>

namespace deckhand::sim_core {

// 5e-4 rad/s is 0.15 mm/s at the main wheel's rim: a wheel held at half its brake torque creeps
// 0.15 mm/s x atanh(0.5) (0.8 mm in 10 s). Smaller costs CVODE steps where a braked wheel stops.
constexpr double kBrakeRegularisationSpin_radps = 5e-4;

// Torque on the wheel (+ spins it up forward) of a brake of magnitude torque_Nm >= 0 at spin Omega.
inline double brake_torque_Nm(double torque_Nm, double spin_radps) {
  return -torque_Nm * std::tanh(spin_radps / kBrakeRegularisationSpin_radps);
}

}  // namespace deckhand::sim_core
