// Effect nonlinear_relaxation (docs/physics.md section 6): relaxation length shrinking with slip.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class Effect_nonlinear_relaxation final : public Effect {
 public:
  std::string_view name() const override { return "nonlinear_relaxation"; }
  std::string_view description() const override {
    return "Nonlinear single-contact-point transient tire (Pacejka 2006, sec. 7.2; Tremblay 2007, ch. 5): the transient slip is found by inverting the steady-state curve at the spring force, so the relaxation length sigma = Fy(alpha') / (C_Fy alpha') shrinks as the slip grows and the deflection saturates near mu Fz / C_Fy. Off: constant sigma = C_Falpha / C_Fy (the linear model).";
  }
  std::string_view signature() const override { return "large transient slip"; }
  bool default_on() const override { return true; }
  void configure(ModelConfig& c, const EffectSettings&, bool on) const override { c.tire.nonlinear_relaxation = on; }
};

}  // namespace

const Effect& nonlinear_relaxation_effect() {
  static const Effect_nonlinear_relaxation e;
  return e;
}

}  // namespace deckhand::sim_core
