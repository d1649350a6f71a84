# deckhand replay: replayed streams against the recording (real processes, domains 50..79).
deckhand_add_test(replay_test
  SOURCES replay_test.cpp replay_sim_control_test.cpp
  DEPS deckhand::replay deckhand::launch
  LABELS recorder dds system
  TIMEOUT 120
  SERIAL
)
target_compile_definitions(replay_test PRIVATE DECKHAND_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  DECKHAND_CLI="$<TARGET_FILE:deckhand>")
add_dependencies(replay_test sim_core tire_service rsd_controller deckhand)
deckhand_add_test(replay_unit_test
  SOURCES replay_commands_test.cpp
  DEPS deckhand::replay
  LABELS recorder
)
