// Smiley & Horne steady-state tire model (docs/physics.md 4.4), registry name "smiley_horne": the
// old HeliMan baseline. Empirical aircraft-tire relations after R. F. Smiley and W. B. Horne,
// "Mechanical properties of pneumatic tires with special reference to modern aircraft tires",
// NASA TR R-64 (1960), in terms of tire dimensions, inflation pressure and vertical deflection.
// Frames and signs: tire_types.hpp (alpha > 0 -> Fy > 0, Mz < 0; kappa > 0 -> Fx > 0).
//
// HONEST STATUS OF THE CONSTANTS. The report's text was not available to this project (the
// search found only its abstract). The relation forms below are the ones quoted for TR R-64 in
// the secondary literature as the author of this file remembers them; they were NOT checked
// against the report. Constants marked [S&H, unverified] are those recalled values; constants
// marked [assumed] are this project's choices, calibrated so the reference main tire
// (data/tires/seahawk_main.yaml) reproduces its data sheet at Fz0. The deflection relations
// (footprint) reproduce the data sheet's contact half lengths independently (0.122 vs 0.12 m
// main, 0.078 vs 0.07 m tail), the relaxation length within 8 % (main) and 19 % (tail); the
// cornering power is 15 % high and the lateral spring constant about 40 % high for the tail tire.
//
// Inputs: d = 2 unloaded_radius_m (outer diameter), w = width_m, p = inflation_pressure_Pa,
// vertical deflection delta = Fz / vertical_stiffness_N_per_m, capped at kMaxDeflectionPerDiameter d.
//   footprint half length   h = (1.7 / 2) d sqrt(delta/d - (delta/d)^2)          [S&H, unverified]
//   relaxation length       L = w (2.8 - 0.8 delta/w), at least h; constant in slip  [S&H, unverified]
//   cornering power         N = C_N p w^2 (delta/w - 0.0875 (delta/w)^2)   (N/rad)
//                           form and 0.0875 [S&H, unverified]; S&H's pressure term (p plus a
//                           fraction of the rated pressure, not in the data) is folded into
//                           C_N = kCorneringPowerCoefficient_per_rad [assumed: 12 Fz0/rad main tire]
//   lateral spring constant k = N / L (the string/von Schlippe link C_Falpha = C_Fy sigma_alpha
//                           of the linear model; S&H's own k relation is not used) [assumed]
//   pneumatic caster        q0 = kCasterPerHalfLength h  [assumed: 0.5 h = data-sheet trail 0.06 m]
// Forces (yaw angle psi = alpha):
//   linear:   Fy_lin = N alpha + C_Fgamma gamma,  Fx_lin = C_Fkappa kappa
//             C_Fgamma = camber_stiffness_N_per_rad N(Fz)/N(Fz0)          [assumed, S&H tilt not used]
//             C_Fkappa = slip_stiffness_N Fz/Fz0: S&H give no braking-slip law here; a simple
//             friction-limited linear law, as the brief asks              [assumed]
//   friction: if |F_lin| > mu Fz the vector is scaled onto the friction circle (direction kept),
//             so Fy saturates at mu Fz ("cornering force build-up with yaw angle, friction limited").
//   moment:   Mz = -dir q0 Fy / max(1, |F_lin|/(mu Fz))^2: pneumatic caster constant below
//             saturation, the torque falling off as the patch slides [assumed shape]; dir is the
//             rolling-direction factor (+1 forward, -1 backward, C1 blend over
//             |vcx| < kRollingBlendSpeed_mps, 0 at standstill).
//   turn slip is not part of S&H: SteadyStateOptions::turn_slip has no effect.
// load_sensitivity off: the derived quantities are taken at Fz0 and forces scale with Fz/Fz0,
//   so F(slip, Fz) = (Fz/Fz0) F(slip, Fz0).
// Use by the transient model: S&H is a linear string-like tire with the CONSTANT relaxation
//   length L and lateral spring constant k = N / L of smiley_horne_derived(): dv/dt = -Vsy - |Vr| v/L,
//   Fy = k v (then friction limited), consistent with the steady state Fy = N alpha = k L alpha.
// evaluate() is pure (no allocation, no I/O) and finite for all inputs allowed by
// steady_state_model.hpp.
#pragma once

#include <memory>

#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"

namespace deckhand::tire_model {

namespace smiley_horne {

constexpr double kFootprintLengthCoeff = 1.7;          // 2h = 1.7 d sqrt(delta/d - (delta/d)^2) [S&H, unverified]
constexpr double kRelaxationIntercept = 2.8;           // L/w at zero deflection [S&H, unverified]
constexpr double kRelaxationSlope = 0.8;               // d(L/w)/d(delta/w) [S&H, unverified]
constexpr double kCorneringPowerQuadratic = 0.0875;    // (delta/w)^2 term [S&H, unverified]
constexpr double kCorneringPowerCoefficient_per_rad = 74.0;  // C_N [assumed, main tire 12 Fz0/rad]
constexpr double kCasterPerHalfLength = 0.5;           // q0 / h [assumed]
constexpr double kMaxDeflectionPerDiameter = 0.5;      // delta cap (footprint relation peaks there)
constexpr double kRollingBlendSpeed_mps = 0.05;        // caster reverses over |vcx| < this
constexpr double kRollingRadiusDeflectionFraction = 1.0 / 3.0;  // re = r0 - delta/3 [assumed, common rule]

}  // namespace smiley_horne

// The S&H quantities at one normal load.
struct SmileyHorneDerived {
  double deflection_m = 0.0;                    // delta
  double footprint_half_length_m = 0.0;         // h
  double relaxation_length_m = 0.0;             // L, constant in slip
  double cornering_power_N_per_rad = 0.0;       // N = dFy/dpsi at psi = 0
  double lateral_spring_constant_N_per_m = 0.0; // k = N / L
  double pneumatic_caster_m = 0.0;              // q0, below saturation
};

// Throws std::invalid_argument naming the field if a required property is not positive.
SmileyHorneDerived smiley_horne_derived(const TireProperties& p, double fz_N);

std::unique_ptr<SteadyStateModel> make_smiley_horne_model(const TireData& data);

}  // namespace deckhand::tire_model
