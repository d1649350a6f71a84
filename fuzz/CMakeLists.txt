# Fuzz targets of the input readers (issue 9). One source per reader, each defining
# LLVMFuzzerTestOneInput (fuzz_support.hpp says what counts as a finding).
#  - With DECKHAND_FUZZ=ON (clang; scripts/fuzz.sh): libFuzzer executables <name>, built by
#    the target deckhand_fuzzers, instrumented with ASan and UBSan.
#  - Otherwise (the normal build): <name>_replay executables (replay_main.cpp) and one
#    ctest per target replaying the seed inputs from data/ and tests/data and every input a
#    fuzzing run has kept in fuzz/corpus/<name>/ (regressions stay fixed without clang).
set(DECKHAND_FUZZ_SEEDS_fuzz_tir
  ${PROJECT_SOURCE_DIR}/data/tires/seahawk_main.tir ${PROJECT_SOURCE_DIR}/data/tires/seahawk_tail.tir
  ${PROJECT_SOURCE_DIR}/tests/data/tir/MagicFormula52_Parameters.tir
  ${PROJECT_SOURCE_DIR}/tests/data/tir/MagicFormula61_Parameters.tir
  ${PROJECT_SOURCE_DIR}/tests/data/tir/MagicFormula62_Parameters.tir)
set(DECKHAND_FUZZ_SEEDS_fuzz_tire_yaml
  ${PROJECT_SOURCE_DIR}/data/tires/seahawk_main.yaml ${PROJECT_SOURCE_DIR}/data/tires/seahawk_tail.yaml
  ${PROJECT_SOURCE_DIR}/data/tires/airtrac_600_6.yaml)
set(DECKHAND_FUZZ_SEEDS_fuzz_vehicle_yaml ${PROJECT_SOURCE_DIR}/data/vehicles/seahawk_dltv.yaml)
file(GLOB DECKHAND_FUZZ_SEEDS_fuzz_scenario_yaml ${PROJECT_SOURCE_DIR}/data/scenarios/*.yaml)
set(DECKHAND_FUZZ_SEEDS_fuzz_model_yaml ${CMAKE_CURRENT_SOURCE_DIR}/corpus/fuzz_model_yaml)
set(DECKHAND_FUZZ_SEEDS_fuzz_sidecar_yaml
  ${PROJECT_SOURCE_DIR}/data/measurements/deck_trial_07.yaml ${PROJECT_SOURCE_DIR}/data/measurements/format_example.yaml)
set(DECKHAND_FUZZ_SEEDS_fuzz_measurement_csv
  ${PROJECT_SOURCE_DIR}/data/measurements/deck_trial_07.csv ${PROJECT_SOURCE_DIR}/data/measurements/format_example.csv)
set(DECKHAND_FUZZ_SEEDS_fuzz_rig_csv ${PROJECT_SOURCE_DIR}/data/rig/airtrac_brush_noise20.csv)

add_custom_target(deckhand_fuzzers)

function(deckhand_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  if(DECKHAND_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(deckhand_fuzzers ${name})
    set(exe ${name})
  else()
    set(exe ${name}_replay)
    add_executable(${exe} ${name}.cpp replay_main.cpp)
    if(DECKHAND_BUILD_TESTS)
      set(inputs ${DECKHAND_FUZZ_SEEDS_${name}})
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
        list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
      endif()
      list(REMOVE_DUPLICATES inputs)
      add_test(NAME fuzz.${name}.replays_seeds_and_findings COMMAND ${exe} ${inputs})
      set_tests_properties(fuzz.${name}.replays_seeds_and_findings PROPERTIES TIMEOUT 120 LABELS fuzz)
    endif()
  endif()
  target_compile_options(${exe} PRIVATE ${DECKHAND_WARNINGS})
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${exe} PRIVATE DECKHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${exe} PRIVATE ${ARG_DEPS})
endfunction()

# The short libFuzzer run of the test suite: scripts/fuzz.sh 5 (5 s per target, 8 targets)
# in a clang build folder of its own under this build. scripts/test.sh builds that folder
# before ctest (about 4 minutes on an idle 2-core machine), so the test only fuzzes; run
# alone, the test builds it first. Registered when clang++ is installed. The CI-sized run
# is `scripts/fuzz.sh 60`, a long one `scripts/fuzz.sh 3600`.
find_program(DECKHAND_CLANGXX clang++)
include(CMakeDependentOption)
cmake_dependent_option(DECKHAND_FUZZ_IN_SUITE "Short libFuzzer run (scripts/fuzz.sh 5) as a test" ON
                       "DECKHAND_BUILD_TESTS;NOT DECKHAND_FUZZ;DECKHAND_CLANGXX" OFF)
if(DECKHAND_FUZZ_IN_SUITE)
  add_test(NAME fuzz.libfuzzer_short_run_finds_nothing
           COMMAND ${CMAKE_COMMAND} -E env FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz-clang
                   bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 5)
  set_tests_properties(fuzz.libfuzzer_short_run_finds_nothing PROPERTIES TIMEOUT 1500 LABELS fuzz_run)
endif()

deckhand_add_fuzzer(fuzz_tir DEPS deckhand::tire_io deckhand::tire_model)
deckhand_add_fuzzer(fuzz_tire_yaml DEPS deckhand::tire_io deckhand::tire_model)
deckhand_add_fuzzer(fuzz_vehicle_yaml DEPS deckhand::sim_io)
deckhand_add_fuzzer(fuzz_scenario_yaml DEPS deckhand::sim_io)
deckhand_add_fuzzer(fuzz_model_yaml DEPS deckhand::workbench_sim deckhand::sim_effects)
deckhand_add_fuzzer(fuzz_sidecar_yaml DEPS deckhand::workbench)
deckhand_add_fuzzer(fuzz_measurement_csv DEPS deckhand::workbench)
deckhand_add_fuzzer(fuzz_rig_csv DEPS deckhand::tire_fit)
