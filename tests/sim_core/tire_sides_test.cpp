// The two mains are one tire mounted on both sides (tire_model/tire_side.hpp, built by
// make_wheel_models): with ply_steer_conicity on, the symmetric vehicle pulled straight ahead at
// zero heading feels the mains' conicities cancel (equal and opposite in W axes: no net side force,
// no drift, no yaw) and their ply steers add (both mains push the same way).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim_test_support.hpp"

namespace deckhand::sim_core {
namespace {

struct StraightPull {
  RunResult run;
  double fz_main_N = 0.0;   // main-wheel load at the end
};

// Reference vehicle, MF transient tires, castor trailing straight, claw pulled 2.4 m forward in 8 s
// (t 1-9 s). The tail tire's ply steer and conicity are zeroed: a single centre-line wheel cannot
// be symmetric, the test is about the mains.
StraightPull straight_pull(double main_ply_steer_deg, double main_conicity_per_Fz) {
  Scenario sc = testing::reference_scenario("case7_traverse_reverse");
  sc.name = "straight_pull";
  sc.initial.castor_rad = 0.0;
  sc.inputs.claw_x_m = TimeSeries({0.0, 1.0, 9.0}, {0.0, 0.0, 2.4}, TimeSeries::Interpolation::kRamped, 0.3);
  sc.inputs.claw_y_m = TimeSeries({0.0, 10.0}, {0.0, 0.0}, TimeSeries::Interpolation::kLinear);
  sc.duration_s = 10.0;
  RunOptions opt;
  opt.effects = "+ply_steer_conicity";
  opt.effect_parameters = {{"ply_steer_conicity", "ply_steer_deg", main_ply_steer_deg},
                           {"ply_steer_conicity", "conicity_force_per_Fz", main_conicity_per_Fz}};
  const VehicleParams v = testing::reference_vehicle();
  PreparedRun p = prepare_run(sc, opt, v, tire_io::load_tire_data(v.main_tire_file),
                              tire_io::load_tire_data(v.tail_tire_file));
  p.config.tail_tire.properties.effects.ply_steer_rad = 0.0;
  p.config.tail_tire.properties.effects.conicity_force_per_Fz = 0.0;
  const TireModels tires = build_tire_models(p);
  StraightPull s{run_with_tires(sc, p, tires.set, opt), 0.0};
  s.fz_main_N = s.run.table.column("fz_left_N").back();
  return s;
}

constexpr double kPullTime_s = 6.0;   // mid-pull, rolling at cruise speed

TEST(TireSides, MainConicitiesCancelOnTheSymmetricVehicle) {
  const StraightPull base = straight_pull(0.0, 0.0);
  const StraightPull con = straight_pull(0.0, 0.01);
  ASSERT_TRUE(con.run.integration.ok) << con.run.integration.diagnostic;
  ASSERT_TRUE(base.run.integration.ok) << base.run.integration.diagnostic;
  const double fz = con.fz_main_N;
  // The conicity force is there, 0.01 Fz on each main, opposite ways in W (= body) axes ...
  const double dl = testing::at(con.run, "fy_left_N", kPullTime_s) - testing::at(base.run, "fy_left_N", kPullTime_s);
  const double dr = testing::at(con.run, "fy_right_N", kPullTime_s) - testing::at(base.run, "fy_right_N", kPullTime_s);
  EXPECT_NEAR(std::abs(dl), 0.01 * fz, 0.2 * 0.01 * fz);
  EXPECT_NEAR(dr, -dl, 1e-6 * fz);
  // ... so the run stays symmetric: the mains' lateral forces mirror each other all along, the
  // vehicle neither drifts nor yaws (exact symmetry: rounding only).
  const auto& fl = con.run.table.column("fy_left_N");
  const auto& fr = con.run.table.column("fy_right_N");
  double asym = 0.0;
  for (std::size_t i = 0; i < fl.size(); ++i) asym = std::max(asym, std::abs(fl[i] + fr[i]));
  EXPECT_LT(asym, 1e-6 * fz);
  EXPECT_LT(testing::max_deviation(con.run, "heading_deg"), 1e-6);
  EXPECT_LT(testing::max_deviation(con.run, "pos_y_m"), 1e-7);
  EXPECT_LT(std::abs(testing::at(con.run, "fy_tail_N", kPullTime_s)), 1e-6 * fz);
}

// Ply steer does not cancel: at the start of rolling (before the vehicle has answered) both mains'
// forces change the same way, and the pulled vehicle then crabs and yaws (degrees, where the
// conicity run above stays at rounding level).
TEST(TireSides, MainPlySteersPushTheSameWay) {
  const StraightPull base = straight_pull(0.0, 0.0);
  const StraightPull ply = straight_pull(0.6, 0.0);
  ASSERT_TRUE(ply.run.integration.ok) << ply.run.integration.diagnostic;
  constexpr double kFirstRolling_s = 1.5;
  const double dl = testing::at(ply.run, "fy_left_N", kFirstRolling_s) - testing::at(base.run, "fy_left_N", kFirstRolling_s);
  const double dr = testing::at(ply.run, "fy_right_N", kFirstRolling_s) - testing::at(base.run, "fy_right_N", kFirstRolling_s);
  EXPECT_GT(std::abs(dl), 0.005 * ply.fz_main_N);   // the ply-steer force acts
  EXPECT_GT(std::abs(dr), 0.005 * ply.fz_main_N);
  EXPECT_GT(dl * dr, 0.0);                          // on both mains the same way
  EXPECT_GT(testing::max_deviation(ply.run, "heading_deg"), 1.0);
}

}  // namespace
}  // namespace deckhand::sim_core
