// Layout of the helicopter-on-deck state vector (one vector for CVODE, section 5 of
// docs/physics.md). Positions and velocities of the CG are over the deck, in deck axes D.
// States that a configuration does not use keep a zero derivative (locked castor: the
// fork angle and rate stay at 0; claw drive: the RSD carriage states stay constant), so
// one layout serves every run; HelicopterModel::active_states() says which are in use
// and the integrator leaves the others out of the system it solves.
#pragma once

#include "deckhand/tire_model/transient_model.hpp"

namespace deckhand::sim_core {

enum StateIndex : int {
  kPosX = 0,        // p_DB_D.x: CG position, m
  kPosY,            // p_DB_D.y
  kHeading,         // psi, rad (nose to starboard > 0)
  kVelX,            // v_DB_D.x: CG velocity over the deck, m/s
  kVelY,            // v_DB_D.y
  kYawRate,         // r = psi_dot, rad/s
  kCastor,          // theta_c, rad, relative to the body, 0 = trailing aft
  kCastorRate,      // theta_c_dot, rad/s
  kSpinLeft,        // wheel spin Omega, rad/s (+ = rolling forward)
  kSpinRight,
  kSpinTail,
  kCarriageX,       // RSD carriage (= claw) position, deck axes, m (command drive)
  kCarriageY,
  kCarriageVx,      // carriage velocity, m/s
  kCarriageVy,
  kAccLagX,         // lagged in-plane CG acceleration, body axes, m/s^2 (load transfer)
  kAccLagY,
  kCastorFriction,  // castor pivot friction torque state (Dahl model), Nm, opposing the
                    // castor rate; used only with castor_friction on and the castor free
  kTireStates,      // 3 x TransientState::kSize: left, right, tail
  kStateSize = kTireStates + 3 * tire_model::TransientState::kSize
};

// Name of state i, e.g. "castor_rad" or "tire_tail.v_m" (for diagnostics).
const char* state_name(int i);

// Absolute-tolerance scale of state i: CVODE's absolute tolerance of state i is
// IntegratorSettings::atol * state_scale(i), the scales chosen so that equal atol means
// a comparable physical effect (see state_layout.cpp for the reasoning per group).
double state_scale(int i);

}  // namespace deckhand::sim_core
