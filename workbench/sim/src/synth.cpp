#include "deckhand/workbench/synth.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "deckhand/sim_core/effects/effect_registry.hpp"
#include "deckhand/sim_core/effects/effect_set.hpp"
#include "deckhand/sim_core/effects/switch_spec.hpp"
#include "deckhand/config/plausible.hpp"
#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/sim_core/io/vehicle_file.hpp"
#include "deckhand/tire_io/tire_loader.hpp"
#include "deckhand/workbench/sim_runner.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::workbench {

namespace fs = std::filesystem;

namespace {

using numeric::kPi;
using numeric::kDegPerRad;
constexpr double kMaxJitter = 0.9;     // keeps sample times strictly increasing
constexpr double kSameTime_s = 1e-9;   // output and input samples closer than this are one row

// Standard normal deviates by Box-Muller on mt19937_64 (the same on every platform,
// unlike std::normal_distribution).
class Gaussian {
 public:
  explicit Gaussian(unsigned long long seed) : gen_(seed) {}
  double uniform() { return (static_cast<double>(gen_() >> 11) + 0.5) * 0x1.0p-53; }  // (0, 1)
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniform(), u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 gen_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

double wrap180(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a <= 0.0) a += 360.0;
  return a - 180.0;
}

std::vector<double> unwrap_deg(std::vector<double> v) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double d = v[i] - v[i - 1];
    v[i] = v[i - 1] + wrap180(d);
  }
  return v;
}

// Linear interpolation of (t, y) at tq (t uniform and increasing; tq within range).
double interp(const std::vector<double>& t, const std::vector<double>& y, double tq) {
  auto it = std::upper_bound(t.begin(), t.end(), tq);
  if (it == t.begin()) return y.front();
  if (it == t.end()) return y.back();
  const std::size_t j = static_cast<std::size_t>(it - t.begin());
  const double w = (tq - t[j - 1]) / (t[j] - t[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

bool signal_varies(const sim_core::Signal& s) { return !s.series.empty() || !s.sinusoids.empty(); }

std::string yaml_number(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' ? std::string("\\\"") : std::string(1, c));
  return q + "\"";
}

// Largest file synth writes (rows of the CSV).
constexpr double kMaxRows = 1e7;

// Every option synth takes, before any work: refuse rather than clamp or ignore.
void check_config(const SynthConfig& c) {
  using config::Quantity;
  const auto require = [](Quantity q, double v, const std::string& what) {
    if (const auto bad = config::check(q, v)) throw std::invalid_argument("synth: " + what + ": " + config::describe(*bad));
  };
  if (const auto bad = sim_core::switch_spec_problem(c.effects)) throw std::invalid_argument("synth: effects: " + *bad);
  if (c.duration_s) require(Quantity::kDuration_s, *c.duration_s, "duration");
  require(Quantity::kRate_Hz, c.sample_rate_hz, "sample rate");
  require(Quantity::kRate_Hz, c.truth_output_rate_hz, "truth output rate");
  if (c.input_rate_hz != 0.0) require(Quantity::kRate_Hz, c.input_rate_hz, "input rate (0 = at the output samples)");
  if (!(c.jitter >= 0.0 && c.jitter <= kMaxJitter)) {
    throw std::invalid_argument("synth: jitter " + yaml_number(c.jitter) + " outside [0, " + yaml_number(kMaxJitter) +
                                "] (sample k at (k +- jitter/2) dt)");
  }
  if (c.truth_deck_mu) require(Quantity::kFriction, *c.truth_deck_mu, "truth deck mu");
  if (c.truth_deck_mu && !(*c.truth_deck_mu > 0.0)) throw std::invalid_argument("synth: truth deck mu must be positive");
  for (const auto& [a, b] : c.gaps) {
    require(Quantity::kTime_s, a, "gap start");
    require(Quantity::kTime_s, b, "gap end");
    if (!(a < b)) throw std::invalid_argument("synth: gap " + yaml_number(a) + ":" + yaml_number(b) + " must start before it ends");
    if (a <= 0.0 && b > 0.0) {
      throw std::invalid_argument("synth: gap " + yaml_number(a) + ":" + yaml_number(b) +
                                  " covers t = 0: a record starts at 0, where the sidecar's initial state holds");
    }
  }
  const auto channel_of = [](const std::string& column) -> const ChannelInfo* {
    return find_channel(measurement::split_column(column).channel);
  };
  using measurement::Dimension;
  for (const auto& [col, sigma] : c.noise) {
    const ChannelInfo* info = channel_of(col);
    if (info == nullptr) throw std::invalid_argument("synth: noise: unknown channel column '" + col + "'");
    if (sigma == 0.0 && !c.noise_in_sidecar) continue;  // noise-free and not stated: fine
    const Dimension d = measurement::dimension(*info);
    const Quantity q = d == Dimension::kForce    ? Quantity::kNoiseForce_N
                       : d == Dimension::kAngle  ? Quantity::kNoiseAngle_deg
                       : d == Dimension::kLength ? Quantity::kNoiseLength_m
                       : d == Dimension::kTorque ? Quantity::kNoiseTorque_Nm
                                                 : Quantity::kNoiseSpeed_mps;
    require(q, sigma, "noise of " + col + (sigma == 0.0 ? " (0 only with the noise kept out of the sidecar)" : ""));
  }
  for (const auto& [col, sigma] : c.input_noise) {
    const ChannelInfo* info = channel_of(col);
    if (info == nullptr || info->role == measurement::Role::kOutput) {
      throw std::invalid_argument("synth: input noise: '" + col + "' is not an input column");
    }
    const Dimension d = measurement::dimension(*info);
    const Quantity q = d == Dimension::kAngle    ? Quantity::kNoiseAngle_deg
                       : d == Dimension::kLength ? Quantity::kNoiseLength_m
                       : d == Dimension::kTorque ? Quantity::kNoiseTorque_Nm
                                                 : Quantity::kNoiseSpeed_mps;
    require(q, sigma, "input noise of " + col);
  }
  require(Quantity::kDeckAngle_deg, c.deck_heel_deg, "deck heel");
  for (const auto& [col, b] : c.bias) {
    const ChannelInfo* info = channel_of(col);
    if (info == nullptr) throw std::invalid_argument("synth: bias: unknown channel column '" + col + "'");
    const Dimension d = measurement::dimension(*info);
    const Quantity q = d == Dimension::kForce    ? Quantity::kForce_N
                       : d == Dimension::kAngle  ? Quantity::kAngle_deg
                       : d == Dimension::kLength ? Quantity::kDeflection_m
                       : d == Dimension::kTorque ? Quantity::kTorque_Nm
                                                 : Quantity::kSpeed_mps;
    require(q, b, "bias of " + col);
  }
}

}  // namespace

double default_noise_sigma(const std::string& column) {
  const auto us = column.rfind('_');
  const ChannelInfo* info = find_channel(us == std::string::npos ? column : column.substr(0, us));
  if (info == nullptr) throw std::invalid_argument("synth: unknown channel column '" + column + "'");
  if (info->name.substr(0, 4) == "defl") return kDefaultDeflectionNoise_m;
  if (info->name.substr(0, 2) == "fz") return kDefaultLoadNoise_N;
  switch (measurement::dimension(*info)) {
    case measurement::Dimension::kForce: return kDefaultForceNoise_N;
    case measurement::Dimension::kAngle: return kDefaultAngleNoise_deg;
    case measurement::Dimension::kLength: return kDefaultPositionNoise_m;
    default: throw std::invalid_argument("synth: no default noise for '" + column + "'");
  }
}

SynthResult synthesize(const SynthConfig& cfg) {
  check_config(cfg);
  sim_core::Scenario sc = sim_core::load_scenario_file(cfg.scenario);
  if (cfg.duration_s) {
    if (*cfg.duration_s > sc.duration_s) {
      throw std::invalid_argument("synth: duration " + yaml_number(*cfg.duration_s) + " s is longer than the scenario's " +
                                  yaml_number(sc.duration_s) + " s (it can only shorten it)");
    }
    sc.duration_s = *cfg.duration_s;
  }
  const double max_rate = std::max(cfg.sample_rate_hz, cfg.input_rate_hz);
  if (sc.duration_s * max_rate > kMaxRows) {
    throw std::invalid_argument("synth: " + yaml_number(sc.duration_s) + " s at " + yaml_number(max_rate) + " Hz is " +
                                yaml_number(sc.duration_s * max_rate) + " rows, more than " + yaml_number(kMaxRows) +
                                ": lower the rate or the duration");
  }
  const sim_core::Scenario& stated = sc;  // what the sidecar claims

  // Output sample times (uneven with jitter), then the input logger's uniform grid.
  const double jitter = cfg.jitter;
  const double dt = 1.0 / cfg.sample_rate_hz;
  const double t_end = sc.duration_s;
  Gaussian rng(cfg.seed);
  auto in_gap = [&](double tk) {
    for (const auto& [a, b] : cfg.gaps) {
      if (tk >= a && tk < b) return true;
    }
    return false;
  };
  std::vector<double> t_out;
  for (long k = 0;; ++k) {
    // Jitter moves each sample about its nominal time k dt, so the times stay increasing
    // (|jitter| < 1/2 of an interval each side) and the error does not accumulate.
    double tk = (static_cast<double>(k) + 0.5 * jitter * (2.0 * rng.uniform() - 1.0)) * dt;
    // Without an input grid the first output sample starts the record, at t = 0 (where the
    // sidecar's initial state holds; the reader refuses a later start).
    if (k == 0 && !(cfg.input_rate_hz > 0.0)) tk = 0.0;
    if (tk > t_end + 1e-12) break;
    if (tk >= 0.0 && !in_gap(tk)) t_out.push_back(tk);
  }
  std::vector<double> t = t_out;
  if (cfg.input_rate_hz > 0.0) {
    for (long k = 0;; ++k) {
      const double tk = static_cast<double>(k) / cfg.input_rate_hz;
      if (tk > t_end + 1e-12) break;
      if (!in_gap(tk)) t.push_back(tk);
    }
  }
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end(), [](double a, double b) { return std::abs(a - b) < kSameTime_s; }), t.end());
  if (t_out.size() < 2) throw std::invalid_argument("synth: fewer than two samples (rate, duration, gaps)");

  Measurement m;
  m.time_s = t;
  Sidecar& side = m.sidecar;
  side.vehicle = sc.vehicle == "seahawk_dltv" ? sc.vehicle : fs::absolute(sc.vehicle_file).string();
  side.drive = sc.inputs.drive == sim_core::DriveMode::kClaw ? Drive::Claw : Drive::Command;
  side.initial = {sc.initial.heading_rad * kDegPerRad, sc.initial.castor_rad * kDegPerRad, sc.initial.p_DK_D.x,
                  sc.initial.p_DK_D.y};
  side.castor_locked = sc.castor_locked;

  // Inputs from the schedule (noise-free). The stated deck mu is the scenario's.
  auto add_channel = [&](const std::string& column, std::vector<double> values, bool input) {
    const std::string ch = measurement::split_column(column).channel;
    const ChannelInfo* info = find_channel(ch);
    if (info == nullptr) throw std::invalid_argument("synth: unknown channel column '" + column + "'");
    m.channels.push_back({column, ch, std::string(info->unit), std::move(values)});
    if (input) side.inputs.push_back(column);
  };
  auto input_column = [&](const std::string& column, auto get) {
    std::vector<double> v(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) v[i] = get(stated.inputs.evaluate(t[i]));
    add_channel(column, std::move(v), true);
  };
  using In = sim_core::InputSample;
  if (sc.inputs.drive == sim_core::DriveMode::kClaw) {
    input_column("claw_x_m", [](const In& s) { return s.p_DK_D.x; });
    input_column("claw_y_m", [](const In& s) { return s.p_DK_D.y; });
  } else {
    input_column("rsd_cmd_vx_mps", [](const In& s) { return s.rsd_cmd_D.x; });
    input_column("rsd_cmd_vy_mps", [](const In& s) { return s.rsd_cmd_D.y; });
  }
  const double heel = cfg.deck_heel_deg;
  input_column("deck_roll_deg", [heel](const In& s) { return s.deck_roll_rad * kDegPerRad + heel; });
  input_column("deck_pitch_deg", [](const In& s) { return s.deck_pitch_rad * kDegPerRad; });
  if (signal_varies(stated.inputs.mu)) {
    input_column("deck_mu", [](const In& s) { return s.mu; });
  } else {
    side.deck_mu = stated.deck_mu_nominal;
  }
  if (signal_varies(stated.inputs.brake_left_Nm) || signal_varies(stated.inputs.brake_right_Nm) ||
      stated.inputs.brake_left_Nm.constant != 0.0 || stated.inputs.brake_right_Nm.constant != 0.0) {
    input_column("brake_left_Nm", [](const In& s) { return s.brake_left_Nm; });
    input_column("brake_right_Nm", [](const In& s) { return s.brake_right_Nm; });
  }

  // The truth: the same runner as the workbench's model, driven by the same sampled
  // inputs (so that the two differ only by what is hidden), with the scenario's own and
  // the hidden switches, the truth tire and the real deck friction.
  SimRunnerOptions ro;
  ro.tire_model = cfg.truth_tire.value_or(sc.tire_main);
  ro.transient = sc.transient;
  ro.output_rate_hz = cfg.truth_output_rate_hz;
  ro.cache_entries = 0;
  ModelSetup ts;
  ts.effects = sc.effects;
  if (!cfg.effects.empty()) ts.effects += (ts.effects.empty() ? "" : ",") + cfg.effects;
  for (const auto& [e, params] : sc.effect_parameters) {
    for (const auto& [n, v] : params) ts.effect_parameters.emplace_back(e, n, v);
  }
  ts.effect_parameters.insert(ts.effect_parameters.end(), cfg.effect_parameters.begin(), cfg.effect_parameters.end());
  for (const auto& [e, ch] : sc.effect_channels) ts.effect_channels.emplace_back(e, ch);
  ts.effect_channels.insert(ts.effect_channels.end(), cfg.effect_channels.begin(), cfg.effect_channels.end());
  ts.deck_mu = cfg.truth_deck_mu;
  const SimRunner truth_runner(ro);
  const ModelRun truth = truth_runner.run(m, ts);
  const auto& tt = truth.time_s;
  // Parameter values of the truth effects (defaults where not given), for the answer key.
  const sim_core::VehicleParams truth_vehicle = sim_core::load_vehicle_file(sc.vehicle_file);
  sim_core::ModelConfig truth_tires;  // the tire files hold the tire-data effect parameters
  truth_tires.main_tire = tire_io::load_tire_data(truth_vehicle.main_tire_file);
  truth_tires.tail_tire = tire_io::load_tire_data(truth_vehicle.tail_tire_file);
  sim_core::EffectSet truth_set(truth_vehicle, truth_tires);
  truth_set.apply_switches(ts.effects);
  for (const auto& [e, n, v] : ts.effect_parameters) truth_set.set_parameter(e, n, v);
  for (const auto& [e, ch] : ts.effect_channels) truth_set.set_channel(e, ch);

  // Outputs: truth + bias + noise.
  for (const auto& col : cfg.outputs) {
    const auto it = truth.channels.find(col);
    if (it == truth.channels.end()) throw std::invalid_argument("synth: the model has no output column '" + col + "'");
    // Circular channels (catalogue) are interpolated unwrapped; a channel the catalogue logs
    // wrapped (castor) is wrapped again, the others only with wrap_heading.
    const measurement::Channel* info = measurement::find_column(col);
    const bool angle = info != nullptr && measurement::is_circular(*info);
    const bool wrap = angle && (info->angle == measurement::Angle::kWrapped || cfg.wrap_heading);
    const std::vector<double> y = angle ? unwrap_deg(it->second) : it->second;
    const double sigma = cfg.noise.count(col) ? cfg.noise.at(col) : default_noise_sigma(col);
    const double b = cfg.bias.count(col) ? cfg.bias.at(col) : 0.0;
    std::vector<double> v(t.size(), std::numeric_limits<double>::quiet_NaN());
    std::size_t j = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      while (j < t_out.size() && t_out[j] < t[i] - kSameTime_s) ++j;
      if (j == t_out.size() || std::abs(t_out[j] - t[i]) > kSameTime_s) continue;  // an input-only row
      v[i] = interp(tt, y, t[i]) + b + sigma * rng();
      if (wrap) v[i] = wrap180(v[i]);
    }
    add_channel(col, std::move(v), false);
    if (cfg.noise_in_sidecar) side.noise[col] = sigma;
  }
  // Noise on the logged inputs (after the truth run, which had the clean ones).
  for (const auto& [col, sigma] : cfg.input_noise) {
    Channel* c = m.find(col);
    if (c == nullptr || !m.is_input(col)) {
      throw std::invalid_argument("synth: input noise on '" + col + "', which this scenario does not log as an input");
    }
    for (double& v : c->values) {
      if (std::isfinite(v)) v += sigma * rng();
    }
    if (cfg.noise_in_sidecar) side.noise[col] = sigma;
  }
  side.notes = "synthetic measurement (deckhand synth) from scenario " + sc.name + ", seed " +
               std::to_string(cfg.seed) + "; the answer key is kept in a separate file";

  // Answer key.
  std::ostringstream key;
  key << "# deckhand synth answer key: what the truth had that the sidecar does not say\n";
  key << "scenario: " << quoted(cfg.scenario) << "\n";
  key << "seed: " << cfg.seed << "\n";
  key << "truth_effects: " << quoted(cfg.effects) << "\n";
  key << "truth_active_effects: [";
  for (std::size_t i = 0; i < truth.effects.size(); ++i) key << (i ? ", " : "") << truth.effects[i];
  key << "]\n";
  key << "hidden_effects:\n";
  bool any = false;
  {
    // Effects switched on relative to the default.
    std::stringstream ss(cfg.effects);
    std::string tok;
    while (std::getline(ss, tok, ',')) {
      if (tok.empty()) continue;
      if (tok[0] == '-') continue;
      if (tok[0] == '+') tok.erase(0, 1);
      any = true;
      key << "  - name: " << tok << "\n    parameters: {";
      bool first = true;
      const sim_core::Effect* eff = sim_core::find_effect(tok);
      if (eff == nullptr) throw std::invalid_argument("synth: unknown effect '" + tok + "'");
      const auto specs = eff->parameters();
      const auto& values = truth_set.settings(tok).values;
      for (std::size_t j = 0; j < specs.size() && j < values.size(); ++j) {
        key << (first ? "" : ", ") << specs[j].name << ": " << yaml_number(values[j]);
        first = false;
      }
      key << "}\n";
      if (eff->acts_on_channel()) key << "    channel: " << truth_set.settings(tok).channel << "\n";
    }
  }
  for (const auto& [col, b] : cfg.bias) {
    any = true;
    key << "  - name: sensor_bias\n    parameters: {bias: " << yaml_number(b) << "}\n    channel: " << col << "\n";
  }
  if (!any) key << "  []\n";
  key << "truth_tire: " << (cfg.truth_tire ? *cfg.truth_tire : sc.tire_main) << "\n";
  key << "deck_mu: {stated: " << yaml_number(stated.deck_mu_nominal)
      << ", truth: " << yaml_number(cfg.truth_deck_mu.value_or(stated.deck_mu_nominal)) << "}\n";
  key << "sample_rate_hz: " << yaml_number(cfg.sample_rate_hz) << "\ninput_rate_hz: " << yaml_number(cfg.input_rate_hz) << "\njitter: " << yaml_number(jitter) << "\n";
  key << "gaps: [";
  for (std::size_t i = 0; i < cfg.gaps.size(); ++i) {
    key << (i ? ", " : "") << "[" << yaml_number(cfg.gaps[i].first) << ", " << yaml_number(cfg.gaps[i].second) << "]";
  }
  key << "]\ndeck_heel_deg: " << yaml_number(cfg.deck_heel_deg) << "\ninput_noise: {";
  {
    bool first_in = true;
    for (const auto& [col, sigma] : cfg.input_noise) {
      key << (first_in ? "" : ", ") << col << ": " << yaml_number(sigma);
      first_in = false;
    }
  }
  key << "}\nnoise: {";
  bool first = true;
  for (const auto& col : cfg.outputs) {
    key << (first ? "" : ", ") << col << ": "
        << yaml_number(cfg.noise.count(col) ? cfg.noise.at(col) : default_noise_sigma(col));
    first = false;
  }
  key << "}\n";
  return {std::move(m), key.str()};
}

void write_synth(const SynthResult& r, const std::string& csv_path, const std::string& answer_key_path) {
  for (const std::string& p : {csv_path, answer_key_path}) {
    const fs::path parent = fs::path(p).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
  }
  Measurement m = r.measurement;
  m.csv_path = csv_path;
  write_measurement(m, csv_path, {"synthetic measurement written by deckhand synth"});
  // What synth writes, compare must read: check it (a failure here is a synth bug).
  try {
    ReadOptions ro;
    ro.known_vehicles.clear();
    read_measurement(csv_path, ro);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("synth: the written measurement does not read back (a synth defect): ") + e.what());
  }
  std::ofstream key(answer_key_path);
  key << r.answer_key_yaml;
  if (!key) throw std::runtime_error("synth: cannot write the answer key " + answer_key_path);
}

}  // namespace deckhand::workbench
