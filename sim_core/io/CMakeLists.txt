# deckhand::sim_io: vehicle and scenario files (YAML, strict), CSV inputs, run output
# (measurement CSV + YAML sidecar).
deckhand_add_library(sim_io
  SOURCES
    src/vehicle_file.cpp
    src/csv_table.cpp
    src/scenario_file.cpp
    src/result_writer.cpp
  PUBLIC_DEPS deckhand::sim_model deckhand::sim_integration deckhand::config yaml-cpp
  PRIVATE_DEPS deckhand::sim_effects
)
target_compile_definitions(deckhand_sim_io PRIVATE DECKHAND_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
