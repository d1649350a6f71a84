deckhand_add_test(config_tests
  SOURCES yaml_reader_test.cpp plausible_test.cpp
  DEPS deckhand::config
)
# Own binary: it replaces the global operator new to count allocations.
deckhand_add_test(config_plausible_no_alloc_test
  SOURCES plausible_no_alloc_test.cpp
  DEPS deckhand::plausible
)
