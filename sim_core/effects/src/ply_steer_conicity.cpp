// Effect ply_steer_conicity (docs/physics.md section 6): lateral force at zero slip.
#include "deckhand/sim_core/effects/effect.hpp"
#include "deckhand/sim_core/model/planar.hpp"

namespace deckhand::sim_core {
namespace {

class PlySteerConicity final : public Effect {
 public:
  std::string_view name() const override { return "ply_steer_conicity"; }
  std::string_view description() const override {
    return "Ply-steer and conicity (Pacejka 2006, sec. 3.2 and 4.3.2, the MF shifts S_Hy / S_Vy at zero "
           "slip): the belt construction gives an equivalent slip angle that reverses with the rolling "
           "direction (ply-steer) and the tire's conical shape a lateral force that does not (conicity), so "
           "a tire rolling straight carries a constant lateral force. The values are the main tire's on the "
           "side its file describes; on the other main the conicity has the other sign (the mains' conicities "
           "cancel, their ply steers add: tire_model/tire_side.hpp).";
  }
  std::string_view signature() const override { return "constant Fy at zero slip"; }
  bool default_on() const override { return false; }
  // Tire data: the values come from the tire files (effects block, read_tire_values); the
  // numbers here are only the fallback where no tire is loaded (fitting start).
  std::vector<EffectParameter> parameters() const override {
    return {{"ply_steer_deg", "deg", -3.0, 3.0, 0.6}, {"conicity_force_per_Fz", "-", -0.1, 0.1, 0.01}};
  }
  void read_tire_values(const ModelConfig& c, EffectSettings& s) const override {
    const auto& main = c.main_tire.properties.effects;
    const auto& tail = c.tail_tire.properties.effects;
    s.values[0] = same_on_both_tires("ply_steer_conicity.ply_steer_deg", main.ply_steer_rad, tail.ply_steer_rad) /
                  kRadPerDeg;
    s.values[1] = same_on_both_tires("ply_steer_conicity.conicity_force_per_Fz", main.conicity_force_per_Fz,
                                     tail.conicity_force_per_Fz);
  }
  void configure(ModelConfig& c, const EffectSettings& s, bool on) const override {
    c.tire.ply_steer_conicity = on;
    if (!on) return;
    for (auto* t : {&c.main_tire, &c.tail_tire}) {
      t->properties.effects.ply_steer_rad = s.values[0] * kRadPerDeg;
      t->properties.effects.conicity_force_per_Fz = s.values[1];
    }
  }
};

}  // namespace

const Effect& ply_steer_conicity_effect() {
  static const PlySteerConicity e;
  return e;
}

}  // namespace deckhand::sim_core
