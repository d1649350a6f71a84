#include "deckhand/workbench/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "deckhand/workbench/angles.hpp"
#include "deckhand/workbench/resample.hpp"

namespace deckhand::workbench {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> model_at(const ModelRun& run, const std::string& column, const std::vector<double>& t) {
  const auto it = run.channels.find(column);
  if (it == run.channels.end()) return {};
  if (it->second.size() != run.time_s.size()) {
    throw std::invalid_argument("model run: channel '" + column + "' length differs from time_s");
  }
  const TimeSeries series{run.time_s, it->second};
  return is_angle_column(column) ? resample_angle_deg(series, t) : resample_linear(series, t);
}

// Model kinematics if the model has them, else the measured channel, else empty.
std::vector<double> kinematic(const Measurement& m, const ModelRun& run, const std::string& column) {
  std::vector<double> v = model_at(run, column, m.time_s);
  if (!v.empty()) return v;
  if (const Channel* c = m.find(column)) return c->values;
  return {};
}
}  // namespace

CompareResult compare(const Measurement& measured, const ModelRun& model, const CompareOptions& options) {
  CompareResult out;
  out.measurement = measured.csv_path;
  out.time_s = measured.time_s;
  out.effects = model.effects;
  for (const Channel* c : measured.outputs()) {
    if (!options.channels.empty() &&
        std::find(options.channels.begin(), options.channels.end(), c->column) == options.channels.end()) {
      continue;
    }
    std::vector<double> y_model = model_at(model, c->column, measured.time_s);
    if (y_model.empty()) {
      out.not_in_model.push_back(c->column);
      continue;
    }
    ChannelComparison cc;
    cc.column = c->column;
    cc.unit = c->unit;
    cc.measured = c->values;
    cc.model = std::move(y_model);
    cc.error.resize(cc.measured.size());
    // An angle's error on the circle: the measured series unwrapped and moved onto the
    // model's branch (angles.hpp), so that metrics and plots see the same difference.
    if (is_angle_column(c->column)) cc.measured = align_angle_deg(cc.measured, cc.model);
    for (std::size_t i = 0; i < cc.error.size(); ++i) {
      const bool both = std::isfinite(cc.model[i]) && std::isfinite(cc.measured[i]);
      cc.error[i] = both ? cc.model[i] - cc.measured[i] : kNaN;
      if (std::isfinite(cc.measured[i]) && !std::isfinite(cc.model[i])) {
        if (cc.model_missing++ == 0) cc.first_missing_s = measured.time_s[i];
      }
    }
    cc.metrics = channel_metrics(cc.measured, cc.model, measured.noise_sigma(c->column));
    cc.metrics.column = c->column;
    cc.metrics.unit = c->unit;
    out.channels.push_back(std::move(cc));
  }
  Kinematics k;
  k.time_s = measured.time_s;
  k.claw_x_m = kinematic(measured, model, "claw_x_m");
  k.claw_y_m = kinematic(measured, model, "claw_y_m");
  if (k.claw_x_m.empty() || k.claw_y_m.empty()) {
    k.claw_x_m.clear();
    k.claw_y_m.clear();
  }
  k.heading_deg = kinematic(measured, model, "heading_deg");
  k.castor_deg = kinematic(measured, model, "castor_deg");
  out.phases = classify_phases(k, options.phases);
  out.energy_density.assign(out.time_s.size(), 0.0);
  for (const auto& c : out.channels) {
    const double s = c.metrics.noise_sigma.value_or(c.metrics.rms);
    if (!(s > 0.0)) continue;
    for (std::size_t i = 0; i < c.error.size(); ++i) {
      if (std::isfinite(c.error[i])) out.energy_density[i] += (c.error[i] / s) * (c.error[i] / s);
    }
  }
  out.windows = worst_windows(out.time_s, out.energy_density, out.phases, options.windows);
  return out;
}

std::vector<std::string> comparison_problems(const CompareResult& r) {
  std::vector<std::string> out;
  if (r.channels.empty()) out.push_back("no measured output channel is produced by the model: nothing was compared");
  for (const auto& c : r.channels) {
    const auto& m = c.metrics;
    if (c.model_missing > 0) {
      out.push_back(c.column + ": the model has no finite value at " + std::to_string(c.model_missing) + " of the " +
                    std::to_string(c.model_missing + m.samples) + " measured samples (first at t = " +
                    std::to_string(c.first_missing_s) + " s)");
    }
    if (m.samples < kMinCompareSamples) {
      out.push_back(c.column + ": " + std::to_string(m.samples) + " sample(s) with both model and measurement; metrics need at least " +
                    std::to_string(kMinCompareSamples));
    } else if (!std::isfinite(m.rms) || !std::isfinite(m.max_abs_error) || !std::isfinite(m.bias)) {
      out.push_back(c.column + ": non-finite error metric (RMS " + std::to_string(m.rms) + ")");
    }
  }
  return out;
}

ResidualLayout residual_layout(const Measurement& measured, const CompareResult& baseline) {
  ResidualLayout layout;
  for (std::size_t ci = 0; ci < baseline.channels.size(); ++ci) {
    const auto& c = baseline.channels[ci];
    layout.columns.push_back(c.column);
    // Angles: the measured series on the baseline's branch, fixed for every later run.
    layout.aligned.push_back(is_angle_column(c.column) ? c.measured : std::vector<double>{});
    double sigma = c.metrics.rms;
    if (const auto s = measured.noise_sigma(c.column)) {
      sigma = *s;
    } else {
      layout.noise_known = false;
    }
    if (!(sigma > 0.0)) continue;
    for (std::size_t i = 0; i < c.error.size(); ++i) {
      if (std::isfinite(c.error[i])) layout.entries.push_back({ci, i, sigma});
    }
  }
  return layout;
}

bool weighted_residual(const ResidualLayout& layout, const Measurement& measured, const ModelRun& run,
                       Eigen::VectorXd& r) {
  r.resize(static_cast<Eigen::Index>(layout.entries.size()));
  std::vector<std::vector<double>> model(layout.columns.size());
  std::vector<const Channel*> meas(layout.columns.size(), nullptr);
  std::vector<const std::vector<double>*> values(layout.columns.size(), nullptr);
  for (std::size_t c = 0; c < layout.columns.size(); ++c) {
    model[c] = model_at(run, layout.columns[c], measured.time_s);
    meas[c] = measured.find(layout.columns[c]);
    if (meas[c] == nullptr) return false;
    values[c] = &meas[c]->values;
    if (c < layout.aligned.size() && !layout.aligned[c].empty()) values[c] = &layout.aligned[c];
  }
  for (std::size_t e = 0; e < layout.entries.size(); ++e) {
    const auto& en = layout.entries[e];
    if (model[en.channel].empty()) return false;
    const double ym = model[en.channel][en.sample];
    if (!std::isfinite(ym)) return false;
    r(static_cast<Eigen::Index>(e)) = (ym - (*values[en.channel])[en.sample]) / en.sigma;
  }
  return true;
}

std::vector<Phase> layout_phases(const ResidualLayout& layout, const CompareResult& baseline) {
  std::vector<Phase> out;
  out.reserve(layout.entries.size());
  for (const auto& e : layout.entries) out.push_back(baseline.phases[e.sample]);
  return out;
}

}  // namespace deckhand::workbench
