# deckhand::config: strict YAML configuration reading with file/line/key errors, and the
# plausible-range table every reader checks numbers against (plausible/, its own target
# so that non-YAML readers and a DDS input guard can use it without yaml-cpp).
add_subdirectory(plausible)
deckhand_add_library(config
  SOURCES src/yaml_reader.cpp
  PUBLIC_DEPS yaml-cpp deckhand::plausible
)
