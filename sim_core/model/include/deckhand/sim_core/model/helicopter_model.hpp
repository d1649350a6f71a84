// HelicopterModel: planar dynamics of a helicopter on a ship deck held by the RSD claw
// (docs/physics.md sections 2 and 5; Tremblay 2007, ch. 3, after the HeliMan model of Linn
// and Langlois). A const object: parameters, tire models and inputs are fixed at
// construction; derivatives() is a pure function of (t, x) that does not allocate.
//
// Frames (docs/conventions.md): deck D and body B, both x forward, y starboard, z down; heading psi
// turns B from D (nose to starboard > 0). Wheel frames W per tire_types.hpp; the main
// wheels' W axes are the body axes; the tail wheel's W is turned by the castor angle
// theta_c (0 = trailing aft, its contact point a trail e behind the pivot).
//
// Equations (deck plane, the deck frame treated as inertial apart from apparent gravity:
// the Coriolis terms of the deck's roll and pitch rates are neglected, O(deck rate x
// in-plane speed)):
//   m a_D          = R(psi) [ sum_i F_i,B + F_probe,B + m g_app,B + F_effects ]
//   I_z r_dot      = sum_main (r_i x F_i + Mz_i) + r_pivot x F_tail - M_d + r_probe x F_probe + M_effects
//   I_c (r_dot + theta_c_ddot) = M_pivot + M_d,  M_pivot = -e Fy_tail,W + Mz_tail,
//                               M_d = -c theta_c_dot - T_f + M_castor,effects
//                               (T_f: Dahl friction state, model_config.hpp)
//   locked castor: theta_c = 0 held exactly (its states frozen), the whole tail-tire moment
//                  acts on the body, I_z + I_c turns together.
//   I_w Omega_dot  = -Fx r_e + Fx_rr r_e - T_brake tanh(Omega / w_reg) (wheel_brake.hpp) + T_effects
//                    (the rolling-resistance part Fx_rr = -f Fz of the tire Fx is a
//                    moment on the wheel, not a spin torque: it is put back)
//   claw-probe:    F_probe,D = k (p_claw - p_probe) + c (v_claw - v_probe)   (free in yaw)
//   RSD carriage:  m_c a_c = F_lim s(K (v_cmd,lim - v_c) / F_lim) - F_probe,D per axis (command
//                  drive), v_cmd,lim = v_cmd clamped to the speed limit, s a smooth unit
//                  clamp (u / (1 + u^8)^(1/8)): a proportional velocity loop (time
//                  constant m_c / K when unloaded) with a force limit;
//                  held (an outside command's hold, frame coupling): the brake instead,
//                  m_c a_c = -F_b s(c_b v_c / F_b) - F_probe,D (rsd.brake_*);
//                  claw drive: the claw follows the input trajectory exactly.
//   normal loads:  three-point statics (normal_loads.hpp) with the lagged accelerations
//                  a_lag (d a_lag/dt = (a_B - a_lag) / kLoadTransferLag_s).
//   tires:         monolithic (derivatives(t, x, ...)): TransientTireModel::derivatives() on
//                  the contact kinematics, the tire states part of x; steady:
//                  SteadyStateModel::evaluate() at the kinematic slips (wheel_step.hpp).
//                  frame-coupled (derivatives(t, x, frame, ...), docs/coupling.md): the tire
//                  side's answer for the frame, F = F_k + dF/dkin (kin(t) - kin_k), the tire
//                  states held by the tire side (their derivatives here are 0).
#pragma once

#include <array>
#include <vector>

#include "deckhand/sim_core/model/input_schedule.hpp"
#include "deckhand/sim_core/model/model_config.hpp"
#include "deckhand/sim_core/model/state_layout.hpp"
#include "deckhand/sim_core/model/vehicle_params.hpp"
#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/transient_model.hpp"
#include "deckhand/tire_model/wheel_step.hpp"

namespace deckhand::sim_core {

constexpr double kStandardGravity_mps2 = 9.80665;
// Brake torques: wheel_brake.hpp.

// The tire models of the three wheels (not owned; they must outlive the model).
struct TireSet {
  std::array<const tire_model::SteadyStateModel*, kNumWheels> steady{};
  std::array<const tire_model::TransientTireModel*, kNumWheels> transient{};  // null: steady tires
};

using WheelKinematics = std::array<tire_model::ContactKinematics, kNumWheels>;
using WheelAnswers = std::array<tire_model::WheelAnswer, kNumWheels>;

// An RSD command from outside the scenario (rsd_controller, a station, a user's controller):
// replaces the scenario's command script in command drive; ignored in claw drive.
struct RsdOverride {
  bool active = false;
  Vec2 cmd_D;                  // carriage velocity command, deck axes, m/s
  bool hold = false;           // true: command zero velocity (carriage held by its loop)
};

// Deck motion from an outside source (ShipMotion topic): replaces the scenario's deck roll,
// pitch and heave acceleration while active.
struct DeckOverride {
  bool active = false;
  double roll_rad = 0.0;         // starboard down > 0
  double pitch_rad = 0.0;        // bow up > 0
  double accel_z_mps2 = 0.0;     // deck (heave) acceleration, z down
};

// Conditions set on a running simulation from outside (SimControl SET_PARAMETER and
// INJECT_FAULT, sim_core/node/sim_commands.hpp); the defaults change nothing.
struct ConditionOverride {
  bool deck_mu_set = false;
  double deck_mu = 0.0;                  // replaces the scenario's deck friction coefficient
  double deck_motion_scale = 1.0;        // ship motion level: scales deck roll, pitch and accelerations
  std::array<bool, 2> rsd_axis_stuck{};  // carriage axis (deck x, y) braked whatever it is commanded
  // Tail-wheel lock pin engaged at run time (sim_core/node: only near centre): the castor is held
  // at its present angle to the body (castor rate 0, friction state frozen) and turns with the
  // body, as with the scenario's castor_locked but at that angle. The pin's impulse on the yaw
  // rate when it engages on a turning castor is neglected (the node zeroes the castor rate).
  bool castor_pinned = false;
};

// What the vehicle holds over one frame of the frame coupling (docs/coupling.md): the tire
// side's answers for the frame's step k and the kinematics they were computed at.
struct FrameInputs {
  WheelAnswers tires{};
  WheelKinematics linearised_at{};
  bool use_sensitivity = true;  // false: plain zero-order hold (unstable for the stiff loops; tests)
  RsdOverride rsd;
  DeckOverride deck;
  ConditionOverride conditions;
};

// The models of one wheel for the tire side (wheel_step.hpp) from a tire set and the model
// configuration it was built with (transient or steady; the tire data of the wheel's side,
// tire_model::wheel_tire_data). Wheel order kLeft, kRight, kTail.
tire_model::WheelTire make_wheel_tire(const TireSet& tires, const ModelConfig& config, int wheel);

struct InitialConditions {
  double heading_rad = 0.0;
  double castor_rad = 0.0;
  Vec2 p_DK_D;                 // claw position; the probe starts under it
};

// Everything the model computes at (t, x), for outputs, effects and tests.
struct ModelOutputs {
  InputSample input;
  Vec2 p_DK_D, v_DK_D;         // claw position / velocity
  Vec2 p_DP_D;                 // probe position
  Vec2 f_probe_B;              // claw force on the helicopter, body axes
  std::array<Vec2, kNumWheels> r_contact_B{};
  std::array<double, kNumWheels> fz_N{};           // normal loads (clamped at 0)
  std::array<tire_model::ContactKinematics, kNumWheels> contact{};
  std::array<tire_model::ForceMoment, kNumWheels> tire_W{};
  std::array<double, kNumWheels> rolling_resistance_N{};  // the rolling-resistance part of tire_W.fx_N
  std::array<Vec2, kNumWheels> tire_B{};           // tire force in body axes
  std::array<double, kNumWheels> defl_x_m{}, defl_y_m{};  // contact-point deflections (W axes)
  double castor_pivot_moment_Nm = 0.0;             // tire moment about the pivot (-e Fy + Mz)
  double castor_friction_moment_Nm = 0.0;          // pivot friction moment on the fork (-T_f)
  Vec2 a_DB_B;                                     // CG acceleration over the deck, body axes
  Vec2 g_app_B;                                    // apparent gravity, deck-plane part, body axes
  Loads effect_loads;
};

class HelicopterModel {
 public:
  HelicopterModel(VehicleParams vehicle, ModelConfig config, TireSet tires, const InputSchedule& inputs,
                  bool castor_locked, const LoadHook* hook = nullptr);

  static constexpr int size() { return kStateSize; }

  // xdot = f(t, x); fills out if non-null. Returns false if any derivative is not finite.
  bool derivatives(double t_s, const double* x, double* xdot, ModelOutputs* out) const;

  // Frame-coupled right-hand side: the tire forces come from `frame` (see FrameInputs), the
  // tire states' derivatives are 0. Same return value and outputs as above.
  bool derivatives(double t_s, const double* x, const FrameInputs& frame, double* xdot, ModelOutputs* out) const;

  // Outputs at (t, x) (evaluates derivatives() into a scratch vector).
  ModelOutputs outputs(double t_s, const double* x) const;
  ModelOutputs outputs(double t_s, const double* x, const FrameInputs& frame) const;

  // Contact kinematics of the wheels at (t, x): what the vehicle sends the tire side for the
  // frame starting at t (a function of x alone; the normal loads use the lagged accelerations).
  WheelKinematics wheel_kinematics(double t_s, const double* x, const FrameInputs* frame = nullptr) const;

  // The models of one wheel for the tire side (wheel_step.hpp), from this model's tire set.
  tire_model::WheelTire wheel_tire(int wheel) const;

  std::vector<double> initial_state(const InitialConditions& ic) const;

  // Which states this configuration uses; the others keep a zero derivative and do not
  // enter any derivative (the integrator leaves them out). Unused: the castor angle,
  // rate and friction when the castor is locked; the friction state without castor
  // friction; the carriage in claw drive; all tire states with steady-state tires; the
  // camber-lag state without camber_transient and the twist state without turn_slip
  // (the transient tire models advance them only with those options:
  // contact_point_transient.cpp; checked by a test).
  std::array<bool, kStateSize> active_states() const;
  // The same for the frame coupling: the tire states are the tire side's, never active here.
  std::array<bool, kStateSize> frame_active_states() const;

  const VehicleParams& vehicle() const { return vehicle_; }
  const ModelConfig& config() const { return config_; }
  const InputSchedule& inputs() const { return *inputs_; }
  bool castor_locked() const { return castor_locked_; }

 private:
  bool evaluate(double t_s, const double* x, const FrameInputs* frame, double* xdot, ModelOutputs& o) const;
  // Input sample, apparent gravity, contact points, normal loads and contact kinematics at (t, x).
  void kinematics(double t_s, const double* x, const FrameInputs* frame, ModelOutputs& o) const;
  VehicleParams vehicle_;
  ModelConfig config_;
  TireSet tires_;
  std::array<tire_model::WheelTire, kNumWheels> wheel_tires_{};   // make_wheel_tire, per wheel
  const InputSchedule* inputs_;
  bool castor_locked_;
  const LoadHook* hook_;
  std::array<const tire_model::TireProperties*, kNumWheels> props_{};
};

}  // namespace deckhand::sim_core
