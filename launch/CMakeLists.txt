# deckhand::launch: starting and stopping a local Deckhand system (ProcessSet) and
# `deckhand launch` (the processes, their Health on the terminal, clean shutdown).
deckhand_add_library(launch
  SOURCES src/process_set.cpp src/launch.cpp
  PRIVATE_DEPS deckhand::dds deckhand::record fmt::fmt
)
