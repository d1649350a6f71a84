# deckhand::tire_model: steady-state and transient tire models. Pure functions only:
# depends on nothing but the standard library and deckhand::numeric (no I/O, no DDS).
deckhand_add_library(tire_model
  SOURCES
    src/model_registry.cpp
    src/curve_analysis.cpp
    src/magic_formula.cpp
    src/mf_from_properties.cpp
    src/similarity.cpp
    src/smiley_horne.cpp
    src/brush.cpp
    src/contact_point_transient.cpp
    src/wheel_step.cpp
    src/vehicle_tires.cpp
    src/tire_side.cpp
    src/wheel_models.cpp
  PUBLIC_DEPS deckhand::numeric
)
