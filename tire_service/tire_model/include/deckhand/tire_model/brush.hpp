// Brush / TreadSim contact-patch steady-state model (docs/physics.md 4.5).
//
// What: steady-state Fx, Fy, Mz from a discretised contact patch. The patch (half length a,
// width w) is split into `rows` rows across the width, each of `elements_per_row` tread
// elements along x. Each tread element is followed from the leading edge to the trailing edge
// (TreadSim, Pacejka, Tire and Vehicle Dynamics, 2nd/3rd ed., sec. 3.3): its base moves with
// the belt, its tip sticks to the road while the shear force stays below mu times its share
// of the normal load, and slides otherwise, its force clamped to the friction limit along the
// sliding direction of the tip.
//
// Frames and signs: tire_types.hpp (wheel frame W, x forward, y right, z down; Mz about +z at
// the contact centre, positive clockwise seen from above).
//
// Kinematics (velocities divided by |Vc|, Vc the contact-centre speed):
//   slip velocity      Vs = (-kappa cos(alpha), -sin(alpha))
//   belt speed         rho = (sgn(Vcx) + kappa) cos(alpha)            (= Vr / |Vc|)
//   spin of the base   omega = omega_turn + eps_gamma * omega_camber
//     omega_camber = -(rho / re) sin(gamma)         (= -Omega sin(gamma) / |Vc|, rigid-wheel spin)
//     omega_turn   = omega_z - omega_camber = psi_dot_W / |Vc|, with omega_z = -phi Vcx / |Vc|
//                    (tire_types.hpp puts the camber spin into phi; it is removed again here,
//                    so camber is never counted twice). turn_slip off: omega_turn = 0.
//   base velocity over the road at (x, y):  v_b = (Vs_x - omega y, Vs_y + omega x)
//   sticking tip, per unit belt travel s:   du/ds = -v_b / rho
//     i.e. du_x/ds = sigma_x + (omega/rho) y,  du_y/ds = sigma_y - (omega/rho) x,
//     sigma = -Vs / rho = (kappa/(1+kappa), tan(alpha)/(1+kappa)) the theoretical slip.
//   The small rotation of the deflection with the wheel frame (omega x u) is neglected
//   (|u| << a), as in Pacejka's brush model.
// Discretisation: element i sits at the centre x_i of its segment; the sticking deflection is
//   integrated exactly (midpoint of the linear rates), a sliding element's slip direction is
//   the base velocity at x_i and its force is the closest point on the friction limit in the
//   tread-compliance metric (implicit step: the tip slips along the friction force's reverse).
//   Pure-slip curves converge as 1/N^2 (N = 40: within 5e-4 mu Fz of the continuous brush).
// Camber: the rigid-wheel spin Omega sin(gamma) applied to the tread base is the brush's
//   camber mechanism: it gives each row the curved base line u_y = (sin(gamma)/re)(a^2-x^2)/2
//   (Pacejka 3.2, camber thrust toward the lean) and, across the rows, the longitudinal slip
//   differences of a cambered belt (row-dependent rolling radius). A real belt follows only a
//   fraction eps_gamma of it (Pacejka's camber reduction factor; MF 6.1 puts the remaining
//   part into the spin in the same way). eps_gamma is chosen so that the brush camber
//   stiffness eps C_Falpha a / (3 re) equals lateral.camber_stiffness_N_per_rad at Fz0
//   (eps = 1, the rigid belt, if the data give no camber stiffness).
// Turn slip: at zero slip angle a path curvature phi gives u_y = phi (a^2 - x^2)/2 per row,
//   dFy/dphi = C_Falpha a / 3 (Pacejka 3.2, single-row brush, Fy > 0 for phi > 0 here), and
//   the rows' opposite longitudinal forces make the spin (bore) moment opposing omega_z; it
//   saturates at mu sum q |r| when the whole patch slides (pivoting on the spot).
// Ply steer and conicity are not in this model (the transient wrapper applies them).
//
// Parameters from TireData.properties:
//   a(Fz) = a0 sqrt(Fz / Fz0): contact length of a flattened circle, a^2 ~ 2 R delta, with
//     a linear vertical spring delta ~ Fz (Pacejka 3.2 / ch. 9 approximation).
//   pressure per unit length q(x) = (3 Fz / (4 a)) (1 - (x/a)^2), split across the rows by a
//     lateral profile p(y) ~ 1 - (1 - edge_pressure_ratio)(y/b)^2 (uniform by default). The
//     element loads are normalised so that they sum to Fz exactly.
//   tread stiffness per unit length, split evenly across the rows:
//     c_py(Fz) = C_Falpha(Fz) / (2 a^2), c_px(Fz) = C_Fkappa(Fz) / (2 a^2)  (brush theory:
//     C_Falpha = 2 c_py a^2). C_Falpha(Fz) = C_Falpha0 g(Fz)/g(Fz0), g = sin(2 atan(Fz/c2)) from
//     load_sensitivity (linear g = Fz if c2 is 0); C_Fkappa follows the same ratio. The tread
//     stiffness is an effective one that includes the carcass compliance, which is why it
//     follows the data's bell-shaped load sensitivity.
//   The pneumatic trail of the brush is a/3 at small slip (the data's trail is not used).
//   effective rolling radius re = R0 - Fz / (3 kz) (Pacejka ch. 9: re about one third of the
//     vertical deflection below R0), the deflection limited to half of R0.
// Options: load_sensitivity off: F(slip, Fz) = (Fz/Fz0) F(slip, Fz0). turn_slip off: phi is
//   treated as 0 (no turn slip; camber still acts through gamma).
// Rolling backward (belt speed rho < 0: Vcx < 0, or kappa < -1 forward): by the symmetry of
//   the tire under a half turn about z (no ply steer / conicity): evaluate the forward-rolling
//   tire with Vs -> -Vs, rho -> -rho, omega unchanged, then Fx, Fy -> -Fx, -Fy, Mz unchanged.
//   The leading edge is then at the rear. Vcx = 0 counts as forward. A locked wheel (rho -> 0)
//   is regularised by a floor on rho relative to the slip velocity: the whole patch slides.
// Cost: rows * elements_per_row element updates per evaluate; no allocation, const, thread-safe.
#pragma once

#include <memory>

#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"

namespace deckhand::tire_model {

// Discretisation and pressure shape of the brush model.
struct BrushParameters {
  int rows = 5;                      // rows across the tread width (>= 1; 1 = single-row brush)
  int elements_per_row = 40;         // tread elements along each row (>= 2)
  double edge_pressure_ratio = 1.0;  // lateral pressure at the tread edge / at the centre (>= 0; 1 = uniform)
};

// Throws std::invalid_argument naming the field and value if the properties or parameters
// cannot define a brush (a, width, Fz0, R0, C_Falpha, C_Fkappa must be > 0).
std::unique_ptr<SteadyStateModel> make_brush_model(const TireData& data);
std::unique_ptr<SteadyStateModel> make_brush_model(const TireData& data, const BrushParameters& params);

}  // namespace deckhand::tire_model
