# deckhand::measurement: the measurement channel catalogue (docs/measurement_format.md), the one
# list of channels that the batch writer, the recording export, the measurement reader, synth
# and the angle handling share. Depends on the plausible ranges only: no sim_core, no DDS, no
# workbench, so every one of them can use it.
deckhand_add_library(measurement
  SOURCES src/channel_catalogue.cpp
  PUBLIC_DEPS deckhand::plausible
)
