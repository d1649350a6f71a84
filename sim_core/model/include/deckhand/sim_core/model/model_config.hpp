// What an effect (sim_core/effects/effect.hpp) can change or see in the vehicle model:
//  - ModelConfig: switches and parameters fixed for a run (tire options, tire data,
//    vehicle geometry such as static camber), edited by Effect::configure() before the
//    models are built;
//  - VehicleView: the model's kinematic state at one right-hand-side evaluation;
//  - Loads: extra loads an effect adds at that evaluation (Effect::add_body_loads()).
// Frames: body B (x fwd, y stbd, z down) at the CG; wheel frames W per tire_types.hpp.
#pragma once

#include <array>

#include "deckhand/sim_core/model/planar.hpp"
#include "deckhand/tire_model/tire_data.hpp"
#include "deckhand/tire_model/tire_types.hpp"
#include "deckhand/tire_model/transient_model.hpp"

namespace deckhand::sim_core {

enum Wheel : int { kLeft = 0, kRight = 1, kTail = 2 };
constexpr int kNumWheels = 3;

// Time constant of the lag on the in-plane accelerations used for load transfer: the
// normal loads use lagged accelerations (two extra states) so that the right-hand side
// has no algebraic loop (Fz -> tire forces -> accelerations -> Fz). 20 ms is far faster
// than the manoeuvres (seconds) and slower than the claw spring (~0.4 s period would
// couple if it were slower still).
constexpr double kLoadTransferLag_s = 0.02;

// Coulomb friction in the castor pivot as a Dahl model (Dahl 1968; Olsson et al. 1998,
// "Friction models and friction compensation", sec. 3.2): the friction torque T is a
// state that follows the castor rate w = theta_c_dot,
//     dT/dt = k_s (w - sqrt(w^2 + w_c^2) T / T_c),   moment on the fork -T,
// so that |T| <= T_c, T -> T_c sign(w) while swivelling (|w| >> w_c), and at rest the
// pivot is an elastic stick spring of stiffness k_s (pre-sliding angle T_c / k_s) that
// relaxes with the time constant T_c / (k_s w_c) (slow creep of a loaded bearing).
// Smooth in (T, w), unlike a regularised sign whose slope T_c / w_reg is huge at rest.
struct CastorFrictionConfig {
  double torque_Nm = 0.0;                    // T_c; 0 = no castor friction
  double stick_stiffness_Nm_per_rad = 0.0;   // k_s
  double creep_rate_radps = 0.0;             // w_c
};

// The switches and parameters owned by an effect (tire switches, deck_motion, static camber,
// castor friction) are set by EffectSet::configure from the effects catalogue, on or off, for
// every run: the default model is each effect's default_on() in its own file
// (sim_core/effects/src/<name>.cpp), and the initial values here are not a second statement of it.
struct ModelConfig {
  tire_model::TransientOptions tire;     // tire switches (load sensitivity, relaxation, ...): effects
  bool transient = true;                 // false: steady-state tires at the kinematic slips (scenario / run option)
  bool deck_motion = true;               // false: deck roll / pitch / acceleration inputs ignored: effect deck_motion
  double main_static_camber_rad = 0.0;   // main wheels, tops inward (> 0)
  CastorFrictionConfig castor_friction;  // off unless the castor_friction effect is on
  tire_model::TireData main_tire;        // data the tire models are built from
  tire_model::TireData tail_tire;
};

struct VehicleView {
  double t_s = 0.0;
  double heading_rad = 0.0;
  Vec2 v_DB_B;                           // CG velocity over the deck, body axes
  double yaw_rate_radps = 0.0;
  double castor_rad = 0.0;
  double castor_rate_radps = 0.0;
  bool castor_locked = false;
  std::array<double, kNumWheels> spin_radps{};
  std::array<tire_model::ContactKinematics, kNumWheels> contact{};
  std::array<tire_model::ForceMoment, kNumWheels> tire_force_W{};
};

struct Loads {
  Vec2 f_B;                              // extra force on the body at the CG, body axes (N)
  double mz_Nm = 0.0;                    // extra yaw moment on the body (about +z)
  double castor_Nm = 0.0;                // extra moment on the castor fork relative to the body
                                         // (the body gets the reaction)
  std::array<double, kNumWheels> wheel_torque_Nm{};  // extra spin torque per wheel (+ = spins up forward)
};

// Extra loads from the active effects, called at every right-hand-side evaluation.
// Must be pure: no I/O, no allocation, no exceptions.
class LoadHook {
 public:
  virtual ~LoadHook() = default;
  virtual void add_body_loads(const VehicleView& view, Loads& loads) const = 0;
};

}  // namespace deckhand::sim_core
