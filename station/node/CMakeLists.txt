# station/node: the station process (DDS participant + web server; station_node.hpp).
deckhand_add_library(station_node
  SOURCES src/station_node.cpp src/replay_view.cpp src/window_export.cpp
  PUBLIC_DEPS deckhand::record_export deckhand::idl nlohmann_json::nlohmann_json
  PRIVATE_DEPS deckhand::station_bridge deckhand::station_server deckhand::dds deckhand::sim_core_node
               deckhand::sim_io deckhand::rsd_control deckhand::replay deckhand::record deckhand::mcap spdlog::spdlog
)
target_compile_definitions(deckhand_station_node PRIVATE DECKHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
deckhand_add_executable(station SOURCES src/main.cpp DEPS deckhand::station_node CLI11::CLI11 spdlog::spdlog)
set_target_properties(station PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
