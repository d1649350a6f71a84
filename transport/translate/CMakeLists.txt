# deckhand::translate: pure translation between domain types and the IDL types (no DDS calls).
deckhand_add_library(translate
  SOURCES src/wheel_translate.cpp src/message_limits.cpp src/message_guards.cpp
  PUBLIC_DEPS deckhand::idl deckhand::tire_model deckhand::realtime
)
