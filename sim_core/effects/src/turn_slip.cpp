// Effect turn_slip (docs/physics.md section 6): turn-slip reduction, turn-slip force, spin moment.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class TurnSlip final : public Effect {
 public:
  std::string_view name() const override { return "turn_slip"; }
  std::string_view description() const override {
    return "Turn slip (Pacejka 2006, sec. 4.3.5 and MF 6.1 zeta_0..zeta_8; Tremblay 2007, ch. 4): a wheel "
           "turning about its own contact patch (castor swivel, pivoting on the spot) loses peak force and "
           "cornering stiffness (zeta = cos(atan(q r0 |phi|))), gets a turn-slip lateral force, and a spin "
           "(bore) moment that resists the swivel: elastic at standstill (torsional stiffness of the patch, "
           "relaxed over the spin relaxation length) and saturating when the patch slides.";
  }
  std::string_view signature() const override { return "wheel yaw rate (castor swivel, pivoting on the spot)"; }
  bool default_on() const override { return false; }
  // Tire data: the values come from the tire files (turn_slip block, read_tire_values);
  // the numbers here are only the fallback where no tire is loaded (fitting start).
  std::vector<EffectParameter> parameters() const override {
    return {{"torsional_stiffness_main_Nm_per_rad", "Nm/rad", 1.0e3, 1.0e6, 71000.0},
            {"torsional_stiffness_tail_Nm_per_rad", "Nm/rad", 1.0e2, 1.0e6, 14000.0},
            {"spin_relaxation_length_m", "m", 0.01, 2.0, 0.3}};
  }
  void read_tire_values(const ModelConfig& c, EffectSettings& s) const override {
    const auto& main = c.main_tire.properties.turn_slip;
    const auto& tail = c.tail_tire.properties.turn_slip;
    s.values[0] = main.torsional_stiffness_Nm_per_rad;
    s.values[1] = tail.torsional_stiffness_Nm_per_rad;
    s.values[2] = same_on_both_tires("turn_slip.spin_relaxation_length_m", main.spin_relaxation_length_m,
                                     tail.spin_relaxation_length_m);
  }
  void configure(ModelConfig& c, const EffectSettings& s, bool on) const override {
    c.tire.steady.turn_slip = on;
    if (!on) return;
    c.main_tire.properties.turn_slip.torsional_stiffness_Nm_per_rad = s.values[0];
    c.tail_tire.properties.turn_slip.torsional_stiffness_Nm_per_rad = s.values[1];
    c.main_tire.properties.turn_slip.spin_relaxation_length_m = s.values[2];
    c.tail_tire.properties.turn_slip.spin_relaxation_length_m = s.values[2];
  }
};

}  // namespace

const Effect& turn_slip_effect() {
  static const TurnSlip e;
  return e;
}

}  // namespace deckhand::sim_core
