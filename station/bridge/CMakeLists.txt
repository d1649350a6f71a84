# station/bridge: the station's pure parts (no DDS, no network): JSON of the DDS samples for
# browsers, parsing and validation of browser commands, the one-controller arbiter with its
# dead-man, run scoring and its parameter file, the token rule of non-loopback binds, the
# RsdCommand rate from the command writer's deadline.
deckhand_add_library(station_bridge
  SOURCES src/browser_command.cpp src/drive_arbiter.cpp src/run_score.cpp src/state_json.cpp src/access.cpp
    src/command_rate.cpp
  PUBLIC_DEPS deckhand::idl nlohmann_json::nlohmann_json
  PRIVATE_DEPS deckhand::config deckhand::numeric
)
