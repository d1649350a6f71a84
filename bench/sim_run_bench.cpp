// Batch real-time factor (simulated seconds per wall second) of case3_straighten with
// Magic Formula transient tires and with brush tires (issue 3: aim >= 200x for MF), and of
// case7_traverse_reverse with brake drag (the cost of the brake law's regularisation, issue 8).
// Run: build/bench/sim_run_bench   (prints the factor per configuration)
#include <benchmark/benchmark.h>

#include <string>

#include "deckhand/sim_core/batch/batch_run.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"

namespace {

void run(benchmark::State& state, const std::string& scenario, const std::string& tire, bool transient,
         const std::string& effects = "") {
  const auto sc = deckhand::sim_core::load_scenario_file(std::string(DECKHAND_SOURCE_DIR) + "/data/scenarios/" +
                                                         scenario + ".yaml");
  deckhand::sim_core::RunOptions opt;
  opt.tire_model = tire;
  opt.transient = transient;
  opt.effects = effects;
  double simulated = 0.0, wall = 0.0;
  long steps = 0, rhs = 0, conv_fails = 0;
  for (auto _ : state) {
    const auto r = deckhand::sim_core::run_scenario(sc, opt);
    if (!r.integration.ok) {
      state.SkipWithError(r.integration.diagnostic.c_str());
      return;
    }
    simulated += r.integration.t_end_s;
    wall += r.wall_time_s;
    steps = r.integration.stats.steps;
    rhs = r.integration.stats.rhs_evals;
    conv_fails = r.integration.stats.nonlin_conv_fails + r.integration.stats.err_test_fails;
  }
  state.counters["realtime_factor"] = simulated / wall;
  state.counters["cvode_steps"] = static_cast<double>(steps);
  state.counters["rhs_evals"] = static_cast<double>(rhs);
  state.counters["fails"] = static_cast<double>(conv_fails);
}

void BM_Case3_MfTransient(benchmark::State& s) { run(s, "case3_straighten", "mf", true); }
void BM_Case3_BrushTransient(benchmark::State& s) { run(s, "case3_straighten", "brush", true); }
// The main wheels' brakes drag while the helicopter traverses and reverses (the spin passes zero).
void BM_Case7_MfTransientBrakeDrag(benchmark::State& s) { run(s, "case7_traverse_reverse", "mf", true, "+brake_drag"); }
void BM_Case7_MfSteadyBrakeDrag(benchmark::State& s) { run(s, "case7_traverse_reverse", "mf", false, "+brake_drag"); }
BENCHMARK(BM_Case3_MfTransient)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_Case3_BrushTransient)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Case7_MfTransientBrakeDrag)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Case7_MfSteadyBrakeDrag)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
