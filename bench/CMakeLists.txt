# Google Benchmark binaries. Figures are reported in the README, never asserted in tests.
function(deckhand_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${DECKHAND_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE DECKHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

deckhand_add_benchmark(tire_bench
  SOURCES tire_step_bench.cpp
  DEPS deckhand::tire_model deckhand::tire_io
)
deckhand_add_benchmark(sim_run_bench SOURCES sim_run_bench.cpp DEPS deckhand::sim_core)
deckhand_add_benchmark(diagnose_bench SOURCES diagnose_bench.cpp DEPS deckhand::workbench_sim)
deckhand_add_executable(frame_jitter SOURCES frame_jitter.cpp DEPS deckhand::realtime CLI11::CLI11)
deckhand_add_benchmark(realtime_bench
  SOURCES realtime_bench.cpp
  DEPS deckhand::realtime deckhand::translate deckhand::rsd_control deckhand::sim_io
)
deckhand_add_benchmark(mcap_bench SOURCES mcap_bench.cpp DEPS deckhand::mcap)
# DDS round trip (a CLI, not Google Benchmark: it reports a latency distribution and can run
# its two sides in two processes).
deckhand_add_executable(dds_pingpong SOURCES dds_pingpong.cpp DEPS deckhand::dds CLI11::CLI11)
# Vehicles per tire_service at 1 kHz and the VehicleState -> TireForces round trip beside a
# bare Fast DDS ping-pong of the same payloads (a CLI: starts tire_service itself; not in ctest).
deckhand_add_executable(tire_service_capacity SOURCES tire_service_capacity.cpp
  DEPS deckhand::dds deckhand::launch deckhand::realtime CLI11::CLI11)
target_compile_definitions(tire_service_capacity PRIVATE DECKHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
deckhand_add_benchmark(reader_bench SOURCES reader_bench.cpp
  DEPS deckhand::workbench deckhand::tire_fit deckhand::tire_io)
# Recorder CPU per 1000 messages, highest loss-free rate, replay timing error (a CLI: starts
# `deckhand record` / `deckhand replay` itself; not in ctest).
deckhand_add_executable(record_bench SOURCES record_bench.cpp DEPS deckhand::dds deckhand::launch deckhand::mcap CLI11::CLI11)
target_compile_definitions(record_bench PRIVATE DECKHAND_CLI="$<TARGET_FILE:deckhand>")
add_dependencies(record_bench deckhand)
# Calibration of diagnose's stated confidence on imperfect-model synthetic cases (a CLI:
# minutes; the table is in docs/workbench.md).
deckhand_add_executable(diagnose_calibration SOURCES diagnose_calibration.cpp DEPS deckhand::workbench_sim CLI11::CLI11)
target_compile_definitions(diagnose_calibration PRIVATE DECKHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
