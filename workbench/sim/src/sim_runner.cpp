#include "deckhand/workbench/sim_runner.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "deckhand/sim_core/batch/batch_run.hpp"
#include "deckhand/sim_core/effects/effect_registry.hpp"
#include "deckhand/sim_core/effects/effect_set.hpp"
#include "deckhand/sim_core/io/vehicle_file.hpp"
#include "deckhand/tire_io/tire_loader.hpp"
#include "deckhand/workbench/angles.hpp"
#include "deckhand/workbench/input_smoother.hpp"
#include "deckhand/workbench/polyline.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::workbench {

namespace fs = std::filesystem;

struct SimRunner::Vehicle {
  sim_core::VehicleParams params;
  tire_model::TireData main_tire;
  tire_model::TireData tail_tire;
};

namespace {

using numeric::kRadPerDeg;

struct Switch {
  std::string effect;
  bool on;
};

// "+a,-b,c" -> [(a, on), (b, off), (c, on)].
std::vector<Switch> parse_switches(const std::string& spec) {
  std::vector<Switch> out;
  std::stringstream ss(spec);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    tok.erase(0, tok.find_first_not_of(" \t"));
    tok.erase(tok.find_last_not_of(" \t") + 1);
    if (tok.empty()) continue;
    bool on = true;
    if (tok[0] == '+' || tok[0] == '-') {
      on = tok[0] == '+';
      tok.erase(0, 1);
    }
    out.push_back({tok, on});
  }
  return out;
}

bool is_measurement_effect(const std::string& name) {
  const sim_core::Effect* e = sim_core::find_effect(name);
  return e != nullptr && e->acts_on_channel();
}

std::string join_switches(const std::vector<Switch>& sw) {
  std::string s;
  for (const auto& w : sw) s += (s.empty() ? "" : ",") + std::string(w.on ? "+" : "-") + w.effect;
  return s;
}

// The finite samples of a column (NaN cells skipped).
void finite_samples(const Measurement& m, const Channel& c, std::vector<double>& t, std::vector<double>& v) {
  for (std::size_t i = 0; i < m.time_s.size(); ++i) {
    if (std::isfinite(c.values[i])) {
      t.push_back(m.time_s[i]);
      v.push_back(c.values[i]);
    }
  }
}

// Cheap fingerprint of a measurement's inputs (cache key; guards against reuse of an address).
std::string fingerprint(const Measurement& m) {
  double s = 0.0;
  for (double t : m.time_s) s += t;
  for (const auto& c : m.channels) {
    if (!m.is_input(c.column)) continue;
    for (double v : c.values) {
      if (std::isfinite(v)) s += v;
    }
  }
  std::ostringstream os;
  os.precision(17);
  os << &m << '|' << m.csv_path << '|' << m.time_s.size() << '|' << s;
  return os.str();
}

// CPU time of the calling thread, s.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string setup_key(const ModelSetup& s) {
  std::ostringstream os;
  os.precision(17);
  os << s.effects << '|';
  for (const auto& [e, p, v] : s.effect_parameters) os << e << '.' << p << '=' << v << ';';
  os << '|' << (s.deck_mu ? *s.deck_mu : -1.0);
  return os.str();
}

}  // namespace

ModelSetup physical_part(const ModelSetup& setup) {
  ModelSetup p;
  std::vector<Switch> keep;
  for (const auto& w : parse_switches(setup.effects)) {
    if (!is_measurement_effect(w.effect)) keep.push_back(w);
  }
  p.effects = join_switches(keep);
  for (const auto& ep : setup.effect_parameters) {
    if (!is_measurement_effect(std::get<0>(ep))) p.effect_parameters.push_back(ep);
  }
  p.deck_mu = setup.deck_mu;
  return p;
}

std::string measurement_switches(const ModelSetup& setup) {
  std::vector<Switch> keep;
  for (const auto& w : parse_switches(setup.effects)) {
    if (is_measurement_effect(w.effect)) keep.push_back(w);
  }
  return join_switches(keep);
}

struct SimRunner::Smoothed {
  std::vector<double> time_s;
  SmoothedInput result;
  InputSmoothing info;
};

// A sampled input column as a time series (NaN cells skipped), smoothed if it is linear
// and has a declared noise; empty if absent.
sim_core::TimeSeries SimRunner::input_series(const Measurement& m, const std::string& column,
                                             sim_core::TimeSeries::Interpolation interp) const {
  const Channel* c = m.find(column);
  if (c == nullptr) return {};
  const auto sigma = m.noise_sigma(column);
  if (!(options_.smooth_noisy_inputs && sigma && interp == sim_core::TimeSeries::Interpolation::kLinear)) {
    std::vector<double> t, v;
    finite_samples(m, *c, t, v);
    if (t.empty()) return {};
    return sim_core::TimeSeries(std::move(t), std::move(v), interp);
  }
  const std::string key = fingerprint(m) + '#' + column;
  std::shared_ptr<const Smoothed> sm;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = smoothed_.find(key); it != smoothed_.end()) sm = it->second;
  }
  if (!sm) {
    auto s = std::make_shared<Smoothed>();
    std::vector<double> v;
    finite_samples(m, *c, s->time_s, v);
    if (s->time_s.empty()) return {};
    if (s->time_s.size() < 3) {
      s->result.values = v;
    } else {
      s->result = smooth_input(s->time_s, v, *sigma);
    }
    if (!options_.smooth_input_spline) {
      // Knots of the smoothed path within a small fraction of the noise: straight legs
      // collapse to their ends (a restart at each remaining knot).
      const Polyline knots = simplify_polyline(s->time_s, s->result.values, options_.input_knot_tolerance * *sigma);
      s->time_s = knots.time_s;
      s->result.values = knots.values;
    }
    s->info = {column, *sigma, s->result.jerk_psd, s->result.residual_rms};
    std::lock_guard<std::mutex> lock(mutex_);
    sm = smoothed_.emplace(key, std::move(s)).first->second;
  }
  const auto smooth_interp = options_.smooth_input_spline && sm->time_s.size() >= 3
                                 ? sim_core::TimeSeries::Interpolation::kCubic
                                 : interp;
  return sim_core::TimeSeries(sm->time_s, sm->result.values, smooth_interp);
}

std::vector<InputSmoothing> SimRunner::input_smoothing(const Measurement& m) const {
  std::vector<InputSmoothing> out;
  for (const auto& col : m.sidecar.inputs) {
    if (col.rfind("rsd_cmd", 0) == 0) continue;  // held commands are not smoothed
    if (!options_.smooth_noisy_inputs || !m.noise_sigma(col)) continue;
    (void)input_series(m, col, sim_core::TimeSeries::Interpolation::kLinear);
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = smoothed_.find(fingerprint(m) + '#' + col); it != smoothed_.end()) out.push_back(it->second->info);
  }
  return out;
}

SimRunner::SimRunner(SimRunnerOptions options) : options_(std::move(options)) {}
SimRunner::~SimRunner() = default;

std::size_t SimRunner::simulations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_.simulations;
}

RunStatistics SimRunner::statistics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

const SimRunner::Vehicle& SimRunner::vehicle_for(const Measurement& m) const {
  const std::string base = m.csv_path.empty() ? std::string(".") : fs::path(m.csv_path).parent_path().string();
  const std::string name = m.sidecar.vehicle.empty() ? std::string("seahawk_dltv") : m.sidecar.vehicle;
  const std::string path = sim_core::resolve_vehicle_path(name, base.empty() ? "." : base);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = vehicles_.find(path);
  if (it == vehicles_.end()) {
    auto v = std::make_shared<Vehicle>();
    v->params = sim_core::load_vehicle_file(path);
    v->main_tire = tire_io::load_tire_data(v->params.main_tire_file);
    v->tail_tire = tire_io::load_tire_data(v->params.tail_tire_file);
    it = vehicles_.emplace(path, std::move(v)).first;
  }
  return *it->second;
}

sim_core::Scenario SimRunner::scenario_for(const Measurement& m, const std::optional<double>& deck_mu) const {
  using Interp = sim_core::TimeSeries::Interpolation;
  if (m.time_s.empty()) throw std::invalid_argument("SimRunner: measurement " + m.csv_path + " has no samples");
  sim_core::Scenario sc;
  sc.name = m.csv_path.empty() ? std::string("measurement") : fs::path(m.csv_path).stem().string();
  sc.source = m.csv_path;
  sc.vehicle = m.sidecar.vehicle;
  sc.output_rate_hz = options_.output_rate_hz;
  sc.duration_s = m.time_s.back() + 1.0 / options_.output_rate_hz;
  sc.initial.heading_rad = m.sidecar.initial.heading_deg * kRadPerDeg;
  sc.initial.castor_rad = m.sidecar.initial.castor_deg * kRadPerDeg;
  sc.initial.p_DK_D = {m.sidecar.initial.claw_x_m, m.sidecar.initial.claw_y_m};
  sc.castor_locked = m.sidecar.castor_locked;
  sc.transient = options_.transient;
  sc.tire_main = options_.tire_model.value_or("mf");
  sc.tire_tail = sc.tire_main;

  sim_core::InputSchedule& in = sc.inputs;
  if (m.sidecar.drive == Drive::Claw) {
    in.drive = sim_core::DriveMode::kClaw;
    in.claw_x_m = input_series(m, "claw_x_m", Interp::kLinear);
    in.claw_y_m = input_series(m, "claw_y_m", Interp::kLinear);
    if (in.claw_x_m.empty() || in.claw_y_m.empty()) {
      throw std::invalid_argument("SimRunner: claw-driven measurement " + m.csv_path +
                                  " needs claw_x_m and claw_y_m columns");
    }
  } else {
    in.drive = sim_core::DriveMode::kCommand;
    in.cmd_vx_mps = input_series(m, "rsd_cmd_vx_mps", Interp::kHold);
    in.cmd_vy_mps = input_series(m, "rsd_cmd_vy_mps", Interp::kHold);
    if (in.cmd_vx_mps.empty() || in.cmd_vy_mps.empty()) {
      throw std::invalid_argument("SimRunner: command-driven measurement " + m.csv_path +
                                  " needs rsd_cmd_vx_mps and rsd_cmd_vy_mps columns");
    }
  }
  in.deck_roll_deg.series = input_series(m, "deck_roll_deg", Interp::kLinear);
  in.deck_pitch_deg.series = input_series(m, "deck_pitch_deg", Interp::kLinear);
  in.brake_left_Nm.series = input_series(m, "brake_left_Nm", Interp::kLinear);
  in.brake_right_Nm.series = input_series(m, "brake_right_Nm", Interp::kLinear);
  if (deck_mu) {
    in.mu.constant = *deck_mu;
    sc.deck_mu_nominal = *deck_mu;
  } else if (auto mu = input_series(m, "deck_mu", Interp::kLinear); !mu.empty()) {
    sc.deck_mu_nominal = mu.values().front();
    in.mu.series = std::move(mu);
  } else if (m.sidecar.deck_mu) {
    in.mu.constant = *m.sidecar.deck_mu;
    sc.deck_mu_nominal = *m.sidecar.deck_mu;
  } else {
    throw std::invalid_argument("SimRunner: " + m.csv_path + " gives no deck_mu (sidecar or column)");
  }
  sc.deck_mu_text = std::to_string(sc.deck_mu_nominal);
  return sc;
}

sim_core::OutputTable SimRunner::physical_run(const Measurement& m, const ModelSetup& physical) const {
  const std::string key = fingerprint(m) + '#' + setup_key(physical);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = cache_.find(key); it != cache_.end()) {
      ++stats_.cache_hits;
      return it->second;
    }
  }
  const Vehicle& v = vehicle_for(m);
  sim_core::Scenario sc = scenario_for(m, physical.deck_mu);
  sim_core::RunOptions opt;
  opt.effects = physical.effects;
  opt.effect_parameters = physical.effect_parameters;
  opt.integrator = options_.integrator;
  const sim_core::PreparedRun p = sim_core::prepare_run(sc, opt, v.params, v.main_tire, v.tail_tire);
  const sim_core::TireModels tires = sim_core::build_tire_models(p);
  const double cpu0 = thread_cpu_s();
  sim_core::RunResult r = sim_core::run_with_tires(sc, p, tires.set, opt);
  const double cpu = thread_cpu_s() - cpu0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    RunStatistics& st = stats_;
    const sim_core::IntegratorStats& is = r.integration.stats;
    st.cpu_s += cpu;
    st.max_cpu_s = std::max(st.max_cpu_s, cpu);
    st.simulated_s += r.integration.t_end_s;
    st.steps += is.steps;
    st.rhs_evals += is.rhs_evals;
    st.jac_evals += is.jac_evals;
    st.err_test_fails += is.err_test_fails;
    st.nonlin_iters += is.nonlin_iters;
    st.nonlin_conv_fails += is.nonlin_conv_fails;
    st.reinits += is.reinits;
  }
  if (!r.integration.ok) {
    throw std::runtime_error("SimRunner: simulation of " + sc.name + " stopped at t = " +
                             std::to_string(r.integration.t_end_s) + " s: " + r.integration.diagnostic);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.simulations;
  if (options_.cache_entries > 0) {
    if (cache_.size() >= options_.cache_entries && !cache_order_.empty()) {
      cache_.erase(cache_order_.front());
      cache_order_.erase(cache_order_.begin());
    }
    if (cache_.emplace(key, r.table).second) cache_order_.push_back(key);
  }
  return std::move(r.table);
}

ModelRun SimRunner::run(const Measurement& m, const ModelSetup& setup) const {
  const ModelSetup physical = physical_part(setup);
  sim_core::OutputTable table = physical_run(m, physical);
  // Angles continuous (a wrapped castor would make a delay interpolate across the wrap).
  for (std::size_t i = 0; i < table.names().size(); ++i) {
    if (is_angle_column(table.names()[i])) table.column(i) = unwrap_deg(std::move(table.column(i)));
  }
  const Vehicle& v = vehicle_for(m);
  sim_core::EffectSet all(v.params);
  all.apply_switches(setup.effects);
  const std::string meas = measurement_switches(setup);
  if (!meas.empty()) {
    // Only the measurement effects are switched on here: the physical ones have no
    // output transform, but keep the set minimal anyway.
    sim_core::EffectSet es(v.params);
    for (const auto& name : es.active()) es.set_on(name, false);
    es.apply_switches(meas);
    for (const auto& [e, p, val] : setup.effect_parameters) {
      if (is_measurement_effect(e)) es.set_parameter(e, p, val);
    }
    for (const auto& [e, ch] : setup.effect_channels) {
      if (!is_measurement_effect(e)) continue;
      if (!table.has(ch)) {
        throw std::invalid_argument("effect channel: " + e + " acts on '" + ch +
                                    "', which is not an output column of the model (e.g. probe_fy_N, heading_deg)");
      }
      es.set_channel(e, ch);
    }
    es.transform_outputs(table);
  }
  ModelRun run;
  run.effects = all.active();
  for (std::size_t i = 0; i < table.names().size(); ++i) {
    const std::string& n = table.names()[i];
    if (n == "time_s") {
      run.time_s = table.column(i);
    } else {
      run.channels[n] = table.column(i);
    }
  }
  return run;
}

std::vector<EffectInfo> SimRunner::catalogue() const {
  std::vector<EffectInfo> out;
  for (const sim_core::Effect* e : sim_core::effect_registry()) {
    EffectInfo info;
    info.name = std::string(e->name());
    info.description = std::string(e->description());
    info.signature = std::string(e->signature());
    info.default_on = e->default_on();
    info.acts_on_channel = e->acts_on_channel();
    for (const auto& p : e->parameters()) {
      info.parameters.push_back({p.name, p.unit, p.lower, p.upper, p.default_value});
    }
    out.push_back(std::move(info));
  }
  return out;
}

std::vector<std::string> SimRunner::active_effects(const ModelSetup& setup) const {
  sim_core::VehicleParams none;
  sim_core::EffectSet es(none);
  es.apply_switches(setup.effects);
  return es.active();
}

}  // namespace deckhand::workbench
