// Effect low_speed_damping (docs/physics.md section 6): carcass damping fading with speed.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class Effect_low_speed_damping final : public Effect {
 public:
  std::string_view name() const override { return "low_speed_damping"; }
  std::string_view description() const override {
    return "Carcass damping on the contact-point deflection rate that fades out above about 0.5 m/s (Pacejka 2006, sec. 8.6: the transient model at standstill is an undamped spring; tire file low_speed_damping_Ns_per_m). Keeps a parked helicopter from oscillating undamped on its tires.";
  }
  std::string_view signature() const override { return "oscillation at standstill"; }
  bool default_on() const override { return true; }
  void configure(ModelConfig& c, const EffectSettings&, bool on) const override { c.tire.low_speed_damping = on; }
};

}  // namespace

const Effect& low_speed_damping_effect() {
  static const Effect_low_speed_damping e;
  return e;
}

}  // namespace deckhand::sim_core
