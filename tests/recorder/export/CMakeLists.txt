# deckhand mcap export: a recorded lockstep run -> measurement -> deckhand compare (real
# processes, domains 50..79).
deckhand_add_recorder_system_test(record_export_test
  SOURCES export_compare_test.cpp
  DEPS deckhand::record nlohmann_json::nlohmann_json
  PROCESSES sim_core tire_service
)

# The export's columns are the channel catalogue's (a recording written in the test, no DDS).
deckhand_add_test(record_export_channels_test
  SOURCES export_channels_test.cpp
  DEPS deckhand::record_export deckhand::measurement deckhand::mcap deckhand::idl
  LABELS recorder
)
