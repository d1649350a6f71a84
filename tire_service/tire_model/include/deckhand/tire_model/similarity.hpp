// Similarity Method steady-state tire model (docs/physics.md 4.2), registry name "similarity".
//
// What it is: nominal pure-slip curves Fx0, Fy0, Mz0, valid at the nominal load Fz0 and the
// reference friction mu0 (TireProperties::reference_mu), written as functions of the
// theoretical slips, and scaled to another load Fz and friction mu by the similarity
// identities of Pacejka, Tire and Vehicle Dynamics (2nd ed. 2006), sec. 4.3.2.
// Frames and signs: tire_types.hpp (wheel frame W, x forward, y right, z down;
// alpha > 0 gives Fy > 0 and Mz < 0; kappa > 0 gives Fx > 0).
//
// Nominal curves (thesis form of the Magic Formula, data-sheet properties at Fz0, mu0):
//   F0(s) = D sin(C atan(B s - E (B s - atan(B s)))),  D = mu0 Fz0,  B = C_F0 / (C D)
//   (lateral: C_Falpha0, shape_C, curvature_E; longitudinal: C_Fkappa0, its own C, E)
//   t0(s) = Dt cos(Ct atan(Bt s - Et (Bt s - atan(Bt s))))        pneumatic trail (even in s)
//   Mz0(s) = -t0(s) Fy0(s) + Mzr                                  (Mzr = residual_torque_Nm, constant)
// Theoretical slips: sigma_x = kappa / (1 + kappa), sigma_y = (tan(alpha) + Sh) / (1 + kappa);
//   1 + kappa is floored at kMinOnePlusKappa (kappa = -1, locked wheel, gives a large finite
//   sigma) and |sigma| is capped at kMaxTheoreticalSlip (alpha = +-90 deg).
//
// Similarity scaling to (Fz, mu):  F(sigma) = r_F F0(lambda sigma) with
//   r_F = (mu Fz) / (mu0 Fz0)                                  force (peak) ratio
//   lambda = (C(Fz) / C(Fz0)) / r_F                            slip-argument ratio
// so the peak is mu Fz and the slope at zero slip is C(Fz). Load dependence of the stiffnesses:
//   C_Falpha(Fz) = C_Falpha0 * bell(Fz) / bell(Fz0),  bell(Fz) = c1 sin(2 atan(Fz / c2))
//     (load_sensitivity block; normalised at Fz0 so the data sheet's C_Falpha0 is reproduced
//     exactly even if c1, c2 are only approximately consistent with it; if c1 or c2 is zero
//     the proportional law below is used instead).
//   C_Fkappa(Fz) = C_Fkappa0 * Fz / Fz0 (proportional). Choice: the data sheet gives only
//     C_Fkappa at Fz0; the brush model gives C_Fkappa = 2 c_p a^2 with a^2 ~ Fz, and the
//     degressive bell shape of C_Falpha comes mainly from the lateral carcass compliance, which
//     the longitudinal stiffness does not suffer (Pacejka 2006 sec. 3.2, MF's Kx ~ Fz roughly).
//   C_Fgamma(Fz) = C_Fgamma0 * C_Falpha(Fz) / C_Falpha0 (same law as C_Falpha), so the
//     camber equivalent slip Sh = (C_Fgamma / C_Falpha) gamma is load independent.
// Aligning moment: Mz = r_F r_t Mz0(lambda_y sigma) + s Fx, i.e. -t Fy with the trail scaled by
//   r_t = sqrt(Fz / Fz0): the ratio of aligning to cornering stiffness is the trail at zero
//   slip, which follows the contact length a ~ sqrt(deflection) ~ sqrt(Fz).
//   Rolling backward (vcx < 0) the trail acts ahead of the contact centre: the trail term is
//   multiplied by a rolling-direction factor that is +1 for vcx >= kRollingBlendSpeed_mps,
//   -1 for vcx <= -kRollingBlendSpeed_mps and a C1 cubic blend in between (0 at standstill,
//   where a side-loaded standing tire has no pneumatic trail).
// load_sensitivity off: C(Fz) = C0 Fz / Fz0 for all stiffnesses and r_t = 1, so
//   F(slip, Fz, mu) = (Fz / Fz0) F(slip, Fz0, mu) exactly.
// Combined slip (Pacejka 2006 sec. 4.3.2): the forces act along the theoretical slip vector,
//   each direction with its own nominal curve and scaling, evaluated at the combined magnitude:
//   sigma = |(sigma_x, sigma_y)|, Fx = r_F Fx0(lambda_x sigma) sigma_x / sigma,
//   Fy = r_F Fy0(lambda_y sigma) sigma_y / sigma. Pure slip reduces to the pure curves, the
//   small-slip stiffnesses are unchanged, |F| <= mu Fz, and F is exactly parallel to the slip
//   vector when Fx0 and Fy0 coincide (otherwise tan(angle F) = Fy0/Fx0 tan(angle sigma)).
// Turn slip (SteadyStateOptions::turn_slip only; phi ignored otherwise). The phi below is the turn
// slip phi_t = phi_in - (1 + kappa sgn(Vcx)) sin(gamma) / re: the input's camber spin is taken out
// (camber acts through its own shift above), so a cambered wheel without yaw rate gets the same
// force and moment with turn slip on and off.
//   - zeta = cos(atan(q r0 |phi|)) multiplies the lateral peak (mu -> zeta mu for Fy only, so
//     the cornering stiffness is kept and the peak drops); no data for the longitudinal peak.
//   - turn-slip lateral force as a horizontal shift of sigma_y, Sh_phi = (C_Fphi / C_Falpha0) phi,
//     so dFy/dphi = C_Fphi (turn_slip_stiffness_N_m, scaled with load like C_Falpha) at phi = 0.
//     Sign: with phi = -omega_z / Vcx, phi > 0 acts like positive camber (Fy > 0); a wheel turned
//     clockwise while rolling forward (phi < 0) is pushed to the outside of the turn (brush theory).
//   - spin (bore) moment Mz_phi = M_sat r_F sin(atan(q_s r0 phi d)), d = +1 for vcx >= 0 else -1:
//     it has the sign of -omega_z (opposes the spin), slope M_sat r_F q_s r0 at zero and
//     saturates at M_sat r_F (spin_moment_saturation_Nm at mu0 Fz0, spin_moment_shape_q).
// evaluate() is pure (no allocation, no I/O) and finite for every input allowed by
// steady_state_model.hpp (alpha = +-90 deg, kappa = -1, fz = 0, mu = 0, vcx = 0).
#pragma once

#include <memory>

#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"

namespace deckhand::tire_model {

namespace similarity {

constexpr double kMinOnePlusKappa = 1e-3;      // floor of 1 + kappa: locked wheel -> |sigma_x| = 999
constexpr double kMaxTheoreticalSlip = 1e6;    // cap of |sigma| (tan(90 deg) is not finite in spirit)
constexpr double kMinForceRatio = 1e-12;       // floor of r_F in lambda = C ratio / r_F (mu Fz -> 0)
constexpr double kRollingBlendSpeed_mps = 0.05;  // trail reverses over |vcx| < this

// One Magic Formula pure-slip curve D sin(C atan(B s - E (B s - atan(B s)))).
struct MagicCurve {
  double B = 0.0;
  double C = 0.0;
  double D = 0.0;
  double E = 0.0;
  double value(double s) const;
};

// Constant parameters of the model, derived once from TireProperties (validated there).
struct Parameters {
  double fz0_N = 0.0;
  double mu0 = 0.0;
  double r0_m = 0.0;
  double vertical_stiffness_N_per_m = 0.0;
  MagicCurve fy0;                       // nominal Fy0(sigma_y) at Fz0, mu0
  MagicCurve fx0;                       // nominal Fx0(sigma_x)
  double cornering_stiffness0_N_per_rad = 0.0;
  double slip_stiffness0_N = 0.0;
  double camber_stiffness0_N_per_rad = 0.0;
  double trail_Dt_m = 0.0, trail_Ct = 0.0, trail_Bt = 0.0, trail_Et = 0.0;
  double residual_torque_Nm = 0.0;
  double fx_moment_arm_m = 0.0;
  double bell_c1_N_per_rad = 0.0, bell_c2_N = 0.0;   // 0: proportional law
  double turn_peak_q = 0.0;
  double turn_slip_stiffness_N_m = 0.0;
  double spin_moment_saturation_Nm = 0.0;
  double spin_moment_shape_q = 0.0;
};

// Throws std::invalid_argument naming the field and value if a required property is not positive.
Parameters parameters_from(const TireProperties& p);

// Pneumatic trail of the nominal curve, t0(s) (m).
double nominal_trail_m(const Parameters& par, double s);

// C_Falpha(Fz) and C_Fkappa(Fz) as used by the model.
double cornering_stiffness_N_per_rad(const Parameters& par, double fz_N, bool load_sensitivity);
double slip_stiffness_N(const Parameters& par, double fz_N, bool load_sensitivity);

}  // namespace similarity

std::unique_ptr<SteadyStateModel> make_similarity_model(const TireData& data);

}  // namespace deckhand::tire_model
