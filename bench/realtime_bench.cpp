// Cost of the real-time building blocks per frame: input check of a TireForces sample,
// frame statistics update, one scripted RSD controller step.
#include <benchmark/benchmark.h>

#include <array>

#include "deckhand/realtime/frame_statistics.hpp"
#include "deckhand/realtime/input_guard.hpp"
#include "deckhand/rsd_control/controller_file.hpp"
#include "deckhand/rsd_control/scripted_controller.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/sim_core/io/vehicle_file.hpp"
#include "deckhand/translate/message_guards.hpp"

namespace {

using namespace deckhand;

void BM_InputGuardTireForces(benchmark::State& state) {
  realtime::InputGuard guard;
  const auto topic = translate::add_tire_forces_topic(guard);
  msg::TireForces s;  // a plausible answer: every one of its 75 numbers is checked
  s.stamp().sim_time_s(1.0);
  s.frame_dt_s(1e-3);
  s.compute_time_s(1e-5);
  for (msg::WheelForces& w : s.wheels()) w.fx_N(100.0);
  std::uint64_t step = 0;
  for (auto _ : state) {
    s.stamp().step(++step);
    benchmark::DoNotOptimize(translate::check_tire_forces(guard, topic, s, step));
  }
}
BENCHMARK(BM_InputGuardTireForces);

void BM_FrameStatisticsRecord(benchmark::State& state) {
  realtime::FrameStatistics stats(1'000'000);
  std::int64_t x = 1000;
  for (auto _ : state) {
    x = (x * 1103515245 + 12345) % 5'000'000;
    stats.record_frame(x, x / 2, false);
  }
  benchmark::DoNotOptimize(stats.summary());
}
BENCHMARK(BM_FrameStatisticsRecord);

void BM_ScriptedControllerStep(benchmark::State& state) {
  const std::string src = DECKHAND_SOURCE_DIR;
  const sim_core::Scenario sc = sim_core::load_scenario_file(src + "/data/scenarios/case3_straighten.yaml");
  const sim_core::VehicleParams v = sim_core::load_vehicle_file(sc.vehicle_file);
  rsd_control::ScriptedController c(rsd_control::load_scripted_params(src + "/data/controllers/rsd_scripted.yaml"),
                                    v.rsd, sc.inputs.claw_x_m, sc.inputs.claw_y_m);
  rsd_control::CarriageMeasurement m;
  m.has_probe_force = true;
  double t = 0.0;
  for (auto _ : state) {
    t = t > 20.0 ? 0.0 : t + 1e-3;
    m.t_s = t;
    benchmark::DoNotOptimize(c.step(m));
  }
}
BENCHMARK(BM_ScriptedControllerStep);

}  // namespace

BENCHMARK_MAIN();
