# deckhand::sim_model: pure helicopter-on-deck dynamics (no I/O): parameters, inputs,
# normal loads, the right-hand side. Links the tire-model interfaces only.
deckhand_add_library(sim_model
  SOURCES
    src/input_schedule.cpp
    src/normal_loads.cpp
    src/output_table.cpp
    src/state_layout.cpp
    src/helicopter_model.cpp
  PUBLIC_DEPS deckhand::tire_model deckhand::numeric
)
