# A recorder system test: real processes (the deckhand tool and the project's processes in
# build/bin), DDS domains 50..79, real time: SERIAL. Shared test support:
# tests/recorder/support/recording_support.hpp.
function(deckhand_add_recorder_system_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PROCESSES" ${ARGN})
  deckhand_add_test(${name}
    SOURCES ${ARG_SOURCES}
    DEPS ${ARG_DEPS} deckhand::launch
    LABELS recorder dds system
    TIMEOUT 120
    SERIAL
  )
  target_compile_definitions(${name} PRIVATE DECKHAND_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    DECKHAND_CLI="$<TARGET_FILE:deckhand>")
  add_dependencies(${name} ${ARG_PROCESSES} deckhand)
endfunction()

add_subdirectory(mcap)
add_subdirectory(js)
add_subdirectory(record)
add_subdirectory(export)
add_subdirectory(replay)
