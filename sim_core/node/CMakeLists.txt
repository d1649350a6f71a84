# sim_core/node: the sim_core process (the frame loop over DDS; core_node.hpp).
deckhand_add_library(sim_core_node
  SOURCES src/core_node.cpp src/state_translate.cpp src/sim_commands.cpp src/run_loader.cpp
  PUBLIC_DEPS deckhand::sim_batch deckhand::idl
  PRIVATE_DEPS deckhand::dds deckhand::translate deckhand::realtime deckhand::sim_io spdlog::spdlog
)
deckhand_add_executable(sim_core SOURCES src/main.cpp DEPS deckhand::sim_core_node deckhand::realtime CLI11::CLI11 spdlog::spdlog)
set_target_properties(sim_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
