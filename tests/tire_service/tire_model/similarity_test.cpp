// Physics tests of the Similarity Method model (similarity.hpp). The nominal curves and the
// similarity identities are recomputed here from the published formulas (Pacejka 2006 sec.
// 4.3.2, thesis-form Magic Formula), not taken from the model.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "deckhand/tire_model/curve_analysis.hpp"
#include "deckhand/tire_model/similarity.hpp"
#include "reference_tires.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::tire_model {
namespace {

using deckhand::numeric::kPi;
constexpr double kExact = 1e-12;        // relative: same formula evaluated by a different route
constexpr double kFiniteDiff = 1e-6;    // relative: central differences, step 1e-5, smooth curves
constexpr double kPeakSearch = 1e-5;    // relative: golden-section peak location (flat maximum)

// The reference main-wheel tire (data/tires/seahawk_main.yaml).
TireData main_tire() { return testing::reference_main_tire(); }

struct Fixture : ::testing::Test {
  TireData data = main_tire();
  std::unique_ptr<SteadyStateModel> model = make_similarity_model(data);
  SteadyStateOptions opt;
  double fz0 = data.properties.nominal_load_N;
  double mu0 = data.properties.reference_mu;

  ForceMoment eval(double kappa, double alpha, double fz, double mu, double gamma = 0.0, double phi = 0.0,
                   double vcx = 1.0) const {
    SlipInputs in;
    in.kappa = kappa;
    in.alpha_rad = alpha;
    in.gamma_rad = gamma;
    in.phi_per_m = phi;
    in.fz_N = fz;
    in.mu = mu;
    in.vcx_mps = vcx;
    return model->evaluate(in, opt);
  }
};

// Thesis-form Magic Formula written out independently.
double magic(double s, double stiffness, double C, double D, double E) {
  const double B = stiffness / (C * D);
  return D * std::sin(C * std::atan(B * s - E * (B * s - std::atan(B * s))));
}
double trail(double s, const AligningProperties& a) {
  const double bs = a.trail_Bt_per_rad * s;
  return a.trail_at_zero_slip_m * std::cos(a.trail_shape_Ct * std::atan(bs - a.trail_Et * (bs - std::atan(bs))));
}
double bell(const TireProperties& p, double fz) {
  return p.load_sensitivity.c1_N_per_rad * std::sin(2.0 * std::atan(fz / p.load_sensitivity.c2_N));
}

using Similarity = Fixture;

TEST_F(Similarity, EqualsNominalCurvesAtNominalLoadAndFriction) {
  const TireProperties& p = data.properties;
  const double d0 = mu0 * fz0;
  for (double alpha_deg : {-80.0, -20.0, -3.0, 0.5, 4.0, 12.0, 45.0, 89.0}) {
    const double alpha = alpha_deg * kPi / 180.0;
    const double s = std::tan(alpha);
    const double fy = magic(s, p.lateral.cornering_stiffness_N_per_rad, p.lateral.shape_C, d0, p.lateral.curvature_E);
    const ForceMoment fm = eval(0.0, alpha, fz0, mu0);
    EXPECT_NEAR(fm.fy_N, fy, kExact * d0) << alpha_deg;
    EXPECT_NEAR(fm.mz_Nm, -trail(std::abs(s), p.aligning) * fy, kExact * d0) << alpha_deg;
    EXPECT_DOUBLE_EQ(fm.fx_N, 0.0);
  }
  for (double kappa : {-0.9, -0.3, -0.05, 0.02, 0.1, 0.5, 2.0}) {
    const double s = kappa / (1.0 + kappa);
    const double fx =
        magic(s, p.longitudinal.slip_stiffness_N, p.longitudinal.shape_C, d0, p.longitudinal.curvature_E);
    const ForceMoment fm = eval(kappa, 0.0, fz0, mu0);
    EXPECT_NEAR(fm.fx_N, fx, kExact * d0) << kappa;
    EXPECT_DOUBLE_EQ(fm.fy_N, 0.0);
  }
}

TEST_F(Similarity, DoublingFrictionDoublesPeakAndKeepsStiffness) {
  for (double fz : {0.5 * fz0, fz0, 1.6 * fz0}) {
    const SlipCharacteristics a = numeric_characteristics(*model, fz, 0.4, opt);
    const SlipCharacteristics b = numeric_characteristics(*model, fz, 0.8, opt);
    EXPECT_NEAR(b.peak_fy_N / a.peak_fy_N, 2.0, kPeakSearch);
    EXPECT_NEAR(b.peak_fx_N / a.peak_fx_N, 2.0, kPeakSearch);
    EXPECT_NEAR(b.cornering_stiffness_N_per_rad / a.cornering_stiffness_N_per_rad, 1.0, kFiniteDiff);
    EXPECT_NEAR(b.slip_stiffness_N / a.slip_stiffness_N, 1.0, kFiniteDiff);
    EXPECT_NEAR(b.peak_fy_N, 0.8 * fz, kPeakSearch * fz);  // the peak is mu Fz
  }
}

TEST_F(Similarity, SlopeAtZeroFollowsBellCurveAndProportionalSlipStiffness) {
  const TireProperties& p = data.properties;
  for (double fz : {0.2 * fz0, 0.7 * fz0, fz0, 1.5 * fz0, 2.5 * fz0}) {
    const SlipCharacteristics c = numeric_characteristics(*model, fz, mu0, opt);
    const double expected = p.lateral.cornering_stiffness_N_per_rad * bell(p, fz) / bell(p, fz0);
    EXPECT_NEAR(c.cornering_stiffness_N_per_rad, expected, kFiniteDiff * expected) << fz;
    const double expected_x = p.longitudinal.slip_stiffness_N * fz / fz0;
    EXPECT_NEAR(c.slip_stiffness_N, expected_x, kFiniteDiff * expected_x) << fz;
    const double expected_g = p.lateral.camber_stiffness_N_per_rad * bell(p, fz) / bell(p, fz0);
    EXPECT_NEAR(c.camber_stiffness_N_per_rad, expected_g, kFiniteDiff * expected_g) << fz;
  }
  // The data sheet's bell curve is consistent with its C_Falpha at Fz0 to 0.1 %.
  EXPECT_NEAR(bell(p, fz0), p.lateral.cornering_stiffness_N_per_rad, 1e-3 * p.lateral.cornering_stiffness_N_per_rad);
}

TEST_F(Similarity, PeakSlipShiftsAsTheIdentityPredicts) {
  const TireProperties& p = data.properties;
  const SlipCharacteristics nominal = numeric_characteristics(*model, fz0, mu0, opt);
  for (double fz : {0.5 * fz0, 1.8 * fz0}) {
    for (double mu : {0.3, 0.65, 1.1}) {
      const SlipCharacteristics c = numeric_characteristics(*model, fz, mu, opt);
      // sigma_peak = sigma_peak0 / lambda, lambda = (C(Fz)/C(Fz0)) (mu0 Fz0)/(mu Fz)
      const double lambda_y = (bell(p, fz) / bell(p, fz0)) * (mu0 * fz0) / (mu * fz);
      EXPECT_NEAR(std::tan(c.peak_alpha_rad), std::tan(nominal.peak_alpha_rad) / lambda_y,
                  kPeakSearch * std::tan(c.peak_alpha_rad));
      const double lambda_x = (fz / fz0) * (mu0 * fz0) / (mu * fz);
      const double s0 = nominal.peak_kappa / (1.0 + nominal.peak_kappa);
      const double s = c.peak_kappa / (1.0 + c.peak_kappa);
      EXPECT_NEAR(s, s0 / lambda_x, kPeakSearch * s);
    }
  }
}

TEST_F(Similarity, ClosedFormCharacteristicsMatchTheCurves) {
  for (bool ls : {true, false}) {
    opt.load_sensitivity = ls;
    for (double fz : {0.3 * fz0, fz0, 2.0 * fz0}) {
      for (double mu : {0.5, 0.9}) {
        const SlipCharacteristics n = numeric_characteristics(*model, fz, mu, opt);
        const SlipCharacteristics c = model->characteristics(fz, mu, opt);
        EXPECT_NEAR(c.cornering_stiffness_N_per_rad, n.cornering_stiffness_N_per_rad,
                    kFiniteDiff * n.cornering_stiffness_N_per_rad);
        EXPECT_NEAR(c.slip_stiffness_N, n.slip_stiffness_N, kFiniteDiff * n.slip_stiffness_N);
        EXPECT_NEAR(c.camber_stiffness_N_per_rad, n.camber_stiffness_N_per_rad,
                    kFiniteDiff * n.camber_stiffness_N_per_rad);
        EXPECT_NEAR(c.peak_fy_N, n.peak_fy_N, kPeakSearch * n.peak_fy_N);
        EXPECT_NEAR(c.peak_alpha_rad, n.peak_alpha_rad, kPeakSearch * n.peak_alpha_rad);
        EXPECT_NEAR(c.peak_fx_N, n.peak_fx_N, kPeakSearch * n.peak_fx_N);
        EXPECT_NEAR(c.peak_kappa, n.peak_kappa, kPeakSearch * n.peak_kappa);
      }
    }
  }
}

TEST_F(Similarity, AligningStiffnessScalesWithTrailRatioSqrtLoad) {
  const TireProperties& p = data.properties;
  const double h = 1e-5;
  for (double fz : {0.4 * fz0, fz0, 1.7 * fz0}) {
    const double cma = (eval(0.0, h, fz, mu0).mz_Nm - eval(0.0, -h, fz, mu0).mz_Nm) / (2 * h);
    const double cfa = p.lateral.cornering_stiffness_N_per_rad * bell(p, fz) / bell(p, fz0);
    const double expected = -p.aligning.trail_at_zero_slip_m * std::sqrt(fz / fz0) * cfa;
    EXPECT_NEAR(cma, expected, kFiniteDiff * std::abs(expected)) << fz;
  }
}

TEST_F(Similarity, LoadSensitivityOffScalesNominalCurvesWithLoad) {
  opt.load_sensitivity = false;
  for (double ratio : {0.3, 1.7}) {
    for (double mu : {0.5, 0.9}) {
      for (double alpha : {-0.6, 0.05, 0.3}) {
        for (double kappa : {-0.4, 0.0, 0.08}) {
          const ForceMoment a = eval(kappa, alpha, ratio * fz0, mu);
          const ForceMoment b = eval(kappa, alpha, fz0, mu);
          const double scale = mu * fz0;
          EXPECT_NEAR(a.fx_N, ratio * b.fx_N, kExact * scale);
          EXPECT_NEAR(a.fy_N, ratio * b.fy_N, kExact * scale);
          EXPECT_NEAR(a.mz_Nm, ratio * b.mz_Nm, kExact * scale);
        }
      }
    }
  }
}

TEST_F(Similarity, CombinedForceIsParallelToSlipVectorForIsotropicCurves) {
  // Same nominal curve in both directions: the force must lie along (sigma_x, sigma_y).
  TireData iso = main_tire();
  iso.properties.longitudinal.slip_stiffness_N = iso.properties.lateral.cornering_stiffness_N_per_rad;
  iso.properties.longitudinal.shape_C = iso.properties.lateral.shape_C;
  iso.properties.longitudinal.curvature_E = iso.properties.lateral.curvature_E;
  iso.properties.load_sensitivity = {0.0, 0.0};  // both stiffnesses proportional to Fz
  const auto m = make_similarity_model(iso);
  for (double kappa : {-0.5, -0.1, 0.05, 0.3}) {
    for (double alpha : {-0.7, -0.1, 0.02, 0.4}) {
      SlipInputs in;
      in.kappa = kappa;
      in.alpha_rad = alpha;
      in.fz_N = 0.8 * fz0;
      in.mu = 0.7;
      const ForceMoment fm = m->evaluate(in, opt);
      const double sx = kappa / (1 + kappa), sy = std::tan(alpha) / (1 + kappa);
      // cross product of F and sigma vanishes, F points along sigma
      EXPECT_NEAR(fm.fx_N * sy - fm.fy_N * sx, 0.0, kExact * in.mu * in.fz_N * std::hypot(sx, sy));
      EXPECT_GT(fm.fx_N * sx + fm.fy_N * sy, 0.0);
    }
  }
}

TEST_F(Similarity, CombinedSlipKeepsSmallSlipStiffnessAndReducesForces) {
  // At small combined slip each component is linear in its own slip; at large slip a braking
  // slip reduces the side force (friction ellipse).
  const double h = 1e-6;
  const double fy_lin = eval(0.001 * h, h, fz0, mu0).fy_N;
  EXPECT_NEAR(fy_lin / h, data.properties.lateral.cornering_stiffness_N_per_rad,
              kFiniteDiff * data.properties.lateral.cornering_stiffness_N_per_rad);
  const double fy_pure = eval(0.0, 0.1, fz0, mu0).fy_N;
  const double fy_braked = eval(-0.2, 0.1, fz0, mu0).fy_N;
  EXPECT_LT(std::abs(fy_braked), 0.5 * std::abs(fy_pure));
}

TEST_F(Similarity, ResultantNeverExceedsFrictionAndStaysFinite) {
  const double half_pi = 0.5 * kPi;
  for (bool ts : {false, true}) {
    opt.turn_slip = ts;
    for (double fz : {0.0, 1.0, 0.3 * fz0, fz0, 2.5 * fz0}) {
      for (double mu : {0.0, 0.3, 0.9, 1.2}) {
        for (double kappa : {-1.0, -0.999, -0.5, 0.0, 0.1, 3.0}) {
          for (double alpha : {-half_pi, -1.0, -0.1, 0.0, 0.2, 1.3, half_pi}) {
            for (double vcx : {-1.0, 0.0, 2.0}) {
              for (double phi : {-20.0, 0.0, 3.0}) {
                const ForceMoment fm = eval(kappa, alpha, fz, mu, 0.05, phi, vcx);
                ASSERT_TRUE(std::isfinite(fm.fx_N) && std::isfinite(fm.fy_N) && std::isfinite(fm.mz_Nm));
                EXPECT_LE(std::hypot(fm.fx_N, fm.fy_N), mu * fz * (1.0 + kExact) + kExact);
              }
            }
          }
        }
      }
    }
  }
}

TEST_F(Similarity, LockedWheelSlidesAtTheFrictionForce) {
  const ForceMoment fm = eval(-1.0, 0.0, fz0, mu0);
  EXPECT_LT(fm.fx_N, 0.0);
  // Fully sliding: the MF curve at large slip tends to D sin(C pi/2) (E = 0 here).
  const double expected = -mu0 * fz0 * std::sin(data.properties.longitudinal.shape_C * 0.5 * kPi);
  EXPECT_NEAR(fm.fx_N, expected, 1e-3 * mu0 * fz0);  // sigma = 999 is not infinite: atan(B 999) off pi/2 by 1e-4
}

TEST_F(Similarity, LateralForceAndMomentAreOddInSlipAngleWithoutCamber) {
  for (double alpha : {0.01, 0.1, 0.5, 1.2}) {
    for (double kappa : {0.0, -0.2, 0.1}) {
      const ForceMoment a = eval(kappa, alpha, 0.7 * fz0, 0.8);
      const ForceMoment b = eval(kappa, -alpha, 0.7 * fz0, 0.8);
      EXPECT_DOUBLE_EQ(a.fy_N, -b.fy_N);
      EXPECT_DOUBLE_EQ(a.mz_Nm, -b.mz_Nm);
      EXPECT_DOUBLE_EQ(a.fx_N, b.fx_N);
    }
  }
  EXPECT_GT(eval(0.0, 0.1, fz0, mu0).fy_N, 0.0);   // alpha > 0 -> Fy > 0 (tire_types.hpp)
  EXPECT_LT(eval(0.0, 0.1, fz0, mu0).mz_Nm, 0.0);  // aligning torque turns the wheel toward travel
}

TEST_F(Similarity, CamberThrustTowardTheLean) {
  EXPECT_GT(eval(0.0, 0.0, fz0, mu0, 0.05).fy_N, 0.0);
  EXPECT_LT(eval(0.0, 0.0, fz0, mu0, -0.05).fy_N, 0.0);
}

TEST_F(Similarity, TrailReversesWhenRollingBackward) {
  const ForceMoment fwd = eval(0.0, 0.1, fz0, mu0, 0.0, 0.0, 1.0);
  const ForceMoment back = eval(0.0, 0.1, fz0, mu0, 0.0, 0.0, -1.0);
  const ForceMoment still = eval(0.0, 0.1, fz0, mu0, 0.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(back.fy_N, fwd.fy_N);
  EXPECT_DOUBLE_EQ(back.mz_Nm, -fwd.mz_Nm);
  EXPECT_DOUBLE_EQ(still.mz_Nm, 0.0);
}

// phi contains the camber spin Omega sin(gamma) / Vcx = (1 + kappa sgn(Vcx)) sin(gamma) / re
// (tire_types.hpp). A cambered wheel rolling without yaw rate has no turn slip (its path is
// straight): turn slip on must give what turn slip off gives, the camber counted once.
TEST_F(Similarity, CamberWithoutYawRateGivesTheSameForceWithTurnSlipOnAndOff) {
  const double re = model->effective_rolling_radius_m(fz0);
  for (double vcx : {1.0, -1.0})
    for (double kappa : {0.0, 0.04})
      for (double gamma : {0.05, -0.03}) {
        const double phi = (1.0 + kappa * vcx) * std::sin(gamma) / re;   // yaw rate 0, |vcx| = 1
        opt.turn_slip = false;
        const ForceMoment off = eval(kappa, 0.02, fz0, mu0, gamma, phi, vcx);
        opt.turn_slip = true;
        const ForceMoment on = eval(kappa, 0.02, fz0, mu0, gamma, phi, vcx);
        EXPECT_NEAR(on.fy_N, off.fy_N, kExact * fz0) << "vcx " << vcx << " kappa " << kappa << " gamma " << gamma;
        EXPECT_NEAR(on.fx_N, off.fx_N, kExact * fz0);
        EXPECT_NEAR(on.mz_Nm, off.mz_Nm, kExact * fz0 * data.properties.unloaded_radius_m);
      }
}

TEST_F(Similarity, TurnSlipOffIgnoresPhi) {
  const ForceMoment a = eval(0.05, 0.1, fz0, mu0, 0.0, 5.0);
  const ForceMoment b = eval(0.05, 0.1, fz0, mu0, 0.0, 0.0);
  EXPECT_EQ(a.fx_N, b.fx_N);
  EXPECT_EQ(a.fy_N, b.fy_N);
  EXPECT_EQ(a.mz_Nm, b.mz_Nm);
}

TEST_F(Similarity, TurnSlipLowersTheLateralPeakByZeta) {
  opt.turn_slip = true;
  const TireProperties& p = data.properties;
  for (double phi : {0.5, 2.0, -3.0}) {
    double peak = 0.0;
    for (int i = -2000; i <= 2000; ++i) {
      peak = std::max(peak, std::abs(eval(0.0, 0.499 * kPi * i / 2000.0, fz0, mu0, 0.0, phi).fy_N));
    }
    const double q = p.turn_slip.lateral_peak_reduction_q * p.unloaded_radius_m * std::abs(phi);
    const double zeta = std::cos(std::atan(q));
    EXPECT_LT(peak, mu0 * fz0);
    EXPECT_NEAR(peak, zeta * mu0 * fz0, 1e-4 * mu0 * fz0);  // grid of 0.045 deg near a flat peak
  }
}

TEST_F(Similarity, TurnSlipForceHasTheDataSheetStiffness) {
  opt.turn_slip = true;
  const double h = 1e-5;
  const double dfy = (eval(0.0, 0.0, fz0, mu0, 0.0, h).fy_N - eval(0.0, 0.0, fz0, mu0, 0.0, -h).fy_N) / (2 * h);
  const double expected = data.properties.turn_slip.turn_slip_stiffness_N_m;
  EXPECT_NEAR(dfy, expected, kFiniteDiff * expected);
}

TEST_F(Similarity, BoreMomentOpposesSpinAndSaturates) {
  opt.turn_slip = true;
  TireData no_trail = main_tire();
  no_trail.properties.aligning.trail_at_zero_slip_m = 0.0;  // isolate the spin moment
  const auto m = make_similarity_model(no_trail);
  const double msat = no_trail.properties.turn_slip.spin_moment_saturation_Nm;
  auto mz = [&](double omega_z, double vcx, double mu) {
    SlipInputs in;
    in.fz_N = fz0;
    in.mu = mu;
    in.vcx_mps = vcx;
    in.phi_per_m = -omega_z / vcx;  // tire_types.hpp
    return m->evaluate(in, opt).mz_Nm;
  };
  for (double vcx : {1.0, -0.5}) {
    EXPECT_LT(mz(0.3, vcx, mu0), 0.0);  // yawing clockwise (+z down): moment counter-clockwise
    EXPECT_GT(mz(-0.3, vcx, mu0), 0.0);
    // saturation: |M| grows monotonically toward M_sat and never exceeds it
    double prev = 0.0;
    for (double w : {0.01, 0.1, 1.0, 10.0, 1000.0}) {
      const double v = std::abs(mz(w, vcx, mu0));
      EXPECT_GT(v, prev);
      EXPECT_LE(v, msat);
      prev = v;
    }
    EXPECT_NEAR(std::abs(mz(1e4, vcx, mu0)), msat, 1e-3 * msat);
    // saturation level scales with mu Fz
    EXPECT_NEAR(std::abs(mz(1e4, vcx, 0.45)), 0.5 * msat, 1e-3 * msat);
  }
}

TEST(SimilarityFactory, RejectsMissingProperties) {
  TireData d = main_tire();
  d.properties.reference_mu = 0.0;  // the reference tire with one field made invalid
  EXPECT_THROW(make_similarity_model(d), std::invalid_argument);
  d = main_tire();
  d.properties.lateral.cornering_stiffness_N_per_rad = -1.0;
  EXPECT_THROW(make_similarity_model(d), std::invalid_argument);
  EXPECT_EQ(make_similarity_model(main_tire())->name(), "similarity");
}

}  // namespace
}  // namespace deckhand::tire_model
