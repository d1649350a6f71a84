// compare: a model run against a measurement, channel by channel, independent of how the
// model run was produced (sim_core batch run, a recorded file, a test formula).
//
// The model's channels are resampled onto the measurement's sample times (resample.hpp:
// linear, no extrapolation); each measured output channel the model also has is compared
// (metrics.hpp: error = model - measured). Phases come from the model's kinematics
// (claw, heading, castor; complete and noise-free), falling back to the measured ones.
// The worst windows use the per-sample energy density sum_c (e_c / s_c)^2, with s_c the
// channel's noise sigma from the sidecar, else its RMS error (so each channel weighs
// about equally when the noise is unknown).
// Angle channels (angles.hpp: heading, castor, deck attitude) are resampled on the unwrapped
// model angle and compared with the measured series unwrapped and moved by whole turns onto
// the model's branch (ChannelComparison::measured holds that series).
#pragma once

#include <Eigen/Dense>

#include <map>
#include <string>
#include <vector>

#include "deckhand/workbench/measurement.hpp"
#include "deckhand/workbench/metrics.hpp"
#include "deckhand/workbench/phases.hpp"

namespace deckhand::workbench {

// A model run: canonical column name -> samples at time_s.
struct ModelRun {
  std::vector<double> time_s;
  std::map<std::string, std::vector<double>> channels;
  std::vector<std::string> effects;   // effects in the model (for reports)
  std::string label = "model";
};

struct ChannelComparison {
  std::string column;
  std::string unit;
  std::vector<double> measured;       // at the measurement times (NaN = not measured; angles on the model's branch)
  std::vector<double> model;          // resampled (NaN = outside the model's range / gap)
  std::vector<double> error;          // model - measured (NaN where either is missing)
  ChannelMetrics metrics;
  std::size_t model_missing = 0;      // measured samples where the model has no finite value
  double first_missing_s = 0.0;       // time of the first of them
};

struct CompareOptions {
  PhaseThresholds phases;
  WindowOptions windows;
  std::vector<std::string> channels;  // compare only these columns (empty = all outputs)
};

struct CompareResult {
  std::string measurement;            // csv path
  std::vector<double> time_s;         // the measurement's sample times
  std::vector<ChannelComparison> channels;
  std::vector<std::string> not_in_model;   // measured outputs the model does not produce
  std::vector<Phase> phases;          // per sample
  std::vector<double> energy_density; // per sample
  std::vector<FailureWindow> windows;
  std::vector<std::string> effects;
};

CompareResult compare(const Measurement& measured, const ModelRun& model, const CompareOptions& options = {});

// Fewest samples (model and measurement both present) a channel's metrics are reported
// from: RMS, NRMSE, fit % and Theil's shares of one or two samples say nothing.
constexpr std::size_t kMinCompareSamples = 10;

// Why the metrics of `r` must not be reported as a verdict, one sentence each (empty: they
// may): no channel compared, a channel with fewer than kMinCompareSamples samples, a
// non-finite RMS, maximum or bias, or a model without a finite value at measured samples
// (it stopped early or produced NaN). The relative metrics (NRMSE, fit %, Theil shares)
// may be undefined (NaN) for a constant measured channel; that is not a problem.
std::vector<std::string> comparison_problems(const CompareResult& r);

// The weighted residual layout for diagnose: which (channel, sample) entries enter and with
// which sigma. Fixed from the baseline comparison so that every candidate's residual
// vector lines up with r0.
struct ResidualLayout {
  struct Entry {
    std::size_t channel;              // index into CompareResult::channels
    std::size_t sample;
    double sigma;
  };
  std::vector<std::string> columns;   // channel columns, by index
  // Per column: for an angle the measured series unwrapped onto the baseline model's branch
  // (angles.hpp; the residual of every run is taken against it), else empty.
  std::vector<std::vector<double>> aligned;
  std::vector<Entry> entries;
  bool noise_known = true;            // false if any channel's sigma had to be estimated
};

// Entries where the baseline has both model and measurement; sigma = sidecar noise, else
// the baseline RMS error of that channel (then noise_known = false).
ResidualLayout residual_layout(const Measurement& measured, const CompareResult& baseline);

// r_i = (model - measured) / sigma for a model run on the layout. Returns false if the run
// has a missing value at an entry (e.g. it stopped early).
bool weighted_residual(const ResidualLayout& layout, const Measurement& measured, const ModelRun& run,
                       Eigen::VectorXd& r);

// Phase of each layout entry (for diagnose's per-phase breakdown).
std::vector<Phase> layout_phases(const ResidualLayout& layout, const CompareResult& baseline);

}  // namespace deckhand::workbench
