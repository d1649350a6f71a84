# Recorder (DDS layer) tests: unit tests of the pieces, and multi-process tests with the real
# processes (domains 50..79). The system tests are real-time: SERIAL.
deckhand_add_test(record_unit_test
  SOURCES topic_filter_test.cpp event_window_test.cpp recorder_commands_test.cpp
  DEPS deckhand::record
  LABELS recorder
)
deckhand_add_test(record_system_test
  SOURCES lossless_test.cpp crash_test.cpp recorder_control_test.cpp
  DEPS deckhand::record deckhand::launch
  LABELS recorder dds system
  TIMEOUT 120
  SERIAL
)
target_compile_definitions(record_system_test PRIVATE DECKHAND_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  DECKHAND_CLI="$<TARGET_FILE:deckhand>")
add_dependencies(record_system_test sim_core tire_service rsd_controller deckhand)
