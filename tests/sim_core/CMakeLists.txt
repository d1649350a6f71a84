# vehicle-dynamics tests
deckhand_add_test(sim_core_test
  SOURCES
    normal_loads_test.cpp
    dynamics_test.cpp
    bad_input_test.cpp
    castor_friction_test.cpp
    command_drive_test.cpp
    mf_scenarios_test.cpp
    claw_ramp_test.cpp
    effect_parameters_test.cpp
    frame_coupling_test.cpp
    tire_sides_test.cpp
    frame_conditions_test.cpp
    effect_switches_test.cpp
    wheel_brake_test.cpp
    time_series_cubic_test.cpp
    batch_channels_test.cpp
  DEPS deckhand::sim_core deckhand::tire_io deckhand::tire_model
  LABELS sim_core
)
add_subdirectory(node)

# The frame path allocates nothing (operator new replaced in this binary only).
deckhand_add_test(frame_path_allocation_test
  SOURCES frame_path_allocation_test.cpp
  DEPS deckhand::sim_core deckhand::tire_io deckhand::tire_model deckhand::allocation_counter
  LABELS sim_core realtime
)
