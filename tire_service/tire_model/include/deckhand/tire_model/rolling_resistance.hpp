// Rolling resistance of a tire: Fx_rr = -f Fz sgn(Vr), Vr = re Omega the rim speed (Pacejka 2012
// sec. 9.2; f = TireProperties::longitudinal.rolling_resistance_coeff). It is the hysteresis of the
// rolling carcass, so it follows the wheel's rotation, not the contact's travel: a locked wheel
// sliding has none (its drag is the slip force), a wheel spinning on the spot has all of it. The
// sign is smoothed as tanh(Vr / kRollingResistanceSignSpeed_mps) for the stiff integrator. The one
// law of the steady-state (wheel_step.cpp) and transient (contact_point_transient.cpp) tires.
#pragma once

#include <algorithm>
#include <cmath>

namespace deckhand::tire_model {

constexpr double kRollingResistanceSignSpeed_mps = 0.05;

// Longitudinal force (W x, N) of rolling resistance with coefficient f at load fz and rim speed Vr.
inline double rolling_resistance_N(double coeff, double fz_N, double rim_speed_mps) {
  return -coeff * std::max(fz_N, 0.0) * std::tanh(rim_speed_mps / kRollingResistanceSignSpeed_mps);
}

}  // namespace deckhand::tire_model
