// The tire on the other side of the vehicle (tire_side.hpp) and the three wheels' models
// (wheel_models.hpp): mirror symmetry of every model term by term, conicity mirrored and ply steer
// kept by the transient model, and which main gets which data.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "deckhand/tire_io/tir_magic_formula.hpp"
#include "deckhand/tire_model/magic_formula.hpp"
#include "deckhand/tire_model/mf_from_properties.hpp"
#include "deckhand/tire_model/model_registry.hpp"
#include "deckhand/tire_model/tire_side.hpp"
#include "deckhand/tire_model/wheel_models.hpp"
#include "reference_tires.hpp"
#include "slip_grid.hpp"

namespace deckhand::tire_model {
namespace {

constexpr double kMirrorTol = 1e-9;   // relative to Fz (N) and Fz R0 (N m): rounding only

MagicFormulaCoefficients fixture_61() {
  return tire_io::read_tir_magic_formula(std::string(DECKHAND_TEST_DATA_DIR) + "/tir/MagicFormula61_Parameters.tir");
}

TireData with_mf(const MagicFormulaCoefficients& mf) {
  TireData d;
  d.mf = mf;
  return d;
}

// Largest violation of the mirror relation Fx_R(k, -a, -g, -phi) = Fx_L, Fy_R = -Fy_L, Mz_R = -Mz_L
// over a grid of slips, camber, spin and load, turn slip off and on, normalised by Fz (Mz by Fz R0).
double mirror_violation(const SteadyStateModel& left, const SteadyStateModel& right, double r0) {
  double worst = 0.0;
  const double fz0 = left.nominal_load_N();
  testing::for_each_slip_grid_point(fz0, [&](const SteadyStateOptions& o, SlipInputs in) {
    in.mu = 0.9;
    const ForceMoment l = left.evaluate(in, o);
    in.alpha_rad = -in.alpha_rad;
    in.gamma_rad = -in.gamma_rad;
    in.phi_per_m = -in.phi_per_m;
    const ForceMoment r = right.evaluate(in, o);
    const double fz = in.fz_N;
    worst = std::max({worst, std::abs(r.fx_N - l.fx_N) / fz, std::abs(r.fy_N + l.fy_N) / fz,
                      std::abs(r.mz_Nm + l.mz_Nm) / (fz * r0)});
  });
  return worst;
}

// Each mirrored MF coefficient on its own (the others of that list zero): the other-side tire is the
// exact mirror image, and the unmirrored tire is not (the coefficient does act on the grid).
// QSX1 (overturning moment) and CONICITY_FORCE_PER_FZ are not outputs of the steady model.
TEST(TireSide, MagicFormulaOfTheOtherSideIsTheMirrorImageTermByTerm) {
  MagicFormulaCoefficients base = fixture_61();
  base.SSZ2 = 0.02;   // Fx moment arm terms so that SSZ1 acts with Fy and camber too
  base.SSZ3 = 0.05;
  const std::vector<std::pair<const char*, double MagicFormulaCoefficients::*>> mirrored = {
      {"PHY1", &MagicFormulaCoefficients::PHY1}, {"PHY2", &MagicFormulaCoefficients::PHY2},
      {"PVY1", &MagicFormulaCoefficients::PVY1}, {"PVY2", &MagicFormulaCoefficients::PVY2},
      {"PEY3", &MagicFormulaCoefficients::PEY3}, {"RBY3", &MagicFormulaCoefficients::RBY3},
      {"RVY1", &MagicFormulaCoefficients::RVY1}, {"RVY2", &MagicFormulaCoefficients::RVY2},
      {"RHX1", &MagicFormulaCoefficients::RHX1}, {"QHZ1", &MagicFormulaCoefficients::QHZ1},
      {"QHZ2", &MagicFormulaCoefficients::QHZ2}, {"QEZ4", &MagicFormulaCoefficients::QEZ4},
      {"QBZ4", &MagicFormulaCoefficients::QBZ4}, {"QDZ3", &MagicFormulaCoefficients::QDZ3},
      {"QDZ6", &MagicFormulaCoefficients::QDZ6}, {"QDZ7", &MagicFormulaCoefficients::QDZ7},
      {"SSZ1", &MagicFormulaCoefficients::SSZ1}};
  for (const auto& [name, member] : mirrored) base.*member = 0.0;
  {
    const auto m = make_magic_formula_model(with_mf(base));
    EXPECT_LT(mirror_violation(*m, *m, base.UNLOADED_RADIUS), kMirrorTol);   // symmetric without offsets
  }
  const double kValue[] = {0.01, 0.01, 0.03, 0.02, 0.3, 0.02, 0.05, 0.03, 0.02, 0.01, 0.01, 0.3, 1.0, 1.0,
                           0.005, 0.003, 0.03};
  for (std::size_t i = 0; i < mirrored.size(); ++i) {
    MagicFormulaCoefficients mf = base;
    mf.*(mirrored[i].second) = kValue[i];
    const TireData left = with_mf(mf);
    const TireData right = on_other_side(left);
    const auto ml = make_magic_formula_model(left);
    const auto mr = make_magic_formula_model(right);
    EXPECT_LT(mirror_violation(*ml, *mr, mf.UNLOADED_RADIUS), kMirrorTol) << mirrored[i].first;
    EXPECT_GT(mirror_violation(*ml, *ml, mf.UNLOADED_RADIUS), 1e-4) << mirrored[i].first << " does not act";
  }
  // All of them at once, as in the file.
  const TireData file = with_mf(fixture_61());
  const auto ml = make_magic_formula_model(file);
  const auto mr = make_magic_formula_model(on_other_side(file));
  EXPECT_LT(mirror_violation(*ml, *mr, file.mf.UNLOADED_RADIUS), kMirrorTol);
}

// The data-sheet models (built from the properties) with a residual torque and an Fx moment arm.
TEST(TireSide, EveryModelOfTheOtherSideIsTheMirrorImage) {
  TireData d = testing::reference_main_tire();
  d.properties.aligning.residual_torque_Nm = 300.0;
  d.properties.aligning.fx_moment_arm_m = 0.01;
  d.mf = mf_coefficients_from_properties(d.properties);
  const TireData other = on_other_side(d);
  for (const std::string& name : steady_state_model_names()) {
    const auto ml = make_steady_state_model(name, d);
    const auto mr = make_steady_state_model(name, other);
    EXPECT_LT(mirror_violation(*ml, *mr, d.properties.unloaded_radius_m), kMirrorTol) << name;
  }
  const auto mf = make_steady_state_model("mf", d);
  EXPECT_GT(mirror_violation(*mf, *mf, d.properties.unloaded_radius_m), 1e-4);   // the offsets act
}

TEST(TireSide, OtherSideOfTheOtherSideIsTheTire) {
  const TireData d = with_mf(fixture_61());
  const TireData back = on_other_side(on_other_side(d));
  EXPECT_EQ(back.mf.TYRESIDE, d.mf.TYRESIDE);
  EXPECT_EQ(on_other_side(d).mf.TYRESIDE, "LEFT");   // the file's 'RIGHT'
  EXPECT_EQ(back.mf.PVY1, d.mf.PVY1);
  EXPECT_EQ(on_other_side(d).mf.PVY1, -d.mf.PVY1);
  EXPECT_EQ(on_other_side(d).mf.PVY3, d.mf.PVY3);   // camber thrust: same coefficient
}

// Transient model with ply_steer_conicity on, the wheel rolling straight at zero slip: conicity
// (geometry) pushes the two mains opposite ways in W axes, ply steer (belt angle) the same way.
// With conicity only the other-side tire is the exact mirror image at any state and kinematics.
TEST(TireSide, ConicityMirrorsAndPlySteerDoesNot) {
  TireData d = testing::reference_main_tire();
  TransientOptions opt;
  opt.ply_steer_conicity = true;
  const double fz = d.properties.nominal_load_N;
  auto straight_fy = [&](const TireData& t) {
    const auto steady = make_steady_state_model("mf", t);
    const auto tr = make_transient_model(*steady, t);
    ContactKinematics k;
    k.vcx_mps = 2.0;
    k.spin_radps = k.vcx_mps / steady->effective_rolling_radius_m(fz);
    k.fz_N = fz;
    k.mu = d.properties.reference_mu;
    TransientState x, xdot;
    TransientOutput out;
    tr->derivatives(x, k, opt, xdot, out);
    return out.force.fy_N;
  };
  d.properties.effects.ply_steer_rad = 0.0;
  d.properties.effects.conicity_force_per_Fz = 0.01;
  const double con_l = straight_fy(d), con_r = straight_fy(on_other_side(d));
  EXPECT_NEAR(con_l, 0.01 * fz, 1e-9 * fz);
  EXPECT_NEAR(con_r, -con_l, 1e-9 * fz);
  d.properties.effects.ply_steer_rad = 0.6 * 3.14159265358979323846 / 180.0;
  d.properties.effects.conicity_force_per_Fz = 0.0;
  const double ply_l = straight_fy(d), ply_r = straight_fy(on_other_side(d));
  EXPECT_GT(ply_l, 0.001 * fz);
  EXPECT_NEAR(ply_r, ply_l, 1e-9 * fz);

  // Conicity only: full mirror at a deflected state, slipping, cambered and turning.
  d.properties.effects.ply_steer_rad = 0.0;
  d.properties.effects.conicity_force_per_Fz = 0.01;
  const TireData other = on_other_side(d);
  const auto sl = make_steady_state_model("mf", d);
  const auto sr = make_steady_state_model("mf", other);
  const auto tl = make_transient_model(*sl, d);
  const auto tr = make_transient_model(*sr, other);
  TransientOptions all = opt;
  all.steady.turn_slip = true;
  all.camber_transient = true;
  ContactKinematics k;
  k.vcx_mps = 1.5;
  k.vcy_mps = -0.1;
  k.spin_radps = 1.02 * k.vcx_mps / sl->effective_rolling_radius_m(fz);
  k.yaw_rate_radps = 0.2;
  k.gamma_rad = 0.02;
  k.gamma_rate_radps = 0.05;
  k.fz_N = fz;
  k.mu = 0.8;
  TransientState x;
  x.u_m() = 0.002;
  x.v_m() = -0.004;
  x.gamma_lag_rad() = 0.01;
  x.twist_rad() = 0.003;
  ContactKinematics km = k;
  km.vcy_mps = -k.vcy_mps;
  km.yaw_rate_radps = -k.yaw_rate_radps;
  km.gamma_rad = -k.gamma_rad;
  km.gamma_rate_radps = -k.gamma_rate_radps;
  TransientState xm = x;
  xm.v_m() = -x.v_m();
  xm.gamma_lag_rad() = -x.gamma_lag_rad();
  xm.twist_rad() = -x.twist_rad();
  TransientState dl, dr;
  TransientOutput ol, orr;
  tl->derivatives(x, k, all, dl, ol);
  tr->derivatives(xm, km, all, dr, orr);
  const double tol = kMirrorTol * fz;
  EXPECT_NEAR(orr.force.fx_N, ol.force.fx_N, tol);
  EXPECT_NEAR(orr.force.fy_N, -ol.force.fy_N, tol);
  EXPECT_NEAR(orr.force.mz_Nm, -ol.force.mz_Nm, tol);
  EXPECT_NEAR(orr.alpha_transient_rad, -ol.alpha_transient_rad, 1e-12);
  EXPECT_NEAR(dr.u_m(), dl.u_m(), 1e-12);
  EXPECT_NEAR(dr.v_m(), -dl.v_m(), 1e-12);
  EXPECT_NEAR(dr.gamma_lag_rad(), -dl.gamma_lag_rad(), 1e-12);
  EXPECT_NEAR(dr.twist_rad(), -dl.twist_rad(), 1e-12);
}

TEST(WheelModels, TheOtherMainGetsTheTireOnTheOtherSide) {
  TireData main = testing::reference_main_tire();
  main.properties.effects.conicity_force_per_Fz = 0.01;
  const TireData& tail = testing::reference_tail_tire();
  ASSERT_EQ(main.mf.TYRESIDE, "RIGHT");   // data-sheet tires describe the right-hand tire
  {
    const WheelModels w = make_wheel_models(main, tail, "mf", "brush", true);
    EXPECT_EQ(w.data[WheelModels::kRightMain].properties.effects.conicity_force_per_Fz, 0.01);
    EXPECT_EQ(w.data[WheelModels::kLeftMain].properties.effects.conicity_force_per_Fz, -0.01);
    EXPECT_EQ(w.data[WheelModels::kLeftMain].mf.TYRESIDE, "LEFT");
    EXPECT_EQ(w.data[WheelModels::kTail].properties.effects.conicity_force_per_Fz,
              tail.properties.effects.conicity_force_per_Fz);
    EXPECT_EQ(w.steady[WheelModels::kTail]->name(), "brush");
    EXPECT_EQ(w.steady[WheelModels::kLeftMain]->name(), "mf");
    for (int i = 0; i < WheelModels::kCount; ++i) {
      ASSERT_NE(w.transient[i], nullptr);
      EXPECT_EQ(&w.transient[i]->steady_state(), w.steady[i].get());
      EXPECT_EQ(w.steady_models()[i], w.steady[i].get());
    }
  }
  main.mf.TYRESIDE = "LEFT";
  {
    const WheelModels w = make_wheel_models(main, tail, "mf", "mf", false);
    EXPECT_EQ(w.data[WheelModels::kLeftMain].properties.effects.conicity_force_per_Fz, 0.01);
    EXPECT_EQ(w.data[WheelModels::kRightMain].properties.effects.conicity_force_per_Fz, -0.01);
    for (int i = 0; i < WheelModels::kCount; ++i) EXPECT_EQ(w.transient_models()[i], nullptr);
  }
  main.mf.TYRESIDE = "SYMMETRIC";
  {
    const WheelModels w = make_wheel_models(main, tail, "mf", "mf", false);
    EXPECT_EQ(w.data[WheelModels::kLeftMain].properties.effects.conicity_force_per_Fz, 0.01);
    EXPECT_EQ(w.data[WheelModels::kRightMain].properties.effects.conicity_force_per_Fz, 0.01);
  }
  EXPECT_THROW(make_wheel_models(main, tail, "nonsense", "mf", false), std::invalid_argument);
}

}  // namespace
}  // namespace deckhand::tire_model
