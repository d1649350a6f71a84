// Wheel brakes (docs/physics.md 5.4): a brake is dry friction on the wheel, so a braked wheel under
// a moment below its brake torque holds. The smooth law the integrator needs lets it creep at the
// spin where the brake's regularised torque balances the moment; that creep must be negligible and
// vanish with the regularisation. Both brake torques (the scenario's brakes and the brake_drag
// effect) follow the one law of wheel_brake.hpp.
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/sim_core/model/wheel_brake.hpp"
#include "sim_test_support.hpp"

namespace deckhand::sim_core {
namespace {

// Creep a held wheel may show: 1e-3 rad/s is 0.3 mm/s at the main wheel's rim (3 mm in 10 s).
constexpr double kHeldCreepTolerance_radps = 1e-3;

// The vehicle's effects plus a held moment on the left main wheel (a driving torque, + forward).
class HeldMoment final : public LoadHook {
 public:
  HeldMoment(const LoadHook& effects, double moment_Nm) : effects_(effects), moment_Nm_(moment_Nm) {}
  void add_body_loads(const VehicleView& view, Loads& loads) const override {
    effects_.add_body_loads(view, loads);
    loads.wheel_torque_Nm[kLeft] += moment_Nm_;
  }

 private:
  const LoadHook& effects_;
  double moment_Nm_;
};

// Spin at which the left main wheel of a force-free vehicle (no tire force) is in equilibrium
// under the held moment and its brakes: the root of Omega_dot(Omega) (bisection, monotone).
double equilibrium_spin(testing::ForceFreeVehicle& f, double scenario_brake_Nm, double moment_Nm) {
  f.inputs.brake_left_Nm.constant = scenario_brake_Nm;
  const HeldMoment hook(f.effects, moment_Nm);
  const HelicopterModel model(f.vehicle, f.config, f.tires, f.inputs, false, &hook);
  std::vector<double> x = model.initial_state({});
  std::vector<double> xdot(x.size());
  auto spin_accel = [&](double spin) {
    x[kSpinLeft] = spin;
    EXPECT_TRUE(model.derivatives(0.0, x.data(), xdot.data(), nullptr));
    return xdot[kSpinLeft];
  };
  double lo = 0.0, hi = 10.0;
  EXPECT_GT(spin_accel(lo), 0.0);
  EXPECT_LT(spin_accel(hi), 0.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (spin_accel(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(WheelBrake, BrakedWheelUnderAMomentBelowTheBrakeTorqueHolds) {
  const double brake_Nm = 2000.0;
  for (double fraction : {0.2, 0.5, 0.9}) {
    testing::ForceFreeVehicle f("");
    const double creep = equilibrium_spin(f, brake_Nm, fraction * brake_Nm);
    EXPECT_LT(creep, kHeldCreepTolerance_radps) << "moment " << fraction << " T_b";
    // The law's own bound, which goes to zero with the regularisation.
    EXPECT_NEAR(creep, kBrakeRegularisationSpin_radps * std::atanh(fraction), 1e-9);
  }
}

TEST(WheelBrake, BrakeDragHoldsByTheSameLaw) {
  testing::ForceFreeVehicle f("+brake_drag");
  const double drag_Nm = f.effects.parameter("brake_drag", "torque_per_main_wheel_Nm");
  ASSERT_GT(drag_Nm, 0.0);
  const double creep = equilibrium_spin(f, 0.0, 0.5 * drag_Nm);
  EXPECT_LT(creep, kHeldCreepTolerance_radps);
  EXPECT_NEAR(creep, kBrakeRegularisationSpin_radps * std::atanh(0.5), 1e-9);
}

// Above the brake torque the wheel spins up: a brake holds nothing beyond its friction.
TEST(WheelBrake, MomentAboveTheBrakeTorqueSpinsTheWheelUp) {
  testing::ForceFreeVehicle f("");
  f.inputs.brake_left_Nm.constant = 2000.0;
  const HeldMoment hook(f.effects, 2100.0);
  const HelicopterModel model(f.vehicle, f.config, f.tires, f.inputs, false, &hook);
  std::vector<double> x = model.initial_state({});
  std::vector<double> xdot(x.size());
  for (double spin : {0.0, 0.1, 10.0}) {
    x[kSpinLeft] = spin;
    ASSERT_TRUE(model.derivatives(0.0, x.data(), xdot.data(), nullptr));
    EXPECT_GT(xdot[kSpinLeft], 0.0) << spin;
  }
}

}  // namespace
}  // namespace deckhand::sim_core
