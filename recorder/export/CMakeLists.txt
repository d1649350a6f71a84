# deckhand::record_export: a recording (MCAP of VehicleState, TireForces, RsdCommand) to the
# measurement CSV format with its YAML sidecar (`deckhand mcap export`).
deckhand_add_library(record_export
  SOURCES src/measurement_export.cpp
  PUBLIC_DEPS deckhand::mcap
  PRIVATE_DEPS deckhand::record deckhand::sim_batch deckhand::sim_io
)
