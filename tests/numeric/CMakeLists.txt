deckhand_add_test(numeric_test
  SOURCES smooth_test.cpp require_test.cpp constants_test.cpp
  DEPS deckhand::numeric
)
