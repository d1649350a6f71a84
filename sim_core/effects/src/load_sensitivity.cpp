// Effect load_sensitivity (docs/physics.md section 6): slip stiffness and peak follow the normal load.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class Effect_load_sensitivity final : public Effect {
 public:
  std::string_view name() const override { return "load_sensitivity"; }
  std::string_view description() const override {
    return "Similarity Method load scaling (Pacejka 2006, sec. 4.3.3; Tremblay 2007, ch. 4): the peak force mu Fz and the slip stiffnesses follow the normal load, C_Falpha(Fz) = c1 sin(2 atan(Fz / c2)) (tire file load_sensitivity block). Off: the nominal curves at Fz0 are used at any load.";
  }
  std::string_view signature() const override { return "normal-load change, load transfer"; }
  bool default_on() const override { return true; }
  void configure(ModelConfig& c, const EffectSettings&, bool on) const override { c.tire.steady.load_sensitivity = on; }
};

}  // namespace

const Effect& load_sensitivity_effect() {
  static const Effect_load_sensitivity e;
  return e;
}

}  // namespace deckhand::sim_core
