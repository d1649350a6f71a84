// SimRunner: the workbench's ModelRunner on top of sim_core's batch run.
//
// run(measurement, setup) builds a sim_core Scenario from the measurement itself:
//   inputs   the measurement's input columns as time series (claw_x/claw_y linear,
//            rsd_cmd_* held, deck_roll/deck_pitch, deck_mu, brake_left/right; NaN cells
//            skipped; a missing input is zero, deck_mu falls back to the sidecar); a
//            linearly interpolated input with a declared noise sigma (sidecar `noise`) is
//            smoothed first (input_smoother.hpp: RTS smoother with that sigma), so that the
//            model is not driven by sensor noise,
//   sidecar  vehicle, drive, initial state, castor_locked, deck_mu,
//   setup    effect switches (docs/physics.md section 6, relative to the default model),
//            effect parameters and channels, and a deck_mu override (replaces the
//            sidecar value and any deck_mu column),
// integrates from t = 0 to the last sample (plus one output step, so that the linear
// resampling covers it) and returns every output column of the run.
//
// Measurement effects (acts_on_channel: bias, gain, delay) change only the finished
// output table, so the runner caches the physical run (keyed by everything but the
// measurement effects) and applies those effects with sim_core's EffectSet on a copy:
// screening sensor_bias on twenty channels costs one simulation. Angle columns of the run
// (heading_deg, castor_deg) are unwrapped (continuous) before those effects. Thread-safe.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "deckhand/sim_core/integration/cvode_integrator.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/sim_core/model/output_table.hpp"
#include "deckhand/workbench/study.hpp"

namespace deckhand::workbench {

// CVODE settings of the workbench's runs: the project's tolerances, and Jacobians kept for
// up to 250 steps (CVODE re-evaluates one on any Newton failure): the fits run one file
// hundreds of times, and the difference-quotient Jacobian was ~45 % of the right-hand sides.
inline sim_core::IntegratorSettings workbench_integrator() {
  sim_core::IntegratorSettings s;
  s.jacobian_max_steps = 250;
  return s;
}

struct SimRunnerOptions {
  std::optional<std::string> tire_model;      // both axles; default: "mf"
  bool transient = true;                      // transient tires (the project default)
  sim_core::IntegratorSettings integrator = workbench_integrator();  // CVODE settings
  // Model output rate before the linear resampling. The probe force jumps where the claw
  // velocity does; a fine grid keeps the resampling error at those jumps small (and
  // equal to the synthetic truth's, which is sampled from the same grid).
  double output_rate_hz = 200.0;
  std::size_t cache_entries = 64;             // physical runs kept for the measurement effects
  bool smooth_noisy_inputs = true;            // false: drive the model with the raw samples
  // The smoothed input drives the model as the natural cubic spline through the smoothed
  // samples (C2: CVODE integrates through the samples without a stop). false: the former
  // polyline, reduced to the knots (polyline.hpp) whose linear interpolation is within
  // input_knot_tolerance of its noise sigma of the smoothed samples, with a CVODE restart
  // at every knot (its velocity steps there); kept for the benchmark's before/after.
  bool smooth_input_spline = true;
  double input_knot_tolerance = 0.01;
};

// How one input column was smoothed (for progress lines and reports).
struct InputSmoothing {
  std::string column;
  double sigma = 0.0;          // declared noise
  double jerk_psd = 0.0;       // maximum-likelihood q of the smoother
  double residual_rms = 0.0;   // RMS of raw - smoothed
};

// What the physical runs of a SimRunner cost so far (for progress lines and benchmarks):
// CPU time is the integrating thread's (CLOCK_THREAD_CPUTIME_ID), so it does not depend on
// the load of a shared machine; the CVODE counters are summed over the runs.
struct RunStatistics {
  std::size_t simulations = 0;       // physical runs (cache misses)
  std::size_t cache_hits = 0;        // runs answered from the cache
  double cpu_s = 0.0;                // CPU time in the physical runs
  double max_cpu_s = 0.0;            // the most expensive single run
  double simulated_s = 0.0;          // model time integrated
  long steps = 0;
  long rhs_evals = 0;                // including the difference-quotient Jacobian's
  long jac_evals = 0;
  long err_test_fails = 0;
  long nonlin_iters = 0;
  long nonlin_conv_fails = 0;
  long reinits = 0;                  // restarts at input breakpoints
};

class SimRunner final : public ModelRunner {
 public:
  explicit SimRunner(SimRunnerOptions options = {});
  ~SimRunner() override;

  ModelRun run(const Measurement& m, const ModelSetup& setup) const override;
  std::vector<EffectInfo> catalogue() const override;
  std::vector<std::string> active_effects(const ModelSetup& setup) const override;

  // The scenario the runner integrates for `m` (inputs, initial state, deck mu); exposed
  // for tests and for `deckhand compare --verbose`.
  sim_core::Scenario scenario_for(const Measurement& m, const std::optional<double>& deck_mu) const;

  std::size_t simulations() const;            // physical runs done so far (cache misses)
  RunStatistics statistics() const;           // their cost so far

  // The inputs of `m` that are smoothed before they drive the model (empty if none or if
  // options.smooth_noisy_inputs is off).
  std::vector<InputSmoothing> input_smoothing(const Measurement& m) const;

 private:
  struct Vehicle;
  const Vehicle& vehicle_for(const Measurement& m) const;
  sim_core::OutputTable physical_run(const Measurement& m, const ModelSetup& physical) const;
  sim_core::TimeSeries input_series(const Measurement& m, const std::string& column,
                                    sim_core::TimeSeries::Interpolation interp) const;
  struct Smoothed;

  SimRunnerOptions options_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::shared_ptr<const Vehicle>> vehicles_;     // by resolved path
  mutable std::map<std::string, sim_core::OutputTable> cache_;
  mutable std::map<std::string, std::shared_ptr<const Smoothed>> smoothed_;   // by measurement + column
  mutable std::vector<std::string> cache_order_;
  mutable RunStatistics stats_;
};

// Splits `setup` into its physical part and its measurement effects (acts_on_channel).
ModelSetup physical_part(const ModelSetup& setup);
// The "+a,-b" switches of `setup` that name measurement effects ("+sensor_bias" ...).
std::string measurement_switches(const ModelSetup& setup);

}  // namespace deckhand::workbench
