# The measurement channel catalogue (no simulator, no workbench).
deckhand_add_test(measurement_test
  SOURCES channel_catalogue_test.cpp
  DEPS deckhand::measurement
  LABELS workbench sim_core
)
