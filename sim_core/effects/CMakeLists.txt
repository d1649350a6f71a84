# deckhand::sim_effects: the effects catalogue (docs/physics.md section 6). One file per effect
# in src/, one line per effect in src/effect_registry.cpp.
deckhand_add_library(sim_effects
  SOURCES
    src/effect_set.cpp
    src/effect_registry.cpp
    src/switch_spec.cpp
    src/load_sensitivity.cpp
    src/nonlinear_relaxation.cpp
    src/low_speed_damping.cpp
    src/rolling_resistance.cpp
    src/deck_motion.cpp
    src/turn_slip.cpp
    src/castor_friction.cpp
    src/camber.cpp
    src/camber_transient.cpp
    src/ply_steer_conicity.cpp
    src/brake_drag.cpp
    src/sensor_bias.cpp
    src/sensor_gain.cpp
    src/sensor_delay.cpp
  PUBLIC_DEPS deckhand::sim_model
)
