# deckhand::sim_effects: the effects catalogue (docs/physics.md section 6). One file per effect
# in src/ (compiled by the glob below: adding an effect needs no line here) and one line per
# effect in src/effect_registry.cpp.
file(GLOB DECKHAND_EFFECT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
deckhand_add_library(sim_effects
  SOURCES ${DECKHAND_EFFECT_SOURCES}
  PUBLIC_DEPS deckhand::sim_model
)
