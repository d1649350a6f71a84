// Ply steer and conicity (the ply_steer_conicity effect; Pacejka 2012 sec. 3.2, 4.3.2; tire_side.hpp
// for the left/right physics). Ply steer is a built-in slip angle of the belt: it adds to the slip
// angle the tire model sees and reverses with the rolling direction (the same on both sides).
// Conicity is the cone's side force c Fz: the same in both rolling directions (mirrored on the other
// side, through the tire data). The one law of the steady-state and transient tires.
#pragma once

#include <algorithm>
#include <cmath>

namespace deckhand::tire_model {

// Smooth rolling direction of the ply steer: tanh(Vcx / this).
constexpr double kPlySteerDirectionSpeed_mps = 0.05;

// Slip angle the tire model evaluates: alpha + alpha_ps tanh(Vcx / v), kept within +-90 deg.
inline double slip_angle_with_ply_steer_rad(double alpha_rad, double ply_steer_rad, double vcx_mps) {
  constexpr double kHalfPi = 1.57079632679489661923;
  return std::clamp(alpha_rad + ply_steer_rad * std::tanh(vcx_mps / kPlySteerDirectionSpeed_mps), -kHalfPi, kHalfPi);
}

// Conicity side force (W y, N) at load fz.
inline double conicity_force_N(double conicity_force_per_Fz, double fz_N) {
  return conicity_force_per_Fz * std::max(fz_N, 0.0);
}

}  // namespace deckhand::tire_model
