// Effect camber_transient (docs/physics.md section 6): lag of the camber response.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class CamberTransient final : public Effect {
 public:
  std::string_view name() const override { return "camber_transient"; }
  std::string_view description() const override {
    return "Transient camber response (Pacejka 2006, sec. 7.2.3; Higuchi and Pacejka): the equivalent slip "
           "angle (C_Fgamma / C_Falpha) gamma drives a lagging camber deflection with the lateral relaxation "
           "length, while a non-lagging fraction eps_NL of the camber thrust acts at once: "
           "gamma' = gamma_lag + eps_NL gamma.";
  }
  std::string_view signature() const override { return "camber rate"; }
  bool default_on() const override { return false; }
  // Tire data: the value comes from the tire files (effects.non_lagging_camber_fraction,
  // read_tire_values); the number here is only the fallback where no tire is loaded.
  std::vector<EffectParameter> parameters() const override {
    return {{"non_lagging_fraction", "-", 0.0, 1.0, 0.5}};
  }
  void read_tire_values(const ModelConfig& c, EffectSettings& s) const override {
    s.values[0] = same_on_both_tires("camber_transient.non_lagging_fraction",
                                     c.main_tire.properties.effects.non_lagging_camber_fraction,
                                     c.tail_tire.properties.effects.non_lagging_camber_fraction);
  }
  void configure(ModelConfig& c, const EffectSettings& s, bool on) const override {
    c.tire.camber_transient = on;
    if (!on) return;
    c.main_tire.properties.effects.non_lagging_camber_fraction = s.values[0];
    c.tail_tire.properties.effects.non_lagging_camber_fraction = s.values[0];
  }
};

}  // namespace

const Effect& camber_transient_effect() {
  static const CamberTransient e;
  return e;
}

}  // namespace deckhand::sim_core
