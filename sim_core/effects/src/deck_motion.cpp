// Effect deck_motion (docs/physics.md section 6): apparent gravity and load transfer from deck roll and pitch.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class Effect_deck_motion final : public Effect {
 public:
  std::string_view name() const override { return "deck_motion"; }
  std::string_view description() const override {
    return "Apparent gravity of the moving deck: deck roll and pitch put g components into the deck plane and change the normal loads; an optional deck acceleration adds to them (Tremblay 2007, ch. 3; Linn and Langlois, HeliMan). Off: deck roll, pitch and acceleration inputs are ignored.";
  }
  std::string_view signature() const override { return "deck roll and pitch"; }
  bool default_on() const override { return true; }
  void configure(ModelConfig& c, const EffectSettings&, bool on) const override { c.deck_motion = on; }
};

}  // namespace

const Effect& deck_motion_effect() {
  static const Effect_deck_motion e;
  return e;
}

}  // namespace deckhand::sim_core
