// Magic Formula 6.1 steady-state tire model (registry name "mf"): combined-slip Fx, Fy, Mz
// with camber, turn slip (weighting functions zeta_0..zeta_8) and the spin (bore) moment.
// Equations: Pacejka, Tire and Vehicle Dynamics, 3rd ed. (2012), sec. 4.3.2 (4.E1-4.E78) and
// sec. 4.3.3 (turn slip, 4.75-4.106); Besselink, Schmeitz, Pacejka (2010), VSD 48 sup1, appendix
// (MF 6.1, eqs. A1-A60). Coefficient names: magic_formula_coefficients.hpp.
//
// SIGN CONVENTION. The coefficients are in the .tir (ISO-W / TYDEX) frame: x forward, y left,
// z up. Our wheel frame W (tire_types.hpp) is x forward, y right, z down. Mapping:
//   kappa_MF = kappa,  alpha_MF = alpha (both definitions coincide: tan(alpha) = -Vcy_W/|Vcx|
//   = +Vcy_ISO/|Vcx|),  gamma_MF = gamma (a rotation about x, top of the wheel to the right in
//   both frames),
//   Fx = Fx_MF,  Fy = -Fy_MF,  Mz = -Mz_MF.
//   So with the usual PKY1 < 0: Fy > 0 for alpha > 0; PKY6 < 0: camber thrust toward the lean
//   (Fy > 0 for gamma > 0); aligning torque Mz < 0 for small alpha > 0.
// Spin: our input phi = -(psi_dot_W - Omega sin(gamma)) / Vcx (psi_dot_W about +z down) contains
//   the full camber spin. MF 6.1's spin is phi_MF = -(psi_dot - (1 - eps_gamma) Omega sin(gamma))/Vc
//   (Pacejka eq. 4.76, with psi_dot about the downward normal, the frame of its derivation: then a
//   camber gamma and a spin phi = sin(gamma)/R0 act alike, which is what makes the zeta_0 = 0 /
//   zeta_4 camber route equal the zeta_0 = 1 route). Hence
//     phi_MF = phi - eps_gamma * (1 + kappa) sin(gamma) / Re,   Omega / Vcx = (1 + kappa) / Re (rolling forward),
//     phi_t  = phi - (1 + kappa) sin(gamma) / Re   (pure turn slip -psi_dot/Vcx, used by Mz_phi,90).
//   phi > 0 (turning counter-clockwise seen from above) acts like positive camber: Fy > 0; the spin
//   moment opposes the spin (Mz > 0 for phi > 0 when QDZ8 < 0, as in fitted tires and in the
//   files mf_from_properties writes). MFeval's input phit has the opposite sign (phi = -phit_MFeval
//   at zero camber). The turn-slip moment follows the book, not MFeval 4.0, where the two differ
//   (Kzgr0 of 4.99, the spin phi in Drp 4.93, Fy' of 4.E74 at phi = 0, eps_r in 4.98 and 4.104, EDrp =
//   QDRP2 of 4.97): docs/mf_turn_slip.md, equation by equation.
// TYRESIDE is metadata only: the coefficients are used as given, for the side they were
//   measured on (a left/right mirror, if needed, is the caller's choice of coefficient set).
//
// Further choices (documented deviations / simplifications):
//  - Friction: lambda_mu = mu / reference_mu multiplies LMUX and LMUY (both directions), so the
//    peaks, trail slope Bt and residual-torque slope Br follow the road friction.
//  - Inflation pressure: constant, the file's INFLPRES (NOMPRES if INFLPRES is 0): dpi fixed.
//  - Speed: only the sign of vcx is used (sgn(0) = +1); no VXLOW low-speed reduction, no speed
//    dependent friction (LMUV = 0), no input clipping to the file's validity ranges.
//  - alpha* = tan(alpha), gamma* = sin(gamma) (4.E3, 4.E4), cos(alpha') = cos(alpha): the equations
//    are evaluated rolling forward only. ROLLING BACKWARD (Vcx < 0) is the tire turned 180 deg about
//    the vertical axis rolling forward, i.e. the other-side tire (tire_side.hpp) seen from behind:
//    F(kappa, alpha, gamma, phi) = (-Fx, -Fy, Mz) of on_other_side() forward at (-kappa, -alpha, -gamma,
//    -phi), which with the side mirror is (-Fx, Fy, -Mz) of this tire forward at (-kappa, alpha, gamma,
//    phi). So side slip, camber thrust and the turn-slip force keep their sign (camber and phi are the
//    path curvature, the same in both directions: the brush model's curved base line), the trail, the
//    residual and the spin moment reverse (the spin moment opposes omega_z in both directions), and
//    kappa > 0 rolling backward (braking) takes the braking branch. The MF offsets act as the side
//    mirror treats them (like conicity). The book's alpha* = tan(alpha) sgn(Vcx) with Fy0 reversed
//    reversed the camber thrust as well (docs/physics.md 4.1).
//  - Combined-slip equivalent trail/residual angles (4.E77-78) use tan of the angle clamped to
//    +-(pi/2 - 1e-9) so that they stay finite at |alpha| -> 90 deg.
//  - MF 5.2 files (FITTYP 6/21): the MF 6.1 equations except the two MF 5.2 ones (MF-Tyre manual, as
//    MFeval): SHy = (PHY1 + PHY2 dfz) LHY + PHY3 gamma* LKYC (no camber-stiffness shift), and
//    Mz = -t (Fy - SVyk) + Mzr + s Fx. LGAY/LGAZ (MF 5.2 camber scale factors) are not used.
//  - Options: turn_slip off -> phi = 0 and all zeta = 1 exactly (zeta_0 = 1); load_sensitivity off
//    -> F(slip, Fz) = (Fz / Fz0) F(slip, Fz0) for Fx, Fy and Mz, Fz0 = FNOMIN * LFZO.
//  - fz <= 0 gives zero force and moment.
// characteristics(): cornering, slip and camber stiffness in closed form (derivatives of the
// Magic Formula at zero slip, shifts included); peaks over alpha > 0 and kappa > 0 (as
// numeric_characteristics) in closed form: C atan(u) = pi/2 solved for the slip by Newton, once
// in the constructor when the curve's E does not depend on the load (no PEY2; no PEX2, PEX3);
// or the curve end at 90 deg / kappa = 1 when the curve has no interior peak (C <= 1).
#pragma once

#include <memory>

#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"

namespace deckhand::tire_model {

// The slip-angle and camber arguments of the equations (MFeval's use-mode tens digit).
enum class MfSlipArguments {
  tangent,   // Pacejka 4.E3, 4.E4: alpha* = tan(alpha), gamma* = sin(gamma), cos(alpha') = cos(alpha) (forward).
             // The book's MF 6.1 and the project's model (every tire built by the registry).
  angle,     // alpha* = alpha, gamma* = gamma (MFeval use mode x1x, the TNO MF-Tyre convention): for
             // comparing with such references; rolling-direction handling as in `tangent`.
};

// Builds the model from data.mf (data.properties is not used).
std::unique_ptr<SteadyStateModel> make_magic_formula_model(const TireData& data);   // MfSlipArguments::tangent
std::unique_ptr<SteadyStateModel> make_magic_formula_model(const TireData& data, MfSlipArguments args);

}  // namespace deckhand::tire_model
