#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UndefinedBehaviorSanitizer (g++) in
# build-asan/ (the normal build/ is untouched) and runs the whole test suite there. Any ASan
# report (use-after-free, overflow, leak at exit) or UBSan report fails the test that
# triggered it. The suite's short libFuzzer run is left out (scripts/fuzz.sh builds its own
# ASan+UBSan clang tree). The sanitizer options below reach every test and every process
# a test starts through the environment. Fast DDS is not instrumented, but ASan's allocator
# and LeakSanitizer still see its allocations. One report class is turned off, and only in
# the binaries that link deckhand::dds: new-delete-type-mismatch, a bug inside Fast DDS 2.9
# (transport/dds/src/sanitizer_fastdds.cpp names it; ASan has no suppression-file entry for
# that class, so it is a default option compiled into those binaries). Add a suppression
# only for a report truly inside a third-party library, with a comment naming why.
#
# Usage: scripts/sanitize.sh [ctest arguments...]
#   scripts/sanitize.sh                 # configure, build, run everything
#   scripts/sanitize.sh -R TirReader    # only some tests (the build is still complete)
#   SANITIZE_TARGETS="config_tests tire_io_tests" scripts/sanitize.sh -R 'YamlReader|TirReader'
#                                       # build only those test binaries (ccache keeps the
#                                       # instrumented objects, so a later run continues)
#   SANITIZE_TARGETS=checked scripts/sanitize.sh
#                                       # the binaries that have run clean (README "Sanitizers");
#                                       # ctest still lists the others' tests as "Not Run":
#                                       # pass -R/-L, or run the binaries directly
# Takes long: see README "Sanitizers" for the measured build and suite times.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SANITIZE_BUILD_DIR:-build-asan}
jobs=$(nproc 2>/dev/null || echo 2)
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# Leaks at exit fail a test; UBSan prints where (and aborts: -fno-sanitize-recover). Exit
# code 86, not the sanitizers' default 1: deckhand's own bad-input code is 1, and the CLI
# tests expect it, so a report in an error path would otherwise pass unseen.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1:strict_init_order=1:exitcode=86}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:exitcode=86}
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDECKHAND_SANITIZE=address,undefined \
  -DDECKHAND_FUZZ_IN_SUITE=OFF "${launcher[@]}" >/dev/null
# The test binaries (and fuzz replays) seen to run clean under ASan + UBSan so far.
checked="config_tests config_plausible_no_alloc_test tire_model_tests tire_io_tests tire_fit_tests
  tire_fit_detail_tests report_tests workbench_test sim_core_test dds_slot_tests dds_tests
  dds_alloc_tests mcap_test record_unit_test replay_unit_test cli_bad_input_test sim_core_node_test
  idl_tests allocation_counter_test numeric_test measurement_test security_files_tests rsd_terminal_test
  rsd_control_test station_bridge_test frame_path_allocation_test sim_commands_test realtime_test
  fuzz_tir_replay fuzz_tire_yaml_replay fuzz_rig_csv_replay fuzz_sidecar_yaml_replay fuzz_measurement_csv_replay
  fuzz_vehicle_yaml_replay fuzz_scenario_yaml_replay fuzz_model_yaml_replay cyclone_interop_test station_web_server_test
  record_system_test replay_test record_export_test record_export_channels_test workbench_report_test
  workbench_sim_test translate_tests deckhand sim_core tire_service rsd_controller
  station station_ownership_test station_browser_test"
if [ "${SANITIZE_TARGETS:-}" = checked ]; then
  SANITIZE_TARGETS=$checked
fi
if [ -n "${SANITIZE_TARGETS:-}" ]; then
  # shellcheck disable=SC2086  # a list of target names
  nice -n 15 cmake --build "$build" -j"$jobs" --target $SANITIZE_TARGETS
else
  nice -n 15 cmake --build "$build" -j"$jobs"
fi
built=$(date +%s)
echo "sanitize: build $(( (built - start) / 60 )) min"
set +e
ctest --test-dir "$build" -j"$jobs" --output-on-failure --timeout 1200 "$@"
rc=$?
set -e
echo "sanitize: suite $(( ($(date +%s) - built) / 60 )) min, exit $rc"
exit $rc
