// The tire side of the frame seam between vehicle and tires (docs/coupling.md).
//
// One frame of one wheel: (contact kinematics at step k, held over the frame dt, tire state
// at step k) -> the force answering step k and the tire state at step k + 1. The vehicle
// side holds that force over its own step from k to k + 1, corrected to first order by the
// force's sensitivity to the kinematics (so the stiff tire damping and wheel-spin loop stay
// implicit on the vehicle side; see docs/coupling.md for why this is stable).
// The same function serves the in-process batch-frame runs, the tire_service process and
// sim_core's in-process fallback: a pure function, no I/O, no allocation.
// Conventions: tire_types.hpp (W frame, contact centre; SI units).
#pragma once

#include <array>

#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"
#include "deckhand/tire_model/tire_types.hpp"
#include "deckhand/tire_model/transient_model.hpp"

namespace deckhand::tire_model {

// Kinematic inputs the sensitivity is taken with respect to, in this order.
enum SensitivityInput : int { kSensVcx = 0, kSensVcy, kSensSpin, kSensYawRate, kNumSensitivityInputs };
// Outputs, in this order.
enum SensitivityOutput : int { kSensFx = 0, kSensFy, kSensMz, kNumSensitivityOutputs };

// d(fx_N, fy_N, mz_Nm) / d(vcx_mps, vcy_mps, spin_radps, yaw_rate_radps), row-major
// (units N s/m, N s/rad, N m s/m, N m s/rad as the pair says).
struct ForceSensitivity {
  static constexpr int kInputs = static_cast<int>(kNumSensitivityInputs);
  static constexpr int kOutputs = static_cast<int>(kNumSensitivityOutputs);
  std::array<double, static_cast<std::size_t>(kOutputs * kInputs)> d{};
  double at(int out, int in) const { return d[static_cast<std::size_t>(out * kInputs + in)]; }
  double& at(int out, int in) { return d[static_cast<std::size_t>(out * kInputs + in)]; }
};

// What the tire side answers for one wheel and one frame.
struct WheelAnswer {
  ForceMoment force;                 // ground on tire, W axes, contact centre, at the end of the frame
  double rolling_resistance_N = 0.0; // the rolling-resistance part of force.fx_N
  double deflection_x_m = 0.0;       // contact point relative to the rim, W axes (after the step)
  double deflection_y_m = 0.0;
  double kappa_transient = 0.0;
  double alpha_transient_rad = 0.0;
  ForceSensitivity sensitivity;      // of `force` to the kinematics held over the frame
  TransientState state;              // tire state after the step (all zero for steady-state tires)
};

// The models of one wheel (not owned). transient == nullptr: steady-state tire at the
// kinematic slips (kinematic_slips()), no tire state.
struct WheelTire {
  const SteadyStateModel* steady = nullptr;
  const TransientTireModel* transient = nullptr;
  // Steady-state tires only (the transient model takes them from its own tire data):
  double rolling_resistance_coeff = 0.0;      // f (rolling_resistance.hpp)
  double ply_steer_rad = 0.0;                 // ply_steer_conicity.hpp, this wheel's side (tire_side.hpp)
  double conicity_force_per_Fz = 0.0;
  double carcass_stiffness_x_N_per_m = 1.0;   // the equivalent deflections
  double carcass_stiffness_y_N_per_m = 1.0;
};

// The WheelTire of a wheel whose tire data (for its side) is `data`.
WheelTire make_wheel_tire(const TireData& data, const SteadyStateModel* steady, const TransientTireModel* transient);

// Below this contact speed the steady-state slip ratios are regularised (steady tires only;
// transient tires stay finite by their deflection form).
constexpr double kSteadySlipSpeed_mps = 0.05;

// Slips of a steady-state tire at the contact kinematics (tire_types.hpp definitions), the
// ratios regularised by sqrt(Vcx^2 + v_reg^2), v_reg = kSteadySlipSpeed_mps, so that they
// stay finite at standstill; kappa is clamped at the locked wheel (-1 rolling forward, +1 rolling
// backward, Vcx < 0).
SlipInputs kinematic_slips(const ContactKinematics& k, double rolling_radius_m);

// Steady-state tire force at the kinematics, with rolling resistance (opt.rolling_resistance,
// rolling_resistance.hpp) and ply steer and conicity (opt.ply_steer_conicity, ply_steer_conicity.hpp)
// as the transient model applies them.
// rolling_resistance_N receives the rolling-resistance part of fx_N.
ForceMoment steady_tire_force(const WheelTire& tire, const ContactKinematics& k, const TransientOptions& opt,
                              double& rolling_resistance_N);

// One frame of one wheel (see the file comment). `state` is advanced in place (left
// untouched for steady-state tires). With with_sensitivity, the sensitivity is taken by
// central differences of the same step (eight more evaluations of the step), else zero.
WheelAnswer step_wheel(const WheelTire& tire, TransientState& state, const ContactKinematics& kin,
                       const TransientOptions& opt, double dt_s, bool with_sensitivity);

}  // namespace deckhand::tire_model
