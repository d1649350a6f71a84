# deckhand::replay: republishes a recording's raw CDR on DDS with the original timing
# (`deckhand replay`), plus a SimClock topic.
deckhand_add_library(replay
  SOURCES src/replayer.cpp src/replay_commands.cpp
  PUBLIC_DEPS deckhand::record deckhand::mcap deckhand::dds deckhand::realtime
)
