// Registration functions of the deckhand subcommand families.
#pragma once

#include <CLI/CLI.hpp>

namespace deckhand::cli {

void add_tire_commands(CLI::App& app);   // tire_commands.cpp
void add_run_command(CLI::App& app);     // run_command.cpp
void add_workbench_commands(CLI::App& app);  // workbench_commands.cpp: compare, diagnose, synth
void add_launch_command(CLI::App& app);      // launch_command.cpp: the distributed system on this host
void add_mcap_commands(CLI::App& app);       // mcap_commands.cpp: mcap info, recover, export
void add_record_command(CLI::App& app);      // record_command.cpp: record DDS topics into MCAP
void add_replay_command(CLI::App& app);      // replay_command.cpp: republish a recording
void add_station_command(CLI::App& app);     // launch_command.cpp: the web station with the simulation
void add_control_command(CLI::App& app);     // control_command.cpp: SimControl to a running sim_core

}  // namespace deckhand::cli
