// Physics tests of the Smiley & Horne model (smiley_horne.hpp). The S&H relations are written out
// here from their stated form; the data-sheet comparisons check the model against the project's
// independent reference numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "deckhand/tire_model/curve_analysis.hpp"
#include "deckhand/tire_model/smiley_horne.hpp"
#include "reference_tires.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::tire_model {
namespace {

using deckhand::numeric::kPi;
constexpr double kExact = 1e-12;      // relative: same closed form by another route
constexpr double kFiniteDiff = 1e-6;  // relative: central differences of a piecewise-linear law away from kinks

// The reference tires (data/tires/seahawk_main.yaml, seahawk_tail.yaml).
TireData main_tire() { return testing::reference_main_tire(); }
TireData tail_tire() { return testing::reference_tail_tire(); }

struct Fixture : ::testing::Test {
  TireData data = main_tire();
  std::unique_ptr<SteadyStateModel> model = make_smiley_horne_model(data);
  SteadyStateOptions opt;
  double fz0 = data.properties.nominal_load_N;
  double mu0 = data.properties.reference_mu;

  ForceMoment eval(double kappa, double alpha, double fz, double mu, double gamma = 0.0, double vcx = 1.0) const {
    SlipInputs in;
    in.kappa = kappa;
    in.alpha_rad = alpha;
    in.gamma_rad = gamma;
    in.fz_N = fz;
    in.mu = mu;
    in.vcx_mps = vcx;
    return model->evaluate(in, opt);
  }
};

using SmileyHorne = Fixture;

TEST_F(SmileyHorne, DerivedQuantitiesFollowTheStatedRelations) {
  const TireProperties& p = data.properties;
  for (double fz : {0.3 * fz0, fz0, 1.8 * fz0}) {
    const double d = 2 * p.unloaded_radius_m, w = p.width_m, delta = fz / p.vertical_stiffness_N_per_m;
    const double h = 0.85 * d * std::sqrt(delta / d - (delta / d) * (delta / d));
    const double L = w * (2.8 - 0.8 * delta / w);
    const double N = smiley_horne::kCorneringPowerCoefficient_per_rad * p.inflation_pressure_Pa * w * w *
                     (delta / w - 0.0875 * (delta / w) * (delta / w));
    const SmileyHorneDerived r = smiley_horne_derived(p, fz);
    EXPECT_NEAR(r.deflection_m, delta, kExact * delta);
    EXPECT_NEAR(r.footprint_half_length_m, h, kExact * h);
    EXPECT_NEAR(r.relaxation_length_m, L, kExact * L);
    EXPECT_NEAR(r.cornering_power_N_per_rad, N, kExact * N);
    EXPECT_NEAR(r.lateral_spring_constant_N_per_m * r.relaxation_length_m, N, kExact * N);  // k L = N
    EXPECT_NEAR(r.pneumatic_caster_m, 0.5 * h, kExact * h);
  }
}

TEST_F(SmileyHorne, ReproducesTheDataSheetAtNominalLoad) {
  // Independent reference: the data sheet's contact half length, sigma_alpha0 = C_Falpha / C_Fy,
  // C_Fy and C_Falpha. Tolerances are the agreement the empirical relations reach (header); the
  // tail tire's lateral spring constant is NOT reproduced (about 40 % high) and is not checked.
  for (const TireData& t : {main_tire(), tail_tire()}) {
    const TireProperties& p = t.properties;
    const SmileyHorneDerived r = smiley_horne_derived(p, p.nominal_load_N);
    const double sigma0 = p.lateral.cornering_stiffness_N_per_rad / p.lateral.carcass_stiffness_N_per_m;
    EXPECT_NEAR(r.footprint_half_length_m, p.contact_half_length_m, 0.12 * p.contact_half_length_m);
    EXPECT_NEAR(r.relaxation_length_m, sigma0, 0.20 * sigma0);
    EXPECT_NEAR(r.cornering_power_N_per_rad, p.lateral.cornering_stiffness_N_per_rad,
                0.16 * p.lateral.cornering_stiffness_N_per_rad);
  }
  const TireProperties& p = data.properties;
  const SmileyHorneDerived r = smiley_horne_derived(p, fz0);
  EXPECT_NEAR(r.lateral_spring_constant_N_per_m, p.lateral.carcass_stiffness_N_per_m,
              0.10 * p.lateral.carcass_stiffness_N_per_m);
  EXPECT_NEAR(r.relaxation_length_m, 0.456, 0.08 * 0.456);
  // C_N was calibrated on the main tire: 12 Fz0 per rad to 1 %.
  EXPECT_NEAR(r.cornering_power_N_per_rad, 12 * fz0, 0.01 * 12 * fz0);
}

TEST_F(SmileyHorne, LateralForceIsLinearBelowSaturation) {
  const double n = smiley_horne_derived(data.properties, fz0).cornering_power_N_per_rad;
  const double alpha_sat = mu0 * fz0 / n;
  for (double f : {-0.9, -0.3, 0.01, 0.5, 0.99}) {
    const ForceMoment fm = eval(0.0, f * alpha_sat, fz0, mu0);
    EXPECT_NEAR(fm.fy_N, n * f * alpha_sat, kExact * mu0 * fz0);
    // constant pneumatic caster below saturation
    EXPECT_NEAR(fm.mz_Nm, -0.5 * smiley_horne_derived(data.properties, fz0).footprint_half_length_m * fm.fy_N,
                kExact * mu0 * fz0);
  }
}

TEST_F(SmileyHorne, SaturatesAtTheFrictionLimit) {
  for (double alpha : {0.3, 0.8, 0.5 * kPi}) {
    EXPECT_NEAR(eval(0.0, alpha, fz0, mu0).fy_N, mu0 * fz0, kExact * mu0 * fz0);
    EXPECT_NEAR(eval(0.0, -alpha, fz0, 0.4).fy_N, -0.4 * fz0, kExact * fz0);
  }
  EXPECT_NEAR(eval(-1.0, 0.0, fz0, mu0).fx_N, -mu0 * fz0, kExact * mu0 * fz0);  // locked wheel slides
  // Combined: on the friction circle, along the linear-force direction.
  const ForceMoment fm = eval(0.5, 0.5, fz0, mu0);
  EXPECT_NEAR(std::hypot(fm.fx_N, fm.fy_N), mu0 * fz0, kExact * mu0 * fz0);
  const double c_k = data.properties.longitudinal.slip_stiffness_N;
  const double n = smiley_horne_derived(data.properties, fz0).cornering_power_N_per_rad;
  EXPECT_NEAR(fm.fy_N / fm.fx_N, n / c_k, kExact * n / c_k);
  // The aligning torque falls off once the patch slides.
  EXPECT_LT(std::abs(eval(0.0, 0.6, fz0, mu0).mz_Nm), std::abs(eval(0.0, 0.07, fz0, mu0).mz_Nm));
}

TEST_F(SmileyHorne, ClosedFormCharacteristicsMatchTheCurves) {
  for (bool ls : {true, false}) {
    opt.load_sensitivity = ls;
    for (double fz : {0.4 * fz0, fz0, 1.5 * fz0}) {
      const SlipCharacteristics n = numeric_characteristics(*model, fz, mu0, opt);
      const SlipCharacteristics c = model->characteristics(fz, mu0, opt);
      EXPECT_NEAR(c.cornering_stiffness_N_per_rad, n.cornering_stiffness_N_per_rad,
                  kFiniteDiff * n.cornering_stiffness_N_per_rad);
      EXPECT_NEAR(c.slip_stiffness_N, n.slip_stiffness_N, kFiniteDiff * n.slip_stiffness_N);
      EXPECT_NEAR(c.camber_stiffness_N_per_rad, n.camber_stiffness_N_per_rad,
                  kFiniteDiff * n.camber_stiffness_N_per_rad);
      EXPECT_NEAR(c.peak_fy_N, n.peak_fy_N, kExact * n.peak_fy_N);
      EXPECT_NEAR(c.peak_fx_N, n.peak_fx_N, kExact * n.peak_fx_N);
      // the saturation slip: the force there is the peak
      EXPECT_NEAR(eval(0.0, c.peak_alpha_rad, fz, mu0).fy_N, c.peak_fy_N, 1e-9 * c.peak_fy_N);
      EXPECT_NEAR(eval(c.peak_kappa, 0.0, fz, mu0).fx_N, c.peak_fx_N, 1e-9 * c.peak_fx_N);
    }
  }
}

TEST_F(SmileyHorne, LoadSensitivityOffScalesWithLoad) {
  opt.load_sensitivity = false;
  for (double ratio : {0.4, 1.9}) {
    for (double alpha : {-0.5, 0.02, 0.2}) {
      for (double kappa : {-0.3, 0.0, 0.05}) {
        const ForceMoment a = eval(kappa, alpha, ratio * fz0, mu0, 0.01);
        const ForceMoment b = eval(kappa, alpha, fz0, mu0, 0.01);
        EXPECT_NEAR(a.fx_N, ratio * b.fx_N, kExact * mu0 * fz0);
        EXPECT_NEAR(a.fy_N, ratio * b.fy_N, kExact * mu0 * fz0);
        EXPECT_NEAR(a.mz_Nm, ratio * b.mz_Nm, kExact * mu0 * fz0);
      }
    }
  }
}

TEST_F(SmileyHorne, OddInSlipAngleAndCasterReversesBackward) {
  for (double alpha : {0.02, 0.3}) {
    EXPECT_DOUBLE_EQ(eval(0.0, alpha, fz0, mu0).fy_N, -eval(0.0, -alpha, fz0, mu0).fy_N);
    EXPECT_DOUBLE_EQ(eval(0.0, alpha, fz0, mu0).mz_Nm, -eval(0.0, -alpha, fz0, mu0).mz_Nm);
    EXPECT_DOUBLE_EQ(eval(0.0, alpha, fz0, mu0, 0.0, -1.0).mz_Nm, -eval(0.0, alpha, fz0, mu0).mz_Nm);
  }
  EXPECT_GT(eval(0.0, 0.02, fz0, mu0).fy_N, 0.0);
  EXPECT_LT(eval(0.0, 0.02, fz0, mu0).mz_Nm, 0.0);
  EXPECT_DOUBLE_EQ(eval(0.0, 0.02, fz0, mu0, 0.0, 0.0).mz_Nm, 0.0);
  EXPECT_GT(eval(0.0, 0.0, fz0, mu0, 0.05).fy_N, 0.0);  // camber thrust toward the lean
}

TEST_F(SmileyHorne, FiniteAndFrictionBoundedAtAllInputs) {
  for (bool ts : {false, true}) {
    opt.turn_slip = ts;
    for (double fz : {0.0, 1.0, fz0, 10.0 * fz0, 1e9}) {
      for (double mu : {0.0, 0.5, 1.2}) {
        for (double kappa : {-1.0, -0.2, 0.0, 5.0}) {
          for (double alpha : {-0.5 * kPi, -0.1, 0.0, 0.4, 0.5 * kPi}) {
            for (double vcx : {-2.0, 0.0, 0.01, 3.0}) {
              const ForceMoment fm = eval(kappa, alpha, fz, mu, -0.1, vcx);
              ASSERT_TRUE(std::isfinite(fm.fx_N) && std::isfinite(fm.fy_N) && std::isfinite(fm.mz_Nm));
              EXPECT_LE(std::hypot(fm.fx_N, fm.fy_N), mu * fz * (1 + kExact));
            }
          }
        }
      }
    }
  }
  EXPECT_TRUE(std::isfinite(model->effective_rolling_radius_m(1e9)));
  EXPECT_LT(model->effective_rolling_radius_m(fz0), data.properties.unloaded_radius_m);
}

TEST_F(SmileyHorne, TurnSlipHasNoEffect) {
  SlipInputs in;
  in.alpha_rad = 0.05;
  in.fz_N = fz0;
  in.mu = mu0;
  in.phi_per_m = 4.0;
  SteadyStateOptions ts;
  ts.turn_slip = true;
  const ForceMoment a = model->evaluate(in, ts);
  in.phi_per_m = 0.0;
  const ForceMoment b = model->evaluate(in, opt);
  EXPECT_EQ(a.fy_N, b.fy_N);
  EXPECT_EQ(a.mz_Nm, b.mz_Nm);
}

TEST(SmileyHorneFactory, RejectsMissingDimensionsAndIsRegisteredByName) {
  TireData d = main_tire();
  d.properties.inflation_pressure_Pa = 0.0;
  EXPECT_THROW(make_smiley_horne_model(d), std::invalid_argument);
  EXPECT_THROW(smiley_horne_derived(d.properties, 1000.0), std::invalid_argument);
  EXPECT_EQ(make_smiley_horne_model(main_tire())->name(), "smiley_horne");
}

}  // namespace
}  // namespace deckhand::tire_model
