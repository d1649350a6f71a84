# deckhand::sim_batch: scenario -> models -> CVODE -> output table (batch mode).
deckhand_add_library(sim_batch
  SOURCES src/batch_run.cpp src/batch_channels.cpp src/frame_session.cpp
  PUBLIC_DEPS deckhand::measurement deckhand::sim_model deckhand::sim_effects deckhand::sim_integration deckhand::sim_io
  PRIVATE_DEPS deckhand::tire_io deckhand::tire_model
)
