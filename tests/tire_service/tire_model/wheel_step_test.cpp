// The tire side of the frame seam (wheel_step.hpp): one frame of one wheel, and the force
// sensitivity the vehicle side linearises with, checked against the physics it must carry:
// at standstill a deflected patch is a spring C in parallel with the carcass damper c, so over a
// frame dt the end-of-frame force moves with the slip velocity by -(C dt + c); rolling on a
// steady tire the lateral force moves with Vcy by the cornering stiffness over the speed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "deckhand/tire_model/model_registry.hpp"
#include "deckhand/tire_model/tire_side.hpp"
#include "deckhand/tire_model/vehicle_tires.hpp"
#include "deckhand/tire_model/wheel_step.hpp"
#include "reference_tires.hpp"

namespace deckhand::tire_model {
namespace {

using testing::reference_main_tire;

constexpr double kDt_s = 1e-3;

struct MainWheel {
  std::unique_ptr<SteadyStateModel> steady = make_steady_state_model("mf", reference_main_tire());
  std::unique_ptr<TransientTireModel> transient = make_transient_model(*steady, reference_main_tire());
  WheelTire tire(bool with_transient) const {
    WheelTire w;
    w.steady = steady.get();
    w.transient = with_transient ? transient.get() : nullptr;
    const TireProperties& p = reference_main_tire().properties;
    w.rolling_resistance_coeff = p.longitudinal.rolling_resistance_coeff;
    w.carcass_stiffness_x_N_per_m = p.longitudinal.carcass_stiffness_N_per_m;
    w.carcass_stiffness_y_N_per_m = p.lateral.carcass_stiffness_N_per_m;
    return w;
  }
};

ContactKinematics at_rest() {
  ContactKinematics k;
  k.fz_N = reference_main_tire().properties.nominal_load_N;
  k.mu = reference_main_tire().properties.reference_mu;
  return k;
}

TEST(WheelStep, EqualsTheTransientModelsAdvance) {
  const MainWheel w;
  ContactKinematics k = at_rest();
  k.vcx_mps = 0.2;
  k.vcy_mps = -0.03;
  k.spin_radps = 0.55;
  TransientOptions opt;
  TransientState a, b;
  a.v_m() = b.v_m() = 0.004;
  TransientOutput out;
  w.transient->advance(b, k, opt, kDt_s, out);
  const WheelAnswer ans = step_wheel(w.tire(true), a, k, opt, kDt_s, true);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(ans.state.x, b.x);
  EXPECT_EQ(ans.force.fy_N, out.force.fy_N);
  EXPECT_EQ(ans.force.fx_N, out.force.fx_N);
  EXPECT_EQ(ans.force.mz_Nm, out.force.mz_Nm);
  EXPECT_EQ(ans.deflection_y_m, b.v_m());
  EXPECT_EQ(ans.rolling_resistance_N, out.rolling_resistance_N);
}

// Standstill, patch deflected well below sliding: dF/dVs = -(C dt + c) per axis. Rolling
// resistance off (its smooth sign would add its own slope in the spin). 2 %: the curve
// inversion's tolerance (1e-4 of the peak deflection) over the +-1 mm/s difference step.
TEST(WheelStep, SensitivityAtStandstillIsTheCarcassSpringOverTheFramePlusTheDamper) {
  const MainWheel w;
  const TireProperties& p = reference_main_tire().properties;
  TransientOptions opt;
  opt.rolling_resistance = false;
  TransientState s;
  s.v_m() = 0.002;
  s.u_m() = 0.001;
  const WheelAnswer a = step_wheel(w.tire(true), s, at_rest(), opt, kDt_s, true);
  const double cy = p.low_speed_damping_Ns_per_m;
  const double Cy = p.lateral.carcass_stiffness_N_per_m;
  const double Cx = p.longitudinal.carcass_stiffness_N_per_m;
  const double cx = cy * std::sqrt(Cx / Cy);  // contact_point_transient.hpp: same damping ratio
  const double re = w.steady->effective_rolling_radius_m(at_rest().fz_N);
  EXPECT_NEAR(a.sensitivity.at(kSensFy, kSensVcy), -(Cy * kDt_s + cy), 0.02 * (Cy * kDt_s + cy));
  EXPECT_NEAR(a.sensitivity.at(kSensFx, kSensVcx), -(Cx * kDt_s + cx), 0.02 * (Cx * kDt_s + cx));
  // Vsx = Vcx - re Omega: spinning up loads the patch forward.
  EXPECT_NEAR(a.sensitivity.at(kSensFx, kSensSpin), re * (Cx * kDt_s + cx), 0.02 * re * (Cx * kDt_s + cx));
  // Cross terms of a patch at rest without camber: small against the direct ones.
  EXPECT_LT(std::abs(a.sensitivity.at(kSensFy, kSensVcx)), 0.05 * (Cy * kDt_s + cy));
  EXPECT_LT(std::abs(a.sensitivity.at(kSensFx, kSensVcy)), 0.05 * (Cx * kDt_s + cx));
}

// A steady-state tire rolling at V: alpha = atan(-Vcy / V), so dFy/dVcy = -C_Falpha / V at zero slip.
TEST(WheelStep, SteadyTireSensitivityIsTheCorneringStiffnessOverTheSpeed) {
  const MainWheel w;
  ContactKinematics k = at_rest();
  k.vcx_mps = 2.0;
  k.spin_radps = k.vcx_mps / w.steady->effective_rolling_radius_m(k.fz_N);
  TransientOptions opt;
  TransientState s;
  const WheelAnswer a = step_wheel(w.tire(false), s, k, opt, kDt_s, true);
  const double c_alpha = w.steady->characteristics(k.fz_N, k.mu, opt.steady).cornering_stiffness_N_per_rad;
  // The regularised slip: tan(alpha) = -Vcy / sqrt(V^2 + v_reg^2).
  const double denom = std::sqrt(k.vcx_mps * k.vcx_mps + kSteadySlipSpeed_mps * kSteadySlipSpeed_mps);
  EXPECT_NEAR(a.sensitivity.at(kSensFy, kSensVcy), -c_alpha / denom, 1e-3 * c_alpha / denom);
  for (double v : s.x) EXPECT_EQ(v, 0.0);  // a steady tire has no state
}

TEST(WheelStep, WithoutSensitivityTheAnswerIsTheSameForceAndZeroSensitivity) {
  const MainWheel w;
  ContactKinematics k = at_rest();
  k.vcy_mps = 0.01;
  TransientOptions opt;
  TransientState a, b;
  const WheelAnswer with = step_wheel(w.tire(true), a, k, opt, kDt_s, true);
  const WheelAnswer without = step_wheel(w.tire(true), b, k, opt, kDt_s, false);
  EXPECT_EQ(with.force.fy_N, without.force.fy_N);
  EXPECT_EQ(a.x, b.x);
  for (double d : without.sensitivity.d) EXPECT_EQ(d, 0.0);
}

// Rolling backward a tire is the tire turned round rolling forward (magic_formula.hpp): at every
// wheel spin the longitudinal force is the forward one at the mirrored kinematics, reversed. The
// locked wheel is kappa = -1 rolling forward and +1 rolling backward (kappa = -Vsx/|Vcx|, Vsx = Vcx
// when locked); a wheel driven backward faster than it travels is |kappa| > 1 and must not be
// clamped at the forward locked wheel (docs/physics.md 3).
TEST(WheelStep, SteadyTireRollingBackwardIsTheTurnedTireRollingForwardAtAnyWheelSpin) {
  const MainWheel w;
  const double fz = reference_main_tire().properties.nominal_load_N;
  const double re = w.steady->effective_rolling_radius_m(fz);
  TransientOptions opt;
  opt.rolling_resistance = false;
  constexpr double kSpeed_mps = 2.0;
  // Rim speed over travel speed: driven hard, free rolling, braked, locked, turning against the travel.
  for (double rim_ratio : {3.0, 1.0, 0.5, 0.0, -1.0}) {
    ContactKinematics fwd = at_rest();
    fwd.vcx_mps = kSpeed_mps;
    fwd.spin_radps = rim_ratio * kSpeed_mps / re;
    ContactKinematics bwd = fwd;
    bwd.vcx_mps = -fwd.vcx_mps;
    bwd.spin_radps = -fwd.spin_radps;
    const SlipInputs sf = kinematic_slips(fwd, re);
    const SlipInputs sb = kinematic_slips(bwd, re);
    EXPECT_DOUBLE_EQ(sb.kappa, -sf.kappa) << "rim/travel " << rim_ratio;
    EXPECT_GE(sf.kappa, -1.0);
    EXPECT_LE(sb.kappa, 1.0);
    double rr = 0.0;
    const ForceMoment ff = steady_tire_force(w.tire(false), fwd, opt, rr);
    const ForceMoment fb = steady_tire_force(w.tire(false), bwd, opt, rr);
    EXPECT_NEAR(fb.fx_N, -ff.fx_N, 1e-9 * fz) << "rim/travel " << rim_ratio;
    if (rim_ratio == 3.0) {
      EXPECT_GT(ff.fx_N, 0.0);   // driven: traction forward, and backward reversed
    }
  }
  // Locked, rolling backward: exactly the locked limit +1 (denominator sqrt(Vcx^2 + v_reg^2)).
  ContactKinematics locked = at_rest();
  locked.vcx_mps = -kSpeed_mps;
  const double denom = std::sqrt(kSpeed_mps * kSpeed_mps + kSteadySlipSpeed_mps * kSteadySlipSpeed_mps);
  EXPECT_DOUBLE_EQ(kinematic_slips(locked, re).kappa, kSpeed_mps / denom);
}

// Ply steer and conicity of a steady-state tire rolling straight (ply_steer_conicity on). Physics
// (tire_side.hpp): conicity is the cone's force c Fz, the same in both rolling directions and of
// opposite sign on the other side; ply steer is a built-in slip angle, C_Falpha alpha_ps for small
// angles, reversing with the rolling direction and the same on both sides. The transient tire
// gives the same straight-rolling force.
TEST(WheelStep, SteadyTireAppliesPlySteerAndConicityOfItsSide) {
  TireData left = reference_main_tire();
  left.properties.effects.ply_steer_rad = 0.6 * 3.14159265358979323846 / 180.0;
  left.properties.effects.conicity_force_per_Fz = 0.01;
  const TireData right = on_other_side(left);
  const double fz = left.properties.nominal_load_N;
  TransientOptions opt;
  opt.ply_steer_conicity = true;
  double ply_left = 0.0;
  const TireData* const sides[] = {&left, &right};
  for (const TireData* side : sides) {
    const auto steady = make_steady_state_model("mf", *side);
    const auto transient = make_transient_model(*steady, *side);
    auto fy = [&](double vcx, const TransientTireModel* tr, const TransientOptions& o) {
      ContactKinematics k = at_rest();
      k.vcx_mps = vcx;
      k.spin_radps = vcx / steady->effective_rolling_radius_m(fz);
      TransientState s;
      return step_wheel(make_wheel_tire(*side, steady.get(), tr), s, k, o, kDt_s, false).force.fy_N;
    };
    const double fwd = fy(2.0, nullptr, opt), back = fy(-2.0, nullptr, opt);
    const double conicity = 0.5 * (fwd + back), ply = 0.5 * (fwd - back);
    EXPECT_NEAR(conicity, side->properties.effects.conicity_force_per_Fz * fz, 1e-9 * fz);
    const double c_alpha = steady->characteristics(fz, at_rest().mu, opt.steady).cornering_stiffness_N_per_rad;
    EXPECT_NEAR(ply, c_alpha * left.properties.effects.ply_steer_rad, 0.01 * c_alpha * left.properties.effects.ply_steer_rad);
    if (side == &left) ply_left = ply;
    else EXPECT_NEAR(ply, ply_left, 1e-9 * fz);   // ply steer is not mirrored
    EXPECT_NEAR(fwd, fy(2.0, transient.get(), opt), 1e-6 * fz);
    EXPECT_NEAR(back, fy(-2.0, transient.get(), opt), 1e-6 * fz);
    EXPECT_NEAR(fy(2.0, nullptr, TransientOptions{}), 0.0, 1e-9 * fz);   // effect off: a symmetric tire
  }
  EXPECT_LT(left.properties.effects.conicity_force_per_Fz * right.properties.effects.conicity_force_per_Fz, 0.0);
}

// Rolling resistance comes from the rolling carcass: Fx_rr = -f Fz in the direction the rim turns
// (Pacejka 2012 sec. 9.2), none for a locked wheel sliding (its drag is the slip force), full for a
// wheel spinning on the spot; steady and transient tires give the same at the same kinematics.
TEST(WheelStep, RollingResistanceFollowsTheRimSpeedForSteadyAndTransientTires) {
  const MainWheel w;
  const TireProperties& p = reference_main_tire().properties;
  const double fz = p.nominal_load_N;
  const double re = w.steady->effective_rolling_radius_m(fz);
  const double f_fz = p.longitudinal.rolling_resistance_coeff * fz;
  ASSERT_GT(f_fz, 0.0);
  struct Case {
    const char* what;
    double vcx, spin, expected;
  };
  const Case cases[] = {{"rolling forward", 2.0, 2.0 / re, -f_fz},
                        {"rolling backward", -2.0, -2.0 / re, f_fz},
                        {"locked, sliding", 1.0, 0.0, 0.0},
                        {"spinning on the spot", 0.0, 5.0, -f_fz}};
  for (const Case& c : cases) {
    ContactKinematics k = at_rest();
    k.vcx_mps = c.vcx;
    k.spin_radps = c.spin;
    for (bool transient : {false, true}) {
      TransientState s;
      const WheelAnswer a = step_wheel(w.tire(transient), s, k, TransientOptions{}, kDt_s, false);
      EXPECT_NEAR(a.rolling_resistance_N, c.expected, 1e-6 * f_fz) << c.what << (transient ? ", transient" : ", steady");
    }
  }
}

// The vehicle's tire side steps every wheel and keeps the states between frames.
TEST(VehicleTires, StepsEveryWheelAndKeepsItsStates) {
  const MainWheel w;
  VehicleTires tires({w.tire(true), w.tire(true), w.tire(true)}, TransientOptions{});
  VehicleTires::Kinematics kin{at_rest(), at_rest(), at_rest()};
  kin[1].vcy_mps = 0.01;   // only the second wheel scrubs
  VehicleTires::Answers out;
  for (int i = 0; i < 10; ++i) tires.step(kin, kDt_s, out);
  EXPECT_EQ(tires.states()[0].v_m(), 0.0);
  // Standstill, pure spring: v = -Vcy t.
  EXPECT_NEAR(tires.states()[1].v_m(), -0.01 * 10 * kDt_s, 1e-9);
  EXPECT_LT(out[1].force.fy_N, 0.0);
  tires.reset();
  EXPECT_EQ(tires.states()[1].v_m(), 0.0);
}

}  // namespace
}  // namespace deckhand::tire_model
