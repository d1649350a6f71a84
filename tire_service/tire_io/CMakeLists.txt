# deckhand::tire_io: reading and writing tire files (.tir property files, YAML tire files).
deckhand_add_library(tire_io
  SOURCES
    src/tir_reader.cpp
    src/tir_magic_formula.cpp
    src/tire_yaml.cpp
    src/tire_loader.cpp
    src/tire_sanity.cpp
  PUBLIC_DEPS deckhand::tire_model deckhand::config deckhand::plausible
)
