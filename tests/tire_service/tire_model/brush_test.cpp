// Physics tests of the brush / TreadSim steady-state model (brush.hpp), checked against the
// continuous brush theory (Pacejka, Tire and Vehicle Dynamics, ch. 3), limits and symmetries.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "deckhand/tire_model/brush.hpp"
#include "reference_tires.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::tire_model {
namespace {

using deckhand::numeric::kPi;
constexpr double kDeg = deckhand::numeric::kRadPerDeg;

// Seahawk main-wheel tire (data/tires/seahawk_main.yaml).
TireData seahawk_main() { return testing::reference_main_tire(); }

// Same tire with isotropic tread stiffness (c_px = c_py): the textbook combined-slip brush.
TireData isotropic_tire() {
  TireData d = seahawk_main();
  d.properties.longitudinal.slip_stiffness_N = d.properties.lateral.cornering_stiffness_N_per_rad;
  return d;
}

SlipInputs at_nominal(double alpha_rad = 0.0, double kappa = 0.0) {
  SlipInputs in;
  in.fz_N = testing::reference_main_tire().properties.nominal_load_N;  // Fz0
  in.mu = 0.9;
  in.alpha_rad = alpha_rad;
  in.kappa = kappa;
  return in;
}

// Continuous brush theory, parabolic pressure, pure side slip sigma = tan(alpha), with
// theta = C_Falpha / (3 mu Fz), lambda = theta |sigma| (Pacejka sec. 3.2):
//   Fy = mu Fz sgn(sigma) (3 lambda - 3 lambda^2 + lambda^3)   for lambda < 1, mu Fz sgn beyond
//   Mz = -mu Fz a sgn(sigma) lambda (1 - lambda)^3             for lambda < 1, 0 beyond
// (the adhesion zone is 2a(1 - lambda) long; Mz by integrating x times the force density).
double brush_fy(double sigma, double theta, double mu_fz) {
  const double l = std::min(theta * std::abs(sigma), 1.0);
  return std::copysign(mu_fz * (3.0 * l - 3.0 * l * l + l * l * l), sigma);
}
double brush_mz(double sigma, double theta, double mu_fz, double a) {
  const double l = std::min(theta * std::abs(sigma), 1.0);
  return -std::copysign(mu_fz * a * l * std::pow(1.0 - l, 3), sigma);
}

const SteadyStateOptions kDefault{};                 // load sensitivity on, turn slip off
const SteadyStateOptions kTurnSlip{true, true};      // with turn slip
const SteadyStateOptions kNoLoadSens{false, false};  // linear load scaling

// The reference tire's data-sheet values the brush theory is checked against.
const TireProperties& kMain = testing::reference_main_tire().properties;
const double kFz0 = kMain.nominal_load_N;
const double kA = kMain.contact_half_length_m;
const double kCalpha = kMain.lateral.cornering_stiffness_N_per_rad;
const double kCkappa = kMain.longitudinal.slip_stiffness_N;
const double kCgamma = kMain.lateral.camber_stiffness_N_per_rad;
constexpr double kMu = 0.9;  // deck friction of the test inputs
// Finite-difference step for small-slip stiffnesses: far below the first element's sliding
// slip (about 1/(2 N theta) ~ 2e-3), so the whole patch sticks.
constexpr double kSmallSlip = 1e-6;

double cornering_stiffness(const SteadyStateModel& m, const SteadyStateOptions& o = kDefault) {
  return (m.evaluate(at_nominal(kSmallSlip), o).fy_N - m.evaluate(at_nominal(-kSmallSlip), o).fy_N) /
         (2.0 * kSmallSlip);
}

TEST(BrushModel, NameAndNominalLoad) {
  const auto m = make_brush_model(seahawk_main());
  EXPECT_EQ(m->name(), "brush");
  EXPECT_DOUBLE_EQ(m->nominal_load_N(), kFz0);
}

TEST(BrushModel, SmallSlipCorneringStiffnessIsTwoCpASquaredForAnyN) {
  // The sticking deflection sigma (a - x) is linear in x; the element scheme integrates it
  // exactly, so 2 c_p a^2 = C_Falpha holds for every N up to the FD error.
  constexpr double kRelTol = 1e-6;  // central difference of an (exactly linear) curve
  for (int n : {4, 10, 40, 160}) {
    BrushParameters bp;
    bp.elements_per_row = n;
    const auto m = make_brush_model(seahawk_main(), bp);
    EXPECT_NEAR(cornering_stiffness(*m), kCalpha, kRelTol * kCalpha) << "N=" << n;
  }
}

TEST(BrushModel, SmallSlipLongitudinalStiffnessIsTwoCpxASquared) {
  constexpr double kRelTol = 1e-6;
  const auto m = make_brush_model(seahawk_main());
  const double c = (m->evaluate(at_nominal(0.0, kSmallSlip), kDefault).fx_N -
                    m->evaluate(at_nominal(0.0, -kSmallSlip), kDefault).fx_N) /
                   (2.0 * kSmallSlip);
  EXPECT_NEAR(c, kCkappa, kRelTol * kCkappa);
}

TEST(BrushModel, PneumaticTrailIsAThirdOfHalfLengthAndConvergesWithN) {
  // Continuous brush: t = a/3 at small slip. The midpoint sum of x (a - x) has error
  // O(dx^2), so the trail error must fall about 4x per doubling of N.
  std::vector<double> err;
  for (int n : {10, 20, 40, 80}) {
    BrushParameters bp;
    bp.elements_per_row = n;
    const auto m = make_brush_model(seahawk_main(), bp);
    const ForceMoment f = m->evaluate(at_nominal(kSmallSlip), kDefault);
    err.push_back(std::abs(-f.mz_Nm / f.fy_N - kA / 3.0));
  }
  EXPECT_LT(err[2], 1e-3 * kA);  // N = 40: trail within 0.1 % of a
  for (size_t i = 1; i < err.size(); ++i) {
    EXPECT_LT(err[i], err[i - 1] / 3.0) << "second-order convergence, step " << i;
  }
}

TEST(BrushModel, PureSideSlipFollowsAnalyticBrushCurve) {
  const double theta = kCalpha / (3.0 * kMu * kFz0);
  const double mu_fz = kMu * kFz0;
  // Discretisation tolerance: the stick/slide kink and the parabola are integrated by the
  // midpoint rule; O(1/N^2) ~ 1e-3 of mu Fz at N = 40, 4x smaller at N = 80.
  const struct {
    int n;
    double tol;
  } cases[] = {{40, 2e-3}, {80, 5e-4}};
  for (const auto& c : cases) {
    BrushParameters bp;
    bp.elements_per_row = c.n;
    const auto m = make_brush_model(seahawk_main(), bp);
    for (double alpha_deg = -30.0; alpha_deg <= 30.0; alpha_deg += 0.5) {
      const double alpha = alpha_deg * kDeg;
      const ForceMoment f = m->evaluate(at_nominal(alpha), kDefault);
      const double sigma = std::tan(alpha);
      EXPECT_NEAR(f.fy_N, brush_fy(sigma, theta, mu_fz), c.tol * mu_fz) << "alpha " << alpha_deg;
      EXPECT_NEAR(f.mz_Nm, brush_mz(sigma, theta, mu_fz, kA), c.tol * mu_fz * kA) << "alpha " << alpha_deg;
      EXPECT_DOUBLE_EQ(f.fx_N, 0.0);
    }
  }
}

TEST(BrushModel, PureLongitudinalSlipFollowsAnalyticBrushCurve) {
  // Same brush curve in sigma_x = kappa / (1 + kappa) with theta_x = C_Fkappa / (3 mu Fz).
  const double theta = kCkappa / (3.0 * kMu * kFz0);
  const double mu_fz = kMu * kFz0;
  constexpr double kTol = 2e-3;  // discretisation at N = 40, as for side slip
  const auto m = make_brush_model(seahawk_main());
  for (double kappa = -0.6; kappa <= 0.6; kappa += 0.01) {
    const ForceMoment f = m->evaluate(at_nominal(0.0, kappa), kDefault);
    EXPECT_NEAR(f.fx_N, brush_fy(kappa / (1.0 + kappa), theta, mu_fz), kTol * mu_fz) << kappa;
    EXPECT_DOUBLE_EQ(f.fy_N, 0.0);
    EXPECT_NEAR(f.mz_Nm, 0.0, 1e-9 * mu_fz * kA);  // rows symmetric about the centre line
  }
}

TEST(BrushModel, LateralPressureProfileGivesSumOfRowBrushes) {
  // Rows with loads w_j Fz and stiffness c/m each: Fy = sum_j F_brush(sigma; theta_j, mu w_j Fz)
  // with theta_j = (C_Falpha/m) / (3 mu w_j Fz), w_j ~ 1 - (1 - r) eta_j^2 normalised.
  BrushParameters bp;
  bp.rows = 4;
  bp.edge_pressure_ratio = 0.3;
  const auto m = make_brush_model(seahawk_main(), bp);
  double w[4], sum = 0.0;
  for (int j = 0; j < 4; ++j) {
    const double eta = -1.0 + (2.0 * j + 1.0) / 4.0;
    w[j] = 1.0 - (1.0 - bp.edge_pressure_ratio) * eta * eta;
    sum += w[j];
  }
  constexpr double kTol = 2e-3;  // discretisation at N = 40
  for (double alpha_deg = 0.5; alpha_deg <= 20.0; alpha_deg += 0.5) {
    const double sigma = std::tan(alpha_deg * kDeg);
    double expected = 0.0;
    for (double wj : w) {
      const double fz_row = kFz0 * wj / sum;
      expected += brush_fy(sigma, kCalpha / 4.0 / (3.0 * kMu * fz_row), kMu * fz_row);
    }
    EXPECT_NEAR(m->evaluate(at_nominal(alpha_deg * kDeg), kDefault).fy_N, expected, kTol * kMu * kFz0)
        << alpha_deg;
  }
}

TEST(BrushModel, SpinMomentStiffnessFromRowForces) {
  // Sticking rows at y_j under spin phi (kappa = alpha = 0): u_x = -phi y_j (a - x), so
  // Fx_j = -(C_Fkappa/m) phi y_j and Mz = -sum y_j Fx_j = C_Fkappa phi <y^2>, with the mean of
  // y_j^2 over m midpoint rows <y^2> = b^2 (1 - 1/m^2) / 3. The lateral part is symmetric in x.
  constexpr double kPhi = 1e-4;     // small: sticking
  constexpr double kRelTol = 1e-6;  // the row sum is exact; only the tip-offset terms remain
  const double b = 0.08;
  for (int rows : {2, 5}) {
    BrushParameters bp;
    bp.rows = rows;
    const auto m = make_brush_model(seahawk_main(), bp);
    SlipInputs in = at_nominal();
    in.phi_per_m = kPhi;
    const double expected = kCkappa * kPhi * b * b * (1.0 - 1.0 / (rows * rows)) / 3.0;
    EXPECT_NEAR(m->evaluate(in, kTurnSlip).mz_Nm, expected, kRelTol * expected) << rows;
  }
  // Camber (turn slip off) acts through eps_gamma of the rigid-wheel spin sin(gamma)/re, so the
  // camber moment is positive for gamma > 0 (opposite to a side-slip aligning torque with the
  // same Fy) in the same ratio Mz/Fy as a spin.
  const auto m = make_brush_model(seahawk_main());
  SlipInputs cam = at_nominal();
  cam.gamma_rad = 1e-4;
  SlipInputs spin = at_nominal();
  spin.phi_per_m = kPhi;
  const ForceMoment fc = m->evaluate(cam, kDefault), fs = m->evaluate(spin, kTurnSlip);
  EXPECT_GT(fc.mz_Nm, 0.0);
  EXPECT_NEAR(fc.mz_Nm / fc.fy_N, fs.mz_Nm / fs.fy_N, 1e-4 * fs.mz_Nm / fs.fy_N);
}

TEST(BrushModel, FullSlidingForceIsMuFz) {
  constexpr double kRelTol = 1e-9;  // element loads sum to Fz exactly; only rounding remains
  const auto m = make_brush_model(seahawk_main());
  const double mu_fz = kMu * kFz0;
  EXPECT_NEAR(m->evaluate(at_nominal(60 * kDeg), kDefault).fy_N, mu_fz, kRelTol * mu_fz);
  EXPECT_NEAR(m->evaluate(at_nominal(-89.9 * kDeg), kDefault).fy_N, -mu_fz, kRelTol * mu_fz);
  EXPECT_NEAR(m->evaluate(at_nominal(0.0, -1.0), kDefault).fx_N, -mu_fz, kRelTol * mu_fz);  // locked
  EXPECT_NEAR(m->evaluate(at_nominal(0.0, 3.0), kDefault).fx_N, mu_fz, kRelTol * mu_fz);    // spinning
  // Combined full sliding: isotropic tread: all elements slide in one direction -> |F| = mu Fz.
  const auto iso = make_brush_model(isotropic_tire());
  const ForceMoment c = iso->evaluate(at_nominal(50 * kDeg, -0.6), kDefault);
  EXPECT_NEAR(std::hypot(c.fx_N, c.fy_N), mu_fz, kRelTol * mu_fz);
  // Anisotropic tread: the sliding directions differ slightly along the patch, so the
  // resultant is just below the sum of the element limits.
  const ForceMoment d = m->evaluate(at_nominal(50 * kDeg, -0.6), kDefault);
  EXPECT_LE(std::hypot(d.fx_N, d.fy_N), mu_fz * (1 + kRelTol));
  EXPECT_GT(std::hypot(d.fx_N, d.fy_N), 0.999 * mu_fz);
}

TEST(BrushModel, SymmetryInSlipAngle) {
  const auto m = make_brush_model(seahawk_main());
  for (double alpha_deg : {0.3, 2.0, 7.0, 20.0, 89.0}) {
    for (double kappa : {0.0, -0.05, 0.1}) {
      const ForceMoment p = m->evaluate(at_nominal(alpha_deg * kDeg, kappa), kDefault);
      const ForceMoment n = m->evaluate(at_nominal(-alpha_deg * kDeg, kappa), kDefault);
      EXPECT_DOUBLE_EQ(p.fy_N, -n.fy_N);  // Fy odd
      EXPECT_DOUBLE_EQ(p.fx_N, n.fx_N);   // Fx even
      EXPECT_NEAR(p.mz_Nm, -n.mz_Nm, 1e-9 * std::abs(p.mz_Nm) + 1e-9);  // Mz odd
      EXPECT_GT(p.fy_N, 0.0);
    }
  }
}

TEST(BrushModel, IsotropicCombinedSlipFollowsTheoreticalSlipVector) {
  // Isotropic brush, no spin: every deflection is along sigma = (sigma_x, sigma_y), so
  // F = F_pure(|sigma|) sigma/|sigma| with the pure-slip brush curve (Pacejka sec. 3.2.3).
  const auto m = make_brush_model(isotropic_tire());
  const double theta = kCalpha / (3.0 * kMu * kFz0);
  const double mu_fz = kMu * kFz0;
  constexpr double kTol = 2e-3;  // discretisation, as in the pure-slip curve
  for (double kappa : {-0.9, -0.3, -0.05, 0.02, 0.1, 0.5}) {
    for (double alpha_deg : {1.0, 4.0, 10.0, 40.0}) {
      const double alpha = alpha_deg * kDeg;
      const double sx = kappa / (1.0 + kappa), sy = std::tan(alpha) / (1.0 + kappa);
      const double s = std::hypot(sx, sy);
      const double f_mag = brush_fy(s, theta, mu_fz);
      const ForceMoment f = m->evaluate(at_nominal(alpha, kappa), kDefault);
      EXPECT_NEAR(f.fx_N, f_mag * sx / s, kTol * mu_fz) << kappa << " " << alpha_deg;
      EXPECT_NEAR(f.fy_N, f_mag * sy / s, kTol * mu_fz) << kappa << " " << alpha_deg;
    }
  }
}

TEST(BrushModel, FullSlidingForceFollowsSlidingVelocity) {
  // Locked wheel: every tip slides at the slip velocity Vs = (Vcx, Vcy) (belt at rest), so
  // F = -mu Fz Vs/|Vs|, i.e. along (kappa, tan(alpha)) = (-1, tan(alpha)); also with the
  // anisotropic stiffness of the real data.
  const auto m = make_brush_model(seahawk_main());
  constexpr double kAngleTol = 1e-6;  // rad; exact up to the belt-speed floor
  for (double alpha_deg : {5.0, 30.0, 70.0, -45.0}) {
    const double alpha = alpha_deg * kDeg;
    const ForceMoment f = m->evaluate(at_nominal(alpha, -1.0), kDefault);
    EXPECT_NEAR(std::atan2(f.fy_N, f.fx_N), std::atan2(std::tan(alpha), -1.0), kAngleTol) << alpha_deg;
    EXPECT_NEAR(std::hypot(f.fx_N, f.fy_N), kMu * kFz0, 1e-9 * kMu * kFz0);
  }
  // Large combined slip while rolling: the tips slide at nearly the base slip velocity
  // -> force direction within a few degrees of -Vs (tip deflection rates are small).
  const double alpha = 60 * kDeg, kappa = -0.7;
  const ForceMoment f = m->evaluate(at_nominal(alpha, kappa), kDefault);
  EXPECT_NEAR(std::atan2(f.fy_N, f.fx_N), std::atan2(std::sin(alpha), kappa * std::cos(alpha)), 3 * kDeg);
}

TEST(BrushModel, TurnSlipLateralForceIsCalphaAOverThree) {
  // Sticking deflection u_y = phi (a^2 - x^2)/2 -> dFy/dphi = c_p 2a^3/3 = C_Falpha a / 3.
  constexpr double kPhi = 1e-4;     // 1/m, small: whole patch sticks
  constexpr double kRelTol = 2e-3;  // midpoint sum of x^2: relative error 1/(2 N^2) at N = 40
  const auto m = make_brush_model(seahawk_main());
  SlipInputs in = at_nominal();
  in.phi_per_m = kPhi;
  const double fy_p = m->evaluate(in, kTurnSlip).fy_N;
  in.phi_per_m = -kPhi;
  const double fy_n = m->evaluate(in, kTurnSlip).fy_N;
  const double expected = kCalpha * kA / 3.0;
  EXPECT_NEAR((fy_p - fy_n) / (2 * kPhi), expected, kRelTol * expected);
  EXPECT_GT(fy_p, 0.0);
  // Turn slip off: phi is ignored exactly.
  in.phi_per_m = 0.3;
  const ForceMoment off = m->evaluate(in, kDefault);
  const ForceMoment zero = m->evaluate(at_nominal(), kDefault);
  EXPECT_EQ(off.fy_N, zero.fy_N);
  EXPECT_EQ(off.mz_Nm, zero.mz_Nm);
}

// Saturated bore moment of a patch sliding everywhere about its centre, continuous 2-D
// integral mu int int q(x) / (2b) sqrt(x^2 + y^2) dx dy (uniform lateral pressure), by a fine
// midpoint rule independent of the model's element layout.
double continuous_bore_moment(double mu, double fz, double a, double b) {
  constexpr int kGrid = 800;
  double sum = 0.0;
  for (int i = 0; i < kGrid; ++i) {
    const double x = -a + (i + 0.5) * 2 * a / kGrid;
    const double q = 3 * fz / (4 * a) * (1 - (x / a) * (x / a));
    for (int j = 0; j < kGrid; ++j) {
      const double y = -b + (j + 0.5) * 2 * b / kGrid;
      sum += q / (2 * b) * std::hypot(x, y) * (2 * a / kGrid) * (2 * b / kGrid);
    }
  }
  return mu * sum;
}

TEST(BrushModel, SpinMomentOpposesSpinAndSaturates) {
  const auto m = make_brush_model(seahawk_main());
  const double fz = kFz0;
  const double a = kA;  // at Fz0
  const double b = 0.08;
  // phi < 0 rolling forward = clockwise spin (omega_z > 0): the moment must be < 0.
  SlipInputs in = at_nominal();
  double prev = 0.0;
  for (double phi : {-0.05, -0.5, -5.0, -50.0}) {
    in.phi_per_m = phi;
    const double mz = m->evaluate(in, kTurnSlip).mz_Nm;
    EXPECT_LT(mz, 0.0) << phi;
    EXPECT_LT(mz, prev) << "magnitude grows with spin " << phi;
    prev = mz;
  }
  // Pivoting on the spot (Vcx -> 0, |phi| -> infinity): the whole patch slides about its centre.
  const double sat = continuous_bore_moment(kMu, fz, a, b);
  for (double phi : {1e5, 1e9}) {
    in.phi_per_m = phi;
    const ForceMoment f = m->evaluate(in, kTurnSlip);
    // 5 rows resolve |y| coarsely: a few percent below the continuous patch (see RowsConverge).
    EXPECT_NEAR(f.mz_Nm, sat, 0.03 * sat) << phi;
    // Rolling at rho = 1 beside the spin leaves a lateral force of order 1/(phi a) of mu Fz.
    EXPECT_NEAR(f.fy_N, 0.0, 1e-4 * kMu * fz);
    in.phi_per_m = -phi;
    EXPECT_NEAR(m->evaluate(in, kTurnSlip).mz_Nm, -f.mz_Nm, 1e-9 * sat);
  }
}

TEST(BrushModel, MoreRowsConvergeToContinuousBoreMoment) {
  const double sat = continuous_bore_moment(kMu, kFz0, kA, 0.08);
  SlipInputs in = at_nominal();
  in.phi_per_m = 1e6;
  double prev_err = 1e300;
  for (int rows : {1, 3, 9, 27}) {
    BrushParameters bp;
    bp.rows = rows;
    bp.elements_per_row = 80;
    const auto m = make_brush_model(seahawk_main(), bp);
    const double err = std::abs(m->evaluate(in, kTurnSlip).mz_Nm - sat);
    EXPECT_LT(err, prev_err) << rows;
    prev_err = err;
  }
  EXPECT_LT(prev_err, 5e-3 * sat);  // 27 rows x 80 elements
}

TEST(BrushModel, CamberThrustTowardTheLeanWithDataStiffness) {
  const auto m = make_brush_model(seahawk_main());
  constexpr double kGamma = 1e-4;   // rad, small: sticking
  constexpr double kRelTol = 2e-3;  // discretisation of the parabolic base line, 1/(2N^2)
  SlipInputs in = at_nominal();
  in.gamma_rad = kGamma;
  const double fy_p = m->evaluate(in, kDefault).fy_N;
  in.gamma_rad = -kGamma;
  const double fy_n = m->evaluate(in, kDefault).fy_N;
  EXPECT_GT(fy_p, 0.0);
  EXPECT_NEAR(fy_p, -fy_n, 1e-9 * fy_p);
  EXPECT_NEAR((fy_p - fy_n) / (2 * kGamma), kCgamma, kRelTol * kCgamma);
  // A large camber still gives thrust toward the lean, below mu Fz.
  in.gamma_rad = 10 * kDeg;
  const double fy_big = m->evaluate(in, kDefault).fy_N;
  EXPECT_GT(fy_big, 0.0);
  EXPECT_LT(fy_big, kMu * kFz0);
}

TEST(BrushModel, CamberSpinInPhiIsNotCountedTwice) {
  // tire_types.hpp: phi includes the camber spin, phi = Omega sin(gamma)/Vcx when not
  // yawing. With turn slip on, that phi must give the same result as gamma alone with
  // turn slip off (no path curvature in either case).
  const auto m = make_brush_model(seahawk_main());
  SlipInputs in = at_nominal(2 * kDeg, 0.03);
  in.gamma_rad = 3 * kDeg;
  const double re = m->effective_rolling_radius_m(in.fz_N);
  const double omega_over_vcx = (1.0 + in.kappa) / re;
  const ForceMoment off = m->evaluate(in, kDefault);
  in.phi_per_m = omega_over_vcx * std::sin(in.gamma_rad);
  const ForceMoment on = m->evaluate(in, kTurnSlip);
  EXPECT_NEAR(on.fy_N, off.fy_N, 1e-9 * std::abs(off.fy_N));
  EXPECT_NEAR(on.fx_N, off.fx_N, 1e-9 * std::abs(off.fx_N));
  EXPECT_NEAR(on.mz_Nm, off.mz_Nm, 1e-9 * std::abs(off.mz_Nm) + 1e-9);
}

TEST(BrushModel, RollingBackwardBySymmetry) {
  // Half turn about z: the same tire rolling backward gives the same Fy for the same alpha
  // (tan(alpha) = -Vcy/|Vcx|), the aligning torque reverses (trail now at the front of W),
  // and Fx keeps the sign of kappa (kappa = -Vsx/|Vcx|).
  const auto m = make_brush_model(seahawk_main());
  for (double alpha_deg : {1.0, 5.0, 15.0}) {
    SlipInputs fwd = at_nominal(alpha_deg * kDeg);
    SlipInputs rev = fwd;
    rev.vcx_mps = -1.0;
    const ForceMoment f = m->evaluate(fwd, kDefault), r = m->evaluate(rev, kDefault);
    EXPECT_NEAR(r.fy_N, f.fy_N, 1e-9 * std::abs(f.fy_N));
    EXPECT_NEAR(r.mz_Nm, -f.mz_Nm, 1e-9 * std::abs(f.mz_Nm));
  }
  // Reverse braking (|Vr| < |Vcx|) has kappa > 0 and pushes forward; locked reverse is kappa = 1.
  SlipInputs rev = at_nominal(0.0, 0.05);
  rev.vcx_mps = -0.3;
  const double fx_brake = m->evaluate(rev, kDefault).fx_N;
  EXPECT_GT(fx_brake, 0.0);
  // Theoretical slip backward: sigma = kappa/(1 - kappa); small slip: Fx = C_Fkappa sigma.
  rev.kappa = 1e-6;
  EXPECT_NEAR(m->evaluate(rev, kDefault).fx_N, kCkappa * 1e-6 / (1 - 1e-6), 1e-5 * kCkappa * 1e-6);
  rev.kappa = 1.0;
  EXPECT_NEAR(m->evaluate(rev, kDefault).fx_N, kMu * kFz0, 1e-9 * kMu * kFz0);
  // Camber thrust toward the lean in both directions.
  SlipInputs cam = at_nominal();
  cam.gamma_rad = 2 * kDeg;
  cam.vcx_mps = -1.0;
  EXPECT_GT(m->evaluate(cam, kDefault).fy_N, 0.0);
}

TEST(BrushModel, LoadSensitivityOffScalesNominalCurves) {
  const auto m = make_brush_model(seahawk_main());
  for (double fz : {5000.0, 20000.0, 60000.0}) {
    for (double alpha_deg : {1.0, 6.0, 25.0}) {
      SlipInputs in = at_nominal(alpha_deg * kDeg, -0.02);
      in.gamma_rad = 1 * kDeg;
      const ForceMoment nominal = m->evaluate(in, kNoLoadSens);
      in.fz_N = fz;
      const ForceMoment f = m->evaluate(in, kNoLoadSens);
      EXPECT_NEAR(f.fy_N, fz / kFz0 * nominal.fy_N, 1e-12 * kFz0);
      EXPECT_NEAR(f.fx_N, fz / kFz0 * nominal.fx_N, 1e-12 * kFz0);
      EXPECT_NEAR(f.mz_Nm, fz / kFz0 * nominal.mz_Nm, 1e-12 * kFz0);
    }
  }
}

TEST(BrushModel, LoadSensitivityFollowsBellCurveAndSqrtContactLength) {
  // C_Falpha(Fz) = C_Falpha0 sin(2 atan(Fz/c2)) / sin(2 atan(Fz0/c2)); a = a0 sqrt(Fz/Fz0)
  // -> trail a/3 grows with sqrt(Fz); full sliding still gives mu Fz.
  const auto m = make_brush_model(seahawk_main());
  const double kC2 = kMain.load_sensitivity.c2_N;
  for (double fz : {10000.0, 60000.0}) {
    SlipInputs in = at_nominal(kSmallSlip);
    in.fz_N = fz;
    const ForceMoment p = m->evaluate(in, kDefault);
    in.alpha_rad = -kSmallSlip;
    const ForceMoment n = m->evaluate(in, kDefault);
    const double expected =
        kCalpha * std::sin(2 * std::atan(fz / kC2)) / std::sin(2 * std::atan(kFz0 / kC2));
    EXPECT_NEAR((p.fy_N - n.fy_N) / (2 * kSmallSlip), expected, 1e-6 * expected);
    const double a = kA * std::sqrt(fz / kFz0);
    EXPECT_NEAR(-p.mz_Nm / p.fy_N, a / 3.0, 1e-3 * a);  // discretisation, as the trail test
    in.alpha_rad = 80 * kDeg;
    EXPECT_NEAR(m->evaluate(in, kDefault).fy_N, kMu * fz, 1e-9 * kMu * fz);
  }
}

TEST(BrushModel, CharacteristicsMatchEvaluatedCurves) {
  const auto m = make_brush_model(seahawk_main());
  const SlipCharacteristics c = m->characteristics(kFz0, kMu, kDefault);
  EXPECT_NEAR(c.cornering_stiffness_N_per_rad, cornering_stiffness(*m), 1e-6 * kCalpha);
  EXPECT_NEAR(c.slip_stiffness_N, kCkappa, 1e-9 * kCkappa);
  EXPECT_NEAR(c.camber_stiffness_N_per_rad, kCgamma, 1e-9 * kCgamma);
  EXPECT_DOUBLE_EQ(c.peak_fy_N, kMu * kFz0);
  // Below the peak slip the force is below mu Fz, at it (continuous theory: full sliding)
  // the discretised curve is within 0.1 % of mu Fz.
  // (continuous brush at half the sliding slip: lambda ~ 0.5 -> Fy = 0.875 mu Fz)
  EXPECT_LT(m->evaluate(at_nominal(0.5 * c.peak_alpha_rad), kDefault).fy_N, 0.9 * kMu * kFz0);
  EXPECT_NEAR(m->evaluate(at_nominal(c.peak_alpha_rad), kDefault).fy_N, kMu * kFz0, 1e-3 * kMu * kFz0);
  EXPECT_NEAR(m->evaluate(at_nominal(0.0, c.peak_kappa), kDefault).fx_N, kMu * kFz0, 1e-3 * kMu * kFz0);
  const SlipCharacteristics lin = m->characteristics(2 * kFz0, kMu, kNoLoadSens);
  EXPECT_NEAR(lin.cornering_stiffness_N_per_rad, 2 * kCalpha, 1e-9 * kCalpha);
  EXPECT_NEAR(lin.peak_alpha_rad, c.peak_alpha_rad, 1e-12);
}

TEST(BrushModel, FiniteAndFrictionBoundedForExtremeInputs) {
  const auto m = make_brush_model(seahawk_main());
  int count = 0;
  for (double fz : {0.0, 1.0, kFz0, 5 * kFz0}) {
    for (double mu : {0.0, 0.9}) {
      for (double alpha : {-kPi / 2, -1.0, 0.0, 0.3, kPi / 2}) {
        for (double kappa : {-1.0, -0.999999, 0.0, 0.2, 50.0}) {
          for (double phi : {0.0, 3.0, -1e8}) {
            for (double vcx : {-1.0, 0.0, 1.0}) {
              for (const SteadyStateOptions& o : {kDefault, kTurnSlip, kNoLoadSens}) {
                SlipInputs in;
                in.fz_N = fz;
                in.mu = mu;
                in.alpha_rad = alpha;
                in.kappa = kappa;
                in.phi_per_m = phi;
                in.gamma_rad = 0.2;
                in.vcx_mps = vcx;
                const ForceMoment f = m->evaluate(in, o);
                ASSERT_TRUE(std::isfinite(f.fx_N) && std::isfinite(f.fy_N) && std::isfinite(f.mz_Nm));
                ASSERT_LE(std::hypot(f.fx_N, f.fy_N), mu * fz * (1 + 1e-9) + 1e-12);
                ++count;
              }
            }
          }
        }
      }
    }
  }
  EXPECT_GT(count, 0);
}

TEST(BrushModel, ConcurrentEvaluationsAgree) {
  // const evaluate with no shared scratch: two threads get bit-identical results.
  const auto m = make_brush_model(seahawk_main());
  auto run = [&](std::vector<double>& out) {
    for (int i = 0; i < 2000; ++i) {
      SlipInputs in = at_nominal(0.001 * i, -0.0002 * i);
      in.phi_per_m = 0.01 * i;
      out.push_back(m->evaluate(in, kTurnSlip).mz_Nm);
    }
  };
  std::vector<double> a, b, c;
  std::thread t1(run, std::ref(a)), t2(run, std::ref(b));
  t1.join();
  t2.join();
  run(c);
  EXPECT_EQ(a, c);
  EXPECT_EQ(b, c);
}

TEST(BrushModel, RejectsInvalidProperties) {
  TireData d = seahawk_main();
  d.properties.width_m = 0.0;  // the reference tire with one field made invalid
  EXPECT_THROW(make_brush_model(d), std::invalid_argument);
  BrushParameters bp;
  bp.rows = 0;
  EXPECT_THROW(make_brush_model(seahawk_main(), bp), std::invalid_argument);
}

}  // namespace
}  // namespace deckhand::tire_model
