// The shipped reference tires data/tires/seahawk_main.tir and seahawk_tail.tir (MF 6.1,
// generated from the YAML data sheets) reproduce the data sheet's key numbers. The expected
// values are the data sheet's (docs/reference_vehicle_datasheet.yaml, tires.main / tires.tail),
// typed here.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "deckhand/tire_io/tir_magic_formula.hpp"
#include "deckhand/tire_io/tire_yaml.hpp"
#include "deckhand/tire_model/mf_from_properties.hpp"
#include "deckhand/tire_model/curve_analysis.hpp"
#include "deckhand/tire_model/magic_formula.hpp"

namespace deckhand::tire_io {
namespace {

constexpr double kTol = 0.02;   // data sheet numbers reproduced within 2 %

struct Sheet {
  const char* file;
  double fz0_N, mu0, c_alpha_N_per_rad, c_fy_N_per_m, trail_m, c1_N_per_rad, c2_N, c_kappa_N;
  double camber_stiffness_N_per_rad, turn_slip_stiffness_N_m, spin_moment_Nm;
};
constexpr Sheet kSheets[] = {
    {"seahawk_main.tir", 38000.0, 0.90, 456000.0, 1.0e6, 0.06, 507200.0, 60800.0, 570000.0, 30400.0, 18240.0, 2130.0},
    {"seahawk_tail.tir", 12000.0, 0.90, 144000.0, 4.0e5, 0.035, 160200.0, 19200.0, 180000.0, 9600.0, 3360.0, 420.0},
};

bool near(double value, double expected) { return std::abs(value - expected) <= kTol * std::abs(expected); }

TEST(ReferenceTires, ReproduceDataSheetKeyNumbers) {
  for (const Sheet& s : kSheets) {
    SCOPED_TRACE(s.file);
    tire_model::TireData d;
    d.mf = read_tir_magic_formula(std::string(DECKHAND_SOURCE_DIR) + "/data/tires/" + s.file);
    EXPECT_DOUBLE_EQ(d.mf.reference_mu, s.mu0);
    const auto m = tire_model::make_magic_formula_model(d);
    const tire_model::SteadyStateOptions o;
    EXPECT_DOUBLE_EQ(m->nominal_load_N(), s.fz0_N);
    // Independent route: numerical slopes and peak search of the curves.
    const tire_model::SlipCharacteristics c = tire_model::numeric_characteristics(*m, s.fz0_N, s.mu0, o);
    EXPECT_TRUE(near(c.cornering_stiffness_N_per_rad, s.c_alpha_N_per_rad)) << c.cornering_stiffness_N_per_rad;
    EXPECT_TRUE(near(c.slip_stiffness_N, s.c_kappa_N)) << c.slip_stiffness_N;
    EXPECT_TRUE(near(c.camber_stiffness_N_per_rad, s.camber_stiffness_N_per_rad)) << c.camber_stiffness_N_per_rad;
    EXPECT_TRUE(near(c.peak_fy_N, s.mu0 * s.fz0_N)) << c.peak_fy_N;
    EXPECT_TRUE(near(c.cornering_stiffness_N_per_rad / d.mf.LATERAL_STIFFNESS, s.c_alpha_N_per_rad / s.c_fy_N_per_m));
    EXPECT_TRUE(near(tire_model::pneumatic_trail_at_zero_slip_m(*m, s.fz0_N, s.mu0, o), s.trail_m));
    for (double fz : {0.5 * s.fz0_N, 1.5 * s.fz0_N}) {
      const double expected = s.c1_N_per_rad * std::sin(2.0 * std::atan(fz / s.c2_N));
      EXPECT_TRUE(near(tire_model::numeric_characteristics(*m, fz, s.mu0, o).cornering_stiffness_N_per_rad, expected))
          << fz;
    }
    // Turn slip: dFy/dphi at phi = 0 and the saturated spin (bore) moment.
    tire_model::SteadyStateOptions ts;
    ts.turn_slip = true;
    tire_model::SlipInputs in;
    in.fz_N = s.fz0_N;
    in.mu = s.mu0;
    constexpr double kStep = 1e-5;
    in.phi_per_m = kStep;
    const double fp = m->evaluate(in, ts).fy_N;
    in.phi_per_m = -kStep;
    const double fm = m->evaluate(in, ts).fy_N;
    EXPECT_TRUE(near((fp - fm) / (2 * kStep), s.turn_slip_stiffness_N_m));
    in.phi_per_m = 1e4;
    EXPECT_TRUE(near(m->evaluate(in, ts).mz_Nm, s.spin_moment_Nm));
  }
}

TEST(ReferenceTires, TirFilesAreInSyncWithTheYamlDataSheets) {
  // Regenerate with `deckhand tire export-tir` if this fails after a data-sheet change.
  for (const char* name : {"seahawk_main", "seahawk_tail"}) {
    SCOPED_TRACE(name);
    const std::string base = std::string(DECKHAND_SOURCE_DIR) + "/data/tires/" + name;
    const auto from_yaml = tire_model::mf_coefficients_from_properties(read_tire_yaml(base + ".yaml"));
    const auto from_tir = read_tir_magic_formula(base + ".tir");
    EXPECT_EQ(from_tir.reference_mu, from_yaml.reference_mu);
    EXPECT_EQ(from_tir.FITTYP, from_yaml.FITTYP);
#define DECKHAND_MF_EXPECT_SAME(section, key, default_value, description) EXPECT_EQ(from_tir.key, from_yaml.key) << #key;
    DECKHAND_MF_NUMERIC_COEFFICIENTS(DECKHAND_MF_EXPECT_SAME)
#undef DECKHAND_MF_EXPECT_SAME
  }
}

}  // namespace
}  // namespace deckhand::tire_io
