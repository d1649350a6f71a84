# The `deckhand` command-line tool: thin adapters from CLI11 subcommands to the libraries.
deckhand_add_executable(deckhand
  SOURCES
    main.cpp
    tire_commands.cpp
    tire_plot.cpp
    run_command.cpp
    workbench_commands.cpp
    launch_command.cpp
    mcap_commands.cpp
    control_command.cpp
    record_command.cpp
    replay_command.cpp
    option_checks.cpp
    staged_outputs.cpp
  DEPS deckhand::launch deckhand::tire_model deckhand::tire_io deckhand::tire_fit deckhand::report deckhand::sim_core deckhand::workbench_sim deckhand::workbench_report deckhand::mcap deckhand::record deckhand::record_export deckhand::replay deckhand::rsd_terminal deckhand::sim_core_node deckhand::dds CLI11::CLI11 spdlog::spdlog
)
target_include_directories(deckhand PRIVATE ${PROJECT_SOURCE_DIR})
