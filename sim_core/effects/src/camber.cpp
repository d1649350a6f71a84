// Effect camber (docs/physics.md section 6): static camber of the main wheels and camber thrust.
#include "deckhand/sim_core/effects/effect.hpp"
#include "deckhand/sim_core/model/planar.hpp"

namespace deckhand::sim_core {
namespace {

class Camber final : public Effect {
 public:
  std::string_view name() const override { return "camber"; }
  std::string_view description() const override {
    return "Static camber of the main wheels, tops inward (gear geometry; Pacejka 2006, sec. 3.2 and 4.3): "
           "each main tire makes a camber thrust C_Fgamma gamma toward its lean, so the left and right "
           "tires push inward with opposite lateral forces and carry opposite lateral deflections at zero "
           "slip. The thrusts cancel on the body in straight motion but not in load transfer.";
  }
  std::string_view signature() const override { return "opposite lateral offsets on left and right tires"; }
  bool default_on() const override { return false; }
  std::vector<EffectParameter> parameters() const override {
    return {{"main_static_camber_deg", "deg", -5.0, 5.0, 1.5}};
  }
  void configure(ModelConfig& c, const EffectSettings& s, bool on) const override {
    c.main_static_camber_rad = on ? s.values[0] * kRadPerDeg : 0.0;
  }
};

}  // namespace

const Effect& camber_effect() {
  static const Camber e;
  return e;
}

}  // namespace deckhand::sim_core
