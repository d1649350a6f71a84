# deckhand::record: records live DDS topics into MCAP (the raw CDR as it travelled, the IDL as
# schema). DDS reading on a thread of its own (DdsCapture), file writing on the recorder's.
# The IDL text is compiled in from idl/deckhand.idl (generated source in the build tree).
set(idl_file ${PROJECT_SOURCE_DIR}/idl/deckhand.idl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${idl_file})
file(READ ${idl_file} DECKHAND_IDL_TEXT)
configure_file(src/idl_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/idl_text.cpp @ONLY)
deckhand_add_library(record
  SOURCES
    ${CMAKE_CURRENT_BINARY_DIR}/generated/idl_text.cpp
    src/topic_catalog.cpp
    src/topic_filter.cpp
    src/sample_queue.cpp
    src/event_window.cpp
    src/dds_capture.cpp
    src/recorder.cpp
    src/start_gate.cpp
    src/recorder_commands.cpp
    src/sim_control_listener.cpp
  PUBLIC_DEPS deckhand::mcap deckhand::dds deckhand::idl
)
