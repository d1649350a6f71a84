// Magic Formula rolling backward (Vcx < 0). Physics: a tire rolling backward is the same tire turned
// 180 deg about the vertical axis rolling forward, which is the tire of the other side
// (tire_side.hpp) seen from behind. Its path curvature (camber, turn slip) does not depend on the
// rolling direction, so the camber thrust keeps its sign (brush theory: the curved base line,
// Pacejka 2012 sec. 3.2.3; the brush model of this project), and the spin moment opposes the spin
// omega_z in both directions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "deckhand/tire_io/tir_magic_formula.hpp"
#include "deckhand/tire_model/magic_formula.hpp"
#include "deckhand/tire_model/model_registry.hpp"
#include "deckhand/tire_model/tire_side.hpp"
#include "reference_tires.hpp"
#include "slip_grid.hpp"

namespace deckhand::tire_model {
namespace {

constexpr double kRoundingTol = 1e-9;   // relative to Fz (N) and Fz R0 (N m)

TireData fixture_61() {
  TireData d;
  d.mf = tire_io::read_tir_magic_formula(std::string(DECKHAND_TEST_DATA_DIR) + "/tir/MagicFormula61_Parameters.tir");
  return d;
}

SlipInputs operating_point(double fz, double vcx) {
  SlipInputs in;
  in.fz_N = fz;
  in.mu = 1.0;
  in.vcx_mps = vcx;
  return in;
}

// The fixture tire (every MF offset non-zero) rolling backward equals the other-side tire rolling
// forward at (-kappa, -alpha, -gamma, -phi), seen turned round: Fx, Fy change sign, Mz does not.
TEST(MagicFormulaBackward, RollingBackwardIsTheOtherSideTireTurnedRound) {
  const TireData tire = fixture_61();
  const auto back = make_magic_formula_model(tire);
  const auto turned = make_magic_formula_model(on_other_side(tire));
  const double fz0 = tire.mf.FNOMIN, r0 = tire.mf.UNLOADED_RADIUS;
  double worst = 0.0;
  testing::for_each_slip_grid_point(fz0, [&](const SteadyStateOptions& o, SlipInputs in) {
    in.mu = 1.0;
    in.vcx_mps = -1.0;
    const ForceMoment b = back->evaluate(in, o);
    SlipInputs fwd = in;
    fwd.vcx_mps = 1.0;
    fwd.kappa = -in.kappa;
    fwd.alpha_rad = -in.alpha_rad;
    fwd.gamma_rad = -in.gamma_rad;
    fwd.phi_per_m = -in.phi_per_m;
    const ForceMoment f = turned->evaluate(fwd, o);
    const double fz = in.fz_N;
    worst = std::max({worst, std::abs(b.fx_N + f.fx_N) / fz, std::abs(b.fy_N + f.fy_N) / fz,
                      std::abs(b.mz_Nm - f.mz_Nm) / (fz * r0)});
  });
  EXPECT_LT(worst, kRoundingTol);
}

// Camber only (free rolling, no side slip): the same thrust in both directions, as the brush model
// (independent physics: the leaned tire's curved contact path) gives, turn slip off and on.
TEST(MagicFormulaBackward, CamberThrustKeepsItsSignRollingBackward) {
  const TireData& tire = testing::reference_main_tire();
  const auto mf = make_steady_state_model("mf", tire);
  const auto brush = make_steady_state_model("brush", tire);
  const double fz = tire.properties.nominal_load_N;
  const double gamma = 0.05;
  for (bool turn_slip : {false, true}) {
    SteadyStateOptions o;
    o.turn_slip = turn_slip;
    for (double vcx : {1.0, -1.0}) {
      SlipInputs in = operating_point(fz, vcx);
      in.mu = tire.properties.reference_mu;
      in.gamma_rad = gamma;
      // A free-rolling wheel's spin contains the camber spin: phi = Omega sin(gamma) / Vcx = sin(gamma) / re.
      in.phi_per_m = std::sin(gamma) / mf->effective_rolling_radius_m(fz);
      const double fy = mf->evaluate(in, o).fy_N;
      SlipInputs fwd = in;
      fwd.vcx_mps = 1.0;
      const double fy_forward = mf->evaluate(fwd, o).fy_N;
      EXPECT_GT(fy, 0.01 * fz) << "vcx " << vcx << " turn slip " << turn_slip;   // toward the lean
      EXPECT_NEAR(fy, fy_forward, kRoundingTol * fz) << "turn slip " << turn_slip;
      in.phi_per_m = std::sin(gamma) / brush->effective_rolling_radius_m(fz);
      EXPECT_GT(brush->evaluate(in, o).fy_N, 0.0) << "brush, vcx " << vcx;
    }
  }
}

// A wheel spinning about its vertical axis at omega_z while rolling at |Vcx| = 1 m/s: the spin
// moment resists the spin (Mz omega_z < 0) forward and backward; phi = -omega_z / Vcx changes sign
// with Vcx. The brush model (independent physics) agrees in sign.
TEST(MagicFormulaBackward, SpinMomentOpposesTheSpinInBothRollingDirections) {
  const TireData& tire = testing::reference_tail_tire();
  SteadyStateOptions o;
  o.turn_slip = true;
  const double fz = tire.properties.nominal_load_N;
  const double omega_z = 0.5;
  for (const char* name : {"mf", "brush"}) {
    const auto m = make_steady_state_model(name, tire);
    double mz_forward = 0.0;
    for (double vcx : {1.0, -1.0}) {
      SlipInputs in = operating_point(fz, vcx);
      in.mu = tire.properties.reference_mu;
      in.phi_per_m = -omega_z / vcx;
      const double mz = m->evaluate(in, o).mz_Nm;
      EXPECT_LT(mz * omega_z, 0.0) << name << " vcx " << vcx;
      if (vcx > 0) {
        mz_forward = mz;
      } else if (std::string(name) == "mf") {   // a symmetric tire: the same moment
        EXPECT_NEAR(mz, mz_forward, kRoundingTol * fz * tire.properties.unloaded_radius_m);
      }
    }
  }
}

}  // namespace
}  // namespace deckhand::tire_model
