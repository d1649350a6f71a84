// Effect brake_drag (docs/physics.md section 6): residual brake torque on the main wheels.
#include "deckhand/sim_core/effects/effect.hpp"
#include "deckhand/sim_core/model/wheel_brake.hpp"

namespace deckhand::sim_core {
namespace {

class BrakeDrag final : public Effect {
 public:
  std::string_view name() const override { return "brake_drag"; }
  std::string_view description() const override {
    return "Residual brake torque (dragging pads) on each main wheel (Tremblay 2007, DLTV trials; any "
           "aircraft-brake text): a torque of constant magnitude opposing the wheel spin, "
           "T = -T_d sgn(Omega) (smoothed as every brake, wheel_brake.hpp), so the main tires roll with a longitudinal slip and "
           "brake the helicopter in the direction it rolls.";
  }
  std::string_view signature() const override { return "rolling direction of the mains"; }
  bool default_on() const override { return false; }
  std::vector<EffectParameter> parameters() const override {
    return {{"torque_per_main_wheel_Nm", "Nm", 0.0, 5000.0, 400.0}};
  }
  bool has_body_loads() const override { return true; }
  void add_body_loads(const VehicleView& v, const EffectSettings& s, Loads& loads) const override {
    for (int w : {kLeft, kRight}) {
      loads.wheel_torque_Nm[w] += brake_torque_Nm(s.values[0], v.spin_radps[w]);
    }
  }
};

}  // namespace

const Effect& brake_drag_effect() {
  static const BrakeDrag e;
  return e;
}

}  // namespace deckhand::sim_core
