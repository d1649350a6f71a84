// Cost of the model engineer's loop (issues 8 and 10: on 2 cores, `compare --add` under 20 s
// and a full `diagnose` under 60 s on a 30 s measurement).
//
// Measurements:
//  - 30 s: case 7 (reverse traverse, the castor flips twice) cut to 30 s with turn slip
//    hidden and the sensors of a real trial file: 50 Hz with jitter, a logger gap, 0.2 mm of
//    noise on the claw inputs (smoothed by the runner), a 0.5 deg deck heel, the heading
//    wrapped. The file of docs/workbench.md's "Measured" table (synth seed 21).
//  - 60 s: case 1's lateral pivot and case 2's diagonal move, out and back, castor friction
//    hidden, clean inputs (the original diagnose benchmark, ten candidates).
// Benchmarks:
//  BM_BaselineRun30s/1      one physical run of the 30 s file (the unit everything costs);
//                           /0 the same with the former polyline inputs (restart per knot);
//  BM_TurnSlipRun30s        the same with turn slip on;
//  BM_CompareAddTurnSlip30s what `deckhand compare t30.csv --add turn_slip --threads 2` does
//                           (/1; /0 as in session 6: without the speculative first column);
//  BM_Diagnose30s           what `deckhand diagnose t30.csv --threads 2` does (every candidate);
//  BM_DiagnoseTenCandidates60s.
// Counters: wall (the benchmark's real time) and cpu_s, the process CPU time of the work
// (both threads; on a shared machine CPU time is the figure that does not depend on the
// load), simulations (physical runs), cache_hits, and per simulation its CPU time and the
// CVODE statistics (steps, right-hand-side evaluations including the difference-quotient
// Jacobian's, Jacobian evaluations, error-test and nonlinear-convergence failures, restarts).
// BM_CompareAddTurnSlip30s also counts the simulations of the add's phases (sims_first_fit,
// sims_refine, sims_final_compare: the baseline run before them is 1), critical_cpu_s (the
// CPU time along the fits' critical path: their wall time on 2 idle cores, load-independent)
// and after_rms_per_noise (the final mean RMS / noise over the channels: the accuracy).
// The label gives the verdict or the fitted parameters.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "deckhand/workbench/diagnose.hpp"
#include "deckhand/workbench/sim_runner.hpp"
#include "deckhand/workbench/study.hpp"
#include "deckhand/workbench/synth.hpp"
#include "deckhand/workbench/workflow.hpp"

namespace wb = deckhand::workbench;
namespace fs = std::filesystem;

namespace {

constexpr int kThreads = 2;  // the machine's cores

constexpr const char* kScenario60s = R"(name: bench_diagnose_60s
description: "60 s: lateral pivot out and back, diagonal out and back, lateral the other way"
vehicle: seahawk_dltv
duration_s: 60.0
output_rate_hz: 50.0
initial: {heading_deg: 0.0, castor_deg: 0.0, claw_x_m: 0.0, claw_y_m: 0.0}
castor_locked: false
deck_mu: dry
drive:
  mode: claw
  start_s: 1.0
  legs:
    - {dy_m: 0.4, speed_mps: 0.1, hold_s: 3.0}
    - {dy_m: -0.4, speed_mps: 0.1, hold_s: 3.0}
    - {dx_m: -0.9, dy_m: 0.6, duration_s: 6.0, hold_s: 3.0}
    - {dx_m: 0.9, dy_m: -0.6, duration_s: 6.0, hold_s: 3.0}
    - {dy_m: -0.4, speed_mps: 0.1, hold_s: 3.0}
    - {dy_m: 0.4, speed_mps: 0.1, hold_s: 3.0}
)";

const std::vector<std::string> kTenCandidates = {
    "turn_slip", "castor_friction", "camber", "camber_transient", "ply_steer_conicity", "brake_drag",
    "deck_mu",   "sensor_bias(probe_fy_N)", "sensor_delay(heading_deg)", "sensor_gain(probe_fx_N)"};

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

const wb::Measurement& measurement_60s() {
  static const wb::Measurement m = [] {
    const fs::path dir = fs::temp_directory_path() / "deckhand_diagnose_bench";
    fs::create_directories(dir);
    const fs::path sc = dir / "bench_diagnose_60s.yaml";
    std::ofstream(sc) << kScenario60s;
    wb::SynthConfig c;
    c.scenario = sc.string();
    c.effects = "+castor_friction";
    c.effect_parameters = {{"castor_friction", "torque_Nm", 300.0}};
    c.jitter = 0.3;
    c.seed = 60;
    return wb::synthesize(c).measurement;
  }();
  return m;
}

// Same as `deckhand synth data/scenarios/case7_traverse_reverse.yaml --duration 30 --effects
// +turn_slip --effect-param turn_slip.torsional_stiffness_main_Nm_per_rad=40000 --effect-param
// turn_slip.spin_relaxation_length_m=0.45 --rate 50 --jitter 0.3 --gap 12:12.5 --input-noise
// claw_x_m=0.0002 --input-noise claw_y_m=0.0002 --deck-heel 0.5 --wrap-heading --seed 21`.
const wb::Measurement& measurement_30s() {
  static const wb::Measurement m = [] {
    wb::SynthConfig c;
    c.scenario = std::string(DECKHAND_SOURCE_DIR) + "/data/scenarios/case7_traverse_reverse.yaml";
    c.duration_s = 30.0;
    c.effects = "+turn_slip";
    c.effect_parameters = {{"turn_slip", "torsional_stiffness_main_Nm_per_rad", 40000.0},
                           {"turn_slip", "spin_relaxation_length_m", 0.45}};
    c.sample_rate_hz = 50.0;
    c.jitter = 0.3;
    c.gaps = {{12.0, 12.5}};
    c.input_noise = {{"claw_x_m", 2e-4}, {"claw_y_m", 2e-4}};
    c.deck_heel_deg = 0.5;
    c.wrap_heading = true;
    c.seed = 21;
    return wb::synthesize(c).measurement;
  }();
  return m;
}

// Runs `work` once on a fresh runner (fresh cache) and sets the counters.
void measure(benchmark::State& state, const std::function<std::string(const wb::SimRunner&)>& work,
             const wb::SimRunnerOptions& options = {}) {
  std::string label;
  wb::RunStatistics s;
  double cpu = 0.0;
  for (auto _ : state) {
    const wb::SimRunner runner(options);
    const double cpu0 = process_cpu_s();
    label = work(runner);
    cpu = process_cpu_s() - cpu0;
    s = runner.statistics();
  }
  const double n = s.simulations > 0 ? static_cast<double>(s.simulations) : 1.0;
  state.counters["cpu_s"] = cpu;
  state.counters["simulations"] = static_cast<double>(s.simulations);
  state.counters["cache_hits"] = static_cast<double>(s.cache_hits);
  state.counters["sim_cpu_s"] = s.cpu_s;
  state.counters["cpu_per_sim_s"] = s.cpu_s / n;
  state.counters["max_sim_cpu_s"] = s.max_cpu_s;
  state.counters["steps_per_sim"] = static_cast<double>(s.steps) / n;
  state.counters["rhs_per_sim"] = static_cast<double>(s.rhs_evals) / n;
  state.counters["jac_per_sim"] = static_cast<double>(s.jac_evals) / n;
  state.counters["etf_per_sim"] = static_cast<double>(s.err_test_fails) / n;
  state.counters["ncf_per_sim"] = static_cast<double>(s.nonlin_conv_fails) / n;
  state.counters["reinit_per_sim"] = static_cast<double>(s.reinits) / n;
  state.SetLabel(label);
}

std::string describe(const wb::AddedEffect& a) {
  std::string s = a.candidate;
  for (std::size_t j = 0; j < a.parameters.size(); ++j) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " %s=%.4g", a.parameters[j].name.c_str(), a.fitted[j]);
    s += buf;
  }
  return s;
}

wb::DiagnoseOptions cli_options() {
  wb::DiagnoseOptions o;  // the CLI's defaults with --threads 2
  o.threads = kThreads;
  return o;
}

// Arg 1: the smoothed claw inputs as cubic splines (the runner's default); arg 0: as the
// former knot polyline with a CVODE restart at every knot (the before of issue 10).
void BM_BaselineRun30s(benchmark::State& state) {
  const wb::Measurement& m = measurement_30s();
  wb::SimRunnerOptions o;
  o.smooth_input_spline = state.range(0) != 0;
  measure(
      state,
      [&](const wb::SimRunner& runner) {
        const wb::ModelRun r = runner.run(m, {});
        benchmark::DoNotOptimize(r);
        return std::string(o.smooth_input_spline ? "one run, spline inputs" : "one run, polyline inputs");
      },
      o);
}
BENCHMARK(BM_BaselineRun30s)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// The same with turn slip on at its defaults (the runs of the turn_slip fit cost more).
void BM_TurnSlipRun30s(benchmark::State& state) {
  const wb::Measurement& m = measurement_30s();
  measure(state, [&](const wb::SimRunner& runner) {
    wb::ModelSetup s;
    s.effects = "+turn_slip";
    const wb::ModelRun r = runner.run(m, s);
    benchmark::DoNotOptimize(r);
    return std::string("one run, +turn_slip");
  });
}
BENCHMARK(BM_TurnSlipRun30s)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

void BM_CompareAddTurnSlip30s(benchmark::State& state) {
  const std::vector<wb::Measurement> ms = {measurement_30s()};
  measure(state, [&](const wb::SimRunner& runner) {
    const wb::CompareResult base = wb::compare(ms.front(), runner.run(ms.front(), {}));
    wb::AddOptions opt;  // as run_compare sets them
    opt.fit = cli_options();
    opt.speculative_first_column = state.range(0) != 0;
    std::vector<std::size_t> at_stage;  // simulations when each stage starts
    opt.progress = [&](const std::string&) { at_stage.push_back(runner.statistics().simulations); };
    const wb::AddedEffect a = wb::add_effect(runner, ms, {}, "turn_slip", opt);
    const std::size_t before_final = runner.statistics().simulations;
    const wb::CompareResult after = wb::compare(ms.front(), runner.run(ms.front(), a.setup));
    benchmark::DoNotOptimize(base);
    benchmark::DoNotOptimize(after);
    if (at_stage.size() == 2) {
      state.counters["sims_first_fit"] = static_cast<double>(at_stage[1] - at_stage[0]);
      state.counters["sims_refine"] = static_cast<double>(before_final - at_stage[1]);
    }
    state.counters["sims_final_compare"] = static_cast<double>(runner.statistics().simulations - before_final);
    state.counters["critical_cpu_s"] = a.critical_cpu_s;
    double sum = 0.0;  // the fall: mean over channels of RMS / noise
    for (const auto& c : after.channels) sum += c.metrics.rms / c.metrics.noise_sigma.value_or(1.0);
    state.counters["after_rms_per_noise"] = after.channels.empty() ? 0.0 : sum / static_cast<double>(after.channels.size());
    return describe(a);
  });
}
BENCHMARK(BM_CompareAddTurnSlip30s)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

std::string diagnose_label(const wb::DiagnoseResult& d) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "verdict %s (confidence %.2f, %zu candidates)", d.verdict.c_str(), d.confidence,
                d.candidates.size());
  return buf;
}

void BM_Diagnose30s(benchmark::State& state) {
  const std::vector<wb::Measurement> ms = {measurement_30s()};
  measure(state, [&](const wb::SimRunner& runner) {
    const wb::StudyProblem study = wb::build_study(runner, ms, {});
    return diagnose_label(wb::diagnose(study.problem, cli_options()));
  });
}
BENCHMARK(BM_Diagnose30s)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

void BM_DiagnoseTenCandidates60s(benchmark::State& state) {
  const std::vector<wb::Measurement> ms = {measurement_60s()};
  measure(state, [&](const wb::SimRunner& runner) {
    wb::StudyProblem study = wb::build_study(runner, ms, {});
    wb::restrict_candidates(study.problem, kTenCandidates);
    if (study.problem.candidates.size() != kTenCandidates.size()) return std::string("candidate list changed");
    return diagnose_label(wb::diagnose(study.problem, cli_options()));
  });
}
BENCHMARK(BM_DiagnoseTenCandidates60s)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
