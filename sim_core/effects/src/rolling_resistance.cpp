// Effect rolling_resistance (docs/physics.md section 6): rolling resistance.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class Effect_rolling_resistance final : public Effect {
 public:
  std::string_view name() const override { return "rolling_resistance"; }
  std::string_view description() const override {
    return "Rolling resistance Fx = -f Fz in the rolling direction, smooth through zero speed (Pacejka 2006, sec. 9.2; tire file rolling_resistance_coeff). The wheel-spin equation gets the matching moment so free wheels do not spin up.";
  }
  std::string_view signature() const override { return "sign of rolling speed"; }
  bool default_on() const override { return true; }
  void configure(ModelConfig& c, const EffectSettings&, bool on) const override { c.tire.rolling_resistance = on; }
};

}  // namespace

const Effect& rolling_resistance_effect() {
  static const Effect_rolling_resistance e;
  return e;
}

}  // namespace deckhand::sim_core
