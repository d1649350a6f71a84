# deckhand::numeric: the small numeric helpers every folder shares (angle constants, C1 steps,
# argument checks). Standard library only (no I/O, no DDS): any library may depend on it.
deckhand_add_library(numeric
  SOURCES src/require.cpp
)
