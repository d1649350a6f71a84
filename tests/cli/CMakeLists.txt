# End-to-end tests of the deckhand CLI (run the real binary).
add_test(NAME cli.help_on_every_subcommand
  COMMAND ${CMAKE_COMMAND} -DDECKHAND=$<TARGET_FILE:deckhand> -P ${CMAKE_CURRENT_SOURCE_DIR}/help_test.cmake)
add_test(NAME cli.tire_sweep_prints_stable_columns
  COMMAND ${CMAKE_COMMAND} -DDECKHAND=$<TARGET_FILE:deckhand> -DSRC=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tire_sweep_test.cmake)
add_test(NAME cli.run_writes_measurement_csv_and_sidecar_with_effects
  COMMAND ${CMAKE_COMMAND} -DDECKHAND=$<TARGET_FILE:deckhand> -DSRC=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/run_test -P ${CMAKE_CURRENT_SOURCE_DIR}/run_test.cmake)
add_test(NAME cli.mcap_info_and_recover_on_an_unclosed_recording
  COMMAND ${CMAKE_COMMAND} -DDECKHAND=$<TARGET_FILE:deckhand> -DWRITER=$<TARGET_FILE:mcap_sample_writer>
          -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mcap_test -P ${CMAKE_CURRENT_SOURCE_DIR}/mcap_test.cmake)

# Issue 9: corrupted files and abused options against the real binary (exit codes, messages
# naming the place, nothing written).
deckhand_add_test(cli_bad_input_test
  SOURCES bad_input_test.cpp
  DEPS deckhand::dds
  LABELS cli
)
target_compile_definitions(cli_bad_input_test PRIVATE DECKHAND_EXE="$<TARGET_FILE:deckhand>")
add_dependencies(cli_bad_input_test deckhand)
