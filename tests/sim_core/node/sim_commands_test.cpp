// The SimControl catalogue (sim_core/node/sim_commands.hpp): what is accepted changes exactly
// the condition named, what is refused changes nothing and says why.
#include "deckhand/sim_core/node/sim_commands.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace deckhand::sim_core::node {
namespace {

bool same(const RunConditions& a, const RunConditions& b) {
  return a.model.deck_mu_set == b.model.deck_mu_set && a.model.deck_mu == b.model.deck_mu &&
         a.model.deck_motion_scale == b.model.deck_motion_scale && a.model.rsd_axis_stuck == b.model.rsd_axis_stuck &&
         a.tire_service_failed == b.tire_service_failed && a.sensors.castor_frozen == b.sensors.castor_frozen &&
         a.sensors.castor_frozen_rad == b.sensors.castor_frozen_rad && a.sensors.probe_bias_N == b.sensors.probe_bias_N &&
         a.tail_wheel_lock.requested == b.tail_wheel_lock.requested &&
         a.tail_wheel_lock.tolerance_deg == b.tail_wheel_lock.tolerance_deg &&
         a.model.castor_pinned == b.model.castor_pinned;
}

// The lever engages the pin only within the tolerance of centre (either side), and releasing
// the lever pulls the pin at once wherever the castor is.
TEST(SimCommands, TailWheelLockPinEngagesOnlyNearCentreAndReleasesAtOnce) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  RunConditions c;
  EXPECT_FALSE(update_tail_wheel_lock(0.0, c)) << "no lever, no pin";
  ASSERT_EQ(apply_parameter("tail_wheel_lock", 1.0, c), nullptr);
  EXPECT_FALSE(c.model.castor_pinned) << "the lever alone does not move the pin";
  EXPECT_FALSE(update_tail_wheel_lock(20.0 * kDeg, c));
  EXPECT_FALSE(update_tail_wheel_lock(-2.1 * kDeg, c));
  EXPECT_FALSE(c.model.castor_pinned);
  EXPECT_TRUE(update_tail_wheel_lock(-1.9 * kDeg, c));
  EXPECT_TRUE(c.model.castor_pinned);
  EXPECT_FALSE(update_tail_wheel_lock(-1.9 * kDeg, c)) << "engaged once";
  ASSERT_EQ(apply_parameter("tail_wheel_lock", 0.0, c), nullptr);
  EXPECT_TRUE(update_tail_wheel_lock(-1.9 * kDeg, c));
  EXPECT_FALSE(c.model.castor_pinned);
  // A wider tolerance engages farther out.
  ASSERT_EQ(apply_parameter("tail_wheel_lock_tolerance_deg", 5.0, c), nullptr);
  ASSERT_EQ(apply_parameter("tail_wheel_lock", 1.0, c), nullptr);
  EXPECT_TRUE(update_tail_wheel_lock(4.9 * kDeg, c));
  const RunConditions before = c;
  EXPECT_NE(apply_parameter("tail_wheel_lock", 0.5, c), nullptr) << "the lever is 0 or 1";
  EXPECT_TRUE(same(c, before));
}

TEST(SimCommands, EveryCataloguedParameterAcceptsItsRangeAndRefusesBeyondIt) {
  for (const ParameterSpec& p : settable_parameters()) {
    RunConditions c;
    EXPECT_EQ(apply_parameter(p.name, p.min, c), nullptr) << p.name;
    EXPECT_EQ(apply_parameter(p.name, p.max, c), nullptr) << p.name;
    const RunConditions before = c;
    const double span = p.max - p.min;
    ASSERT_NE(apply_parameter(p.name, p.max + 0.01 * span, c), nullptr) << p.name;
    ASSERT_NE(apply_parameter(p.name, p.min - 0.01 * span, c), nullptr) << p.name;
    ASSERT_NE(apply_parameter(p.name, std::numeric_limits<double>::quiet_NaN(), c), nullptr) << p.name;
    EXPECT_TRUE(same(c, before)) << p.name << ": a refused value changed the conditions";
  }
}

TEST(SimCommands, DeckFrictionAndMotionLevelSetTheirOwnConditionOnly) {
  RunConditions c;
  ASSERT_EQ(apply_parameter("deck_mu", 0.3, c), nullptr);
  EXPECT_TRUE(c.model.deck_mu_set);
  EXPECT_EQ(c.model.deck_mu, 0.3);
  EXPECT_EQ(c.model.deck_motion_scale, 1.0);
  ASSERT_EQ(apply_parameter("ship_motion_scale", 0.5, c), nullptr);
  EXPECT_EQ(c.model.deck_motion_scale, 0.5);
  EXPECT_EQ(c.model.deck_mu, 0.3);
}

TEST(SimCommands, UnknownNamesAreRefusedNamingTheKnownOnes) {
  RunConditions c;
  const char* why = apply_parameter("deck_friction", 0.3, c);
  ASSERT_NE(why, nullptr);
  EXPECT_NE(std::string(why).find("deck_mu"), std::string::npos) << why;
  why = apply_fault("tire_failure", 1.0, 0.0, c);
  ASSERT_NE(why, nullptr);
  EXPECT_NE(std::string(why).find("tire_service_failure"), std::string::npos) << why;
  EXPECT_TRUE(same(c, RunConditions{}));
}

TEST(SimCommands, FaultsAreInjectedByNonZeroAndClearedByZeroOrClearAll) {
  RunConditions c;
  ASSERT_EQ(apply_fault("tire_service_failure", 1.0, 0.0, c), nullptr);
  ASSERT_EQ(apply_fault("rsd_axis_y_stuck", 1.0, 0.0, c), nullptr);
  EXPECT_TRUE(c.tire_service_failed);
  EXPECT_FALSE(c.model.rsd_axis_stuck[0]);
  EXPECT_TRUE(c.model.rsd_axis_stuck[1]);
  ASSERT_EQ(apply_fault("tire_service_failure", 0.0, 0.0, c), nullptr);
  EXPECT_FALSE(c.tire_service_failed);
  ASSERT_EQ(apply_parameter("deck_mu", 0.3, c), nullptr);
  ASSERT_EQ(apply_fault("sensor_probe_bias", 500.0, 0.0, c), nullptr);
  ASSERT_EQ(apply_fault("clear_all", 1.0, 0.0, c), nullptr);
  EXPECT_FALSE(c.model.rsd_axis_stuck[1]);
  EXPECT_EQ(c.sensors.probe_bias_N, 0.0);
  EXPECT_TRUE(c.model.deck_mu_set) << "clear_all clears faults, not parameters";
  // every catalogued fault is known
  for (const FaultSpec& f : injectable_faults()) EXPECT_EQ(apply_fault(f.name, 0.0, 0.0, c), nullptr) << f.name;
}

// A frozen castor sensor keeps the angle it had when the fault came; the probe bias is added
// along body x and appears in deck axes in RsdState; the wheel kinematics are never touched.
TEST(SimCommands, SensorFaultsChangeOnlyThePublishedReadings) {
  RunConditions c;
  ASSERT_EQ(apply_fault("sensor_castor_frozen", 1.0, 0.25, c), nullptr);
  ASSERT_EQ(apply_fault("sensor_castor_frozen", 1.0, 0.9, c), nullptr);  // already frozen: keeps 0.25
  ASSERT_EQ(apply_fault("sensor_probe_bias", 1000.0, 0.0, c), nullptr);
  msg::VehicleState vs;
  msg::RsdState rs;
  vs.castor_rad(1.2);
  vs.heading_rad(M_PI / 2.0);
  vs.probe_fx_N(10.0);
  vs.wheels()[2].vcx_mps(0.7);
  rs.drive_fx_N(0.0);
  rs.drive_fy_N(0.0);
  apply_sensor_faults(c.sensors, vs, rs);
  EXPECT_EQ(vs.castor_rad(), 0.25);
  EXPECT_EQ(vs.probe_fx_N(), 1010.0);
  EXPECT_NEAR(rs.drive_fx_N(), 0.0, 1e-9);   // body x points along deck y at heading 90 deg
  EXPECT_NEAR(rs.drive_fy_N(), 1000.0, 1e-9);
  EXPECT_EQ(vs.wheels()[2].vcx_mps(), 0.7);
}

}  // namespace
}  // namespace deckhand::sim_core::node
