#include "deckhand/sim_core/batch/batch_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "deckhand/config/plausible.hpp"

#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/sim_core/batch/batch_channels.hpp"
#include "deckhand/sim_core/effects/effect_registry.hpp"
#include "deckhand/sim_core/batch/frame_session.hpp"
#include "deckhand/tire_model/vehicle_tires.hpp"
#include "deckhand/sim_core/io/vehicle_file.hpp"
#include "deckhand/tire_io/tire_loader.hpp"
#include "deckhand/tire_model/wheel_models.hpp"

namespace deckhand::sim_core {
namespace {

// A flip counts once cos(castor) has gone from above +h to below -h (or back).
constexpr double kCastorFlipHysteresis = 0.2;

// Largest output table a run may ask for: 32 doubles a row, about 1.3 GB.
constexpr double kMaxOutputRows = 5e6;

// Duration and output rate (scenario or options) plausible, and their table affordable.
void check_run_size(double duration_s, double rate_hz) {
  if (const auto bad = config::check(config::Quantity::kDuration_s, duration_s)) {
    throw std::invalid_argument("run duration_s: " + config::describe(*bad));
  }
  if (const auto bad = config::check(config::Quantity::kRate_Hz, rate_hz)) {
    throw std::invalid_argument("run output_rate_hz: " + config::describe(*bad));
  }
  if (duration_s * rate_hz > kMaxOutputRows) {
    std::ostringstream os;
    os << "run duration_s x output_rate_hz = " << duration_s << " s x " << rate_hz << " Hz = " << duration_s * rate_hz
       << " output rows, more than " << kMaxOutputRows << " (about 1.3 GB): lower the output rate or split the run";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

std::vector<std::string> output_channel_names(DriveMode drive) {
  return measurement::run_columns(catalogue_drive(drive));
}

void fill_output_row(double t_s, const double* x, const ModelOutputs& o, DriveMode drive, std::vector<double>& row) {
  const measurement::Drive d = catalogue_drive(drive);
  row.clear();
  row.push_back(t_s);
  for (std::size_t i = 0; i < measurement::kChannelCount; ++i) {
    if (measurement::run_writes(measurement::kChannels[i], d)) row.push_back(channel_value(i, x, o));
  }
}

int count_castor_flips(const std::vector<double>& castor_deg) {
  int flips = 0;
  int side = 0;  // +1 trailing aft, -1 trailing forward
  for (double c : castor_deg) {
    const double k = std::cos(c * kRadPerDeg);
    const int s = k > kCastorFlipHysteresis ? 1 : (k < -kCastorFlipHysteresis ? -1 : 0);
    if (s != 0) {
      if (side != 0 && s != side) ++flips;
      side = s;
    }
  }
  return flips;
}

PreparedRun prepare_run(const Scenario& sc, const RunOptions& opt, const VehicleParams& vehicle,
                        const tire_model::TireData& main_tire, const tire_model::TireData& tail_tire) {
  PreparedRun p;
  p.vehicle = vehicle;
  p.config.main_tire = main_tire;
  p.config.tail_tire = tail_tire;
  p.effects = std::make_unique<EffectSet>(vehicle, p.config);  // tire-data effect parameters from the tires
  p.effects->apply_switches(sc.effects);
  for (const auto& [e, params] : sc.effect_parameters) {
    for (const auto& [name, value] : params) p.effects->set_parameter(e, name, value);
  }
  const std::vector<std::string> outputs = output_channel_names(sc.inputs.drive);
  for (const auto& [e, ch] : sc.effect_channels) {
    if (std::find(outputs.begin(), outputs.end(), ch) == outputs.end()) {
      std::string known;
      for (std::size_t i = 1; i < outputs.size(); ++i) known += (i > 1 ? ", " : "") + outputs[i];
      throw std::invalid_argument("effect_channels: " + e + " acts on '" + ch +
                                  "', which is not an output channel of this run (known: " + known + ")");
    }
    p.effects->set_channel(e, ch);
  }
  p.effects->apply_switches(opt.effects);
  for (const auto& [e, name, value] : opt.effect_parameters) p.effects->set_parameter(e, name, value);
  p.config.transient = opt.transient.value_or(sc.transient);
  p.effects->configure(p.config);
  p.tire_main = opt.tire_model.value_or(sc.tire_main);
  p.tire_tail = opt.tire_model.value_or(sc.tire_tail);
  return p;
}

PreparedRun prepare_run(const Scenario& sc, const RunOptions& opt) {
  const VehicleParams vehicle = load_vehicle_file(sc.vehicle_file);
  return prepare_run(sc, opt, vehicle, tire_io::load_tire_data(vehicle.main_tire_file),
                     tire_io::load_tire_data(vehicle.tail_tire_file));
}

long frames_per_output(double frame_hz, double output_rate_hz) {
  const double ratio = frame_hz / output_rate_hz;
  const long n = std::lround(ratio);
  if (n < 1 || std::abs(ratio - static_cast<double>(n)) > 1e-9 * ratio) {
    throw std::invalid_argument("frame coupling: the frame rate " + std::to_string(frame_hz) +
                                " Hz is not a whole multiple of the output rate " + std::to_string(output_rate_hz) +
                                " Hz");
  }
  return n;
}

RunInfo make_run_info(const Scenario& sc, const PreparedRun& p, const RunOptions& opt) {
  RunInfo info;
  info.scenario = sc.name;
  info.notes = sc.notes;
  info.vehicle = p.vehicle.name;
  info.drive = sc.inputs.drive == DriveMode::kClaw ? "claw" : "command";
  info.heading_deg = sc.initial.heading_rad * kDegPerRad;
  info.castor_deg = sc.initial.castor_rad * kDegPerRad;
  info.claw_x_m = sc.initial.p_DK_D.x;
  info.claw_y_m = sc.initial.p_DK_D.y;
  info.deck_mu = sc.deck_mu_nominal;
  info.castor_locked = sc.castor_locked;
  info.inputs = measurement::run_input_columns(catalogue_drive(sc.inputs.drive));
  info.effects = p.effects->active();
  for (const auto& name : info.effects) {
    const Effect* e = find_effect(name);
    const EffectSettings& st = p.effects->settings(name);
    const auto params = e->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) info.effect_parameters[name][params[i].name] = st.values[i];
    if (e->acts_on_channel()) info.effect_channels[name] = st.channel;
  }
  info.tire_main = p.tire_main;
  info.tire_tail = p.tire_tail;
  info.transient = p.config.transient;
  info.coupling = opt.coupling == Coupling::kFrame ? "frame" : "monolithic";
  info.frame_hz = opt.coupling == Coupling::kFrame ? opt.frame_hz : 0.0;
  info.rtol = opt.integrator.rtol;
  info.atol = opt.integrator.atol;
  return info;
}

RunResult run_with_tires(const Scenario& sc, const PreparedRun& p, const TireSet& tires, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const HelicopterModel model(p.vehicle, p.config, tires, sc.inputs, sc.castor_locked, p.effects.get());
  const double duration = opt.duration_s.value_or(sc.duration_s);
  const double rate = opt.output_rate_hz.value_or(sc.output_rate_hz);
  check_run_size(duration, rate);
  RunResult r;
  r.table = OutputTable(output_channel_names(sc.inputs.drive));
  r.table.reserve(static_cast<std::size_t>(duration * rate) + 2);
  std::vector<double> row;
  auto record = [&](double t, const double* x, const ModelOutputs& o) {
    fill_output_row(t, x, o, sc.inputs.drive, row);
    r.table.append_row(row);
  };
  if (opt.coupling == Coupling::kFrame) {
    // The frame loop (docs/coupling.md), exactly as the sim_core process runs it in lockstep.
    FrameSessionOptions fo;
    fo.run = opt;
    FrameSession session(sc, fo, p, tires);
    tire_model::VehicleTires tire_side = session.make_tire_side();
    const long out_every = frames_per_output(opt.frame_hz, rate);
    WheelAnswers answers;
    r.integration.ok = true;
    for (;;) {
      tire_side.step(session.request(), session.dt_s(), answers);
      session.set_tire_answers(answers);
      if (session.step() % static_cast<std::uint64_t>(out_every) == 0) {
        session.output_row(row);
        r.table.append_row(row);
      }
      if (session.finished()) break;
      if (!session.advance()) {
        r.integration.ok = false;
        r.integration.diagnostic = session.diagnostic();
        break;
      }
    }
    r.integration.t_end_s = session.t_s();
    r.integration.stats = session.stats();
    r.integration.x_end = session.state();
  } else {
    r.integration = integrate(model, model.initial_state(sc.initial), duration, 1.0 / rate, opt.integrator,
                              [&](double t, const double* x) { record(t, x, model.outputs(t, x)); });
  }
  p.effects->transform_outputs(r.table);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.realtime_factor = r.integration.t_end_s / std::max(r.wall_time_s, 1e-9);
  r.castor_flips = count_castor_flips(r.table.column("castor_deg"));

  r.info = make_run_info(sc, p, opt);
  RunInfo& info = r.info;
  info.stats = r.integration.stats;
  info.wall_time_s = r.wall_time_s;
  return r;
}

TireModels build_tire_models(const PreparedRun& p) {
  // Left/right mains from the main tire's data (the other side's tire mirrored), tail as given.
  TireModels m;
  m.wheels = tire_model::make_wheel_models(p.config.main_tire, p.config.tail_tire, p.tire_main, p.tire_tail,
                                           p.config.transient);
  m.set.steady = m.wheels.steady_models();
  m.set.transient = m.wheels.transient_models();
  return m;
}

tire_model::VehicleTires make_tire_side(const PreparedRun& p, const TireSet& tires, bool with_sensitivity) {
  return tire_model::VehicleTires({make_wheel_tire(tires, p.config, kLeft), make_wheel_tire(tires, p.config, kRight),
                                   make_wheel_tire(tires, p.config, kTail)},
                                  p.config.tire, with_sensitivity);
}

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  const PreparedRun p = prepare_run(sc, opt);
  const TireModels tires = build_tire_models(p);
  return run_with_tires(sc, p, tires.set, opt);
}

}  // namespace deckhand::sim_core
