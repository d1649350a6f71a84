// Cost of the tire library's hot paths: one steady-state evaluation per model and one
// wheel step (Magic Formula with turn slip + the nonlinear transient update), the work
// the tire service does per wheel per frame.
//   build/bench/tire_bench --benchmark_min_time=0.5
// Instruction counts (perf stat has no hardware counters on this VM): valgrind --tool=callgrind
//   --toggle-collect='*ContactPointTransientModel::advance*' build/bench/tire_bench
//   --benchmark_filter='WheelStep/mf_turn_slip_transient_held_load/iterations' (4096 steps: divide by 4096;
//   also mf_transient/ and mf_turn_slip_transient/ .../iterations)
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "deckhand/tire_io/tire_loader.hpp"
#include "deckhand/tire_model/model_registry.hpp"
#include "deckhand/tire_model/wheel_step.hpp"

namespace {

using namespace deckhand::tire_model;

const TireData& main_tire() {
  static const TireData data =
      deckhand::tire_io::load_tire_data(std::string(DECKHAND_SOURCE_DIR) + "/data/tires/seahawk_main.yaml");
  return data;
}

void BM_SteadyState(benchmark::State& state, const char* model_name, bool turn_slip) {
  const auto model = make_steady_state_model(model_name, main_tire());
  SteadyStateOptions opt;
  opt.turn_slip = turn_slip;
  SlipInputs in;
  in.fz_N = 36000.0;
  in.mu = 0.9;
  in.kappa = 0.01;
  in.phi_per_m = turn_slip ? 0.4 : 0.0;
  double alpha = 0.0;
  for (auto _ : state) {
    in.alpha_rad = alpha;
    alpha = alpha > 0.5 ? -0.5 : alpha + 0.013;  // walk the curve so nothing is cached
    benchmark::DoNotOptimize(model->evaluate(in, opt));
  }
}
BENCHMARK_CAPTURE(BM_SteadyState, mf, "mf", false);
BENCHMARK_CAPTURE(BM_SteadyState, mf_turn_slip, "mf", true);
BENCHMARK_CAPTURE(BM_SteadyState, similarity, "similarity", false);
BENCHMARK_CAPTURE(BM_SteadyState, smiley_horne, "smiley_horne", false);
BENCHMARK_CAPTURE(BM_SteadyState, brush, "brush", false);
// Default discretisation (rows x elements of brush.hpp) with combined slip and turn slip.
BENCHMARK_CAPTURE(BM_SteadyState, brush_turn_slip, "brush", true);

// The kinematics of 4 s of a castor-like manoeuvre at 1 kHz (cycled by the benchmarks), made
// before timing so the figures are the tire step alone.
constexpr double kManoeuvreDt_s = 1e-3;
std::vector<ContactKinematics> castor_like_manoeuvre() {
  constexpr std::size_t kSamples = 4096;
  std::vector<ContactKinematics> kin(kSamples);
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double t = static_cast<double>(i) * kManoeuvreDt_s;
    ContactKinematics& k = kin[i];
    k.fz_N = 36000.0;
    k.mu = 0.9;
    k.vcx_mps = 0.3 * std::cos(0.7 * t);
    k.vcy_mps = 0.1 * std::sin(1.3 * t);
    k.spin_radps = k.vcx_mps / 0.33;
    k.yaw_rate_radps = 0.2 * std::sin(0.9 * t);
  }
  return kin;
}

// One wheel step at 1 kHz: a castor-like manoeuvre (slip and swivel varying every step).
// held_load: the caller keeps the load characteristics between steps (LoadCharacteristicsCache;
// Fz and mu are constant here, as between a wheel step and its sensitivity probes).
void BM_WheelStep(benchmark::State& state, bool turn_slip, bool held_load) {
  const auto steady = make_steady_state_model("mf", main_tire());
  const auto transient = make_transient_model(*steady, main_tire());
  TransientOptions opt;
  opt.steady.turn_slip = turn_slip;
  TransientState x;
  TransientOutput out;
  constexpr double dt_s = kManoeuvreDt_s;
  const std::vector<ContactKinematics> kin = castor_like_manoeuvre();
  const std::size_t kSamples = kin.size();
  std::size_t i = 0;
  LoadCharacteristicsCache cache;
  for (auto _ : state) {
    if (held_load) {
      transient->advance(x, kin[i], opt, dt_s, out, cache);
    } else {
      transient->advance(x, kin[i], opt, dt_s, out);
    }
    benchmark::DoNotOptimize(out);
    if (++i == kSamples) i = 0;
  }
}
BENCHMARK_CAPTURE(BM_WheelStep, mf_transient, false, false);
BENCHMARK_CAPTURE(BM_WheelStep, mf_turn_slip_transient, true, false);
BENCHMARK_CAPTURE(BM_WheelStep, mf_turn_slip_transient_held_load, true, true);
// One pass over the manoeuvre (fixed work, for instruction counts: callgrind of .../iterations:4096).
BENCHMARK_CAPTURE(BM_WheelStep, mf_transient, false, false)->Iterations(4096);
BENCHMARK_CAPTURE(BM_WheelStep, mf_turn_slip_transient, true, false)->Iterations(4096);
BENCHMARK_CAPTURE(BM_WheelStep, mf_turn_slip_transient_held_load, true, true)->Iterations(4096);

// One wheel step with its sensitivity (step_wheel: the step and 8 probes at +-Vcx, Vcy, spin and
// yaw rate), the tire service's work per wheel per frame, same manoeuvre with turn slip.
void BM_WheelStepWithSensitivity(benchmark::State& state) {
  const auto steady = make_steady_state_model("mf", main_tire());
  const auto transient = make_transient_model(*steady, main_tire());
  const WheelTire tire = make_wheel_tire(main_tire(), steady.get(), transient.get());
  TransientOptions opt;
  opt.steady.turn_slip = true;
  TransientState x;
  constexpr double dt_s = kManoeuvreDt_s;
  const std::vector<ContactKinematics> kin = castor_like_manoeuvre();
  const std::size_t kSamples = kin.size();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(step_wheel(tire, x, kin[i], opt, dt_s, true));
    if (++i == kSamples) i = 0;
  }
}
BENCHMARK(BM_WheelStepWithSensitivity);
// Instructions: callgrind --toggle-collect='*step_wheel*' of this (4096 frames of 9 advances).
BENCHMARK(BM_WheelStepWithSensitivity)->Iterations(4096);

// Load reference: 16 std::atan calls (about what one wheel step makes). On this shared machine
// absolute times drift with the load; the ratio WheelStep / AtanReference of one run does not.
void BM_AtanReference16(benchmark::State& state) {
  double x = 0.1;
  for (auto _ : state) {
    double sum = 0.0;
    for (int k = 0; k < 16; ++k) sum += std::atan(x + 0.01 * k);
    benchmark::DoNotOptimize(sum);
    x = x > 5.0 ? 0.1 : x + 0.37;
  }
}
BENCHMARK(BM_AtanReference16);

}  // namespace

BENCHMARK_MAIN();
