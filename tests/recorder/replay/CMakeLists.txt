# deckhand replay: replayed streams against the recording, and SimControl steering (real
# processes, domains 50..79).
deckhand_add_recorder_system_test(replay_test
  SOURCES replay_test.cpp replay_sim_control_test.cpp
  DEPS deckhand::replay
  PROCESSES sim_core tire_service rsd_controller
)
deckhand_add_test(replay_unit_test
  SOURCES replay_commands_test.cpp
  DEPS deckhand::replay
  LABELS recorder
)
