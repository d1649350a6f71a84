// The effects catalogue. Registering an effect: one line in DECKHAND_EFFECTS below (its
// file in src/ defines `const Effect& <name>_effect()`; CMake compiles every file in src/).
#include "deckhand/sim_core/effects/effect_registry.hpp"

// clang-format off
#define DECKHAND_EFFECTS(X) \
  X(load_sensitivity)       \
  X(nonlinear_relaxation)   \
  X(low_speed_damping)      \
  X(rolling_resistance)     \
  X(deck_motion)            \
  X(turn_slip)              \
  X(castor_friction)        \
  X(camber)                 \
  X(camber_transient)       \
  X(ply_steer_conicity)     \
  X(brake_drag)             \
  X(sensor_bias)            \
  X(sensor_gain)            \
  X(sensor_delay)
// clang-format on

namespace deckhand::sim_core {

#define DECKHAND_DECLARE_EFFECT(name) const Effect& name##_effect();
DECKHAND_EFFECTS(DECKHAND_DECLARE_EFFECT)
#undef DECKHAND_DECLARE_EFFECT

const std::vector<const Effect*>& effect_registry() {
#define DECKHAND_LIST_EFFECT(name) &name##_effect(),
  static const std::vector<const Effect*> kRegistry = {DECKHAND_EFFECTS(DECKHAND_LIST_EFFECT)};
#undef DECKHAND_LIST_EFFECT
  return kRegistry;
}

const Effect* find_effect(std::string_view name) {
  for (const Effect* e : effect_registry()) {
    if (e->name() == name) return e;
  }
  return nullptr;
}

}  // namespace deckhand::sim_core
