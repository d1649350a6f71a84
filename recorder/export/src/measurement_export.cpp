#include "deckhand/record_export/measurement_export.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "deckhand/mcap/reader.hpp"
#include "deckhand/record/cdr_decode.hpp"
#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/sim_core/batch/batch_channels.hpp"
#include "deckhand/sim_core/batch/batch_run.hpp"
#include "deckhand/sim_core/io/result_writer.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/sim_core/model/planar.hpp"
#include "deckhand/sim_core/model/state_layout.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::record_export {
namespace {

using numeric::kDegPerRad;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string scenario_of(const mcap::McapReader& r, const std::string& given) {
  if (!given.empty()) return given;
  for (const auto& [id, c] : r.channels()) {
    const auto it = c.metadata.find("scenario");
    if (it != c.metadata.end() && !it->second.empty()) return it->second;
  }
  throw std::runtime_error(r.name() + ": the recording does not name its scenario (record with --scenario or launch "
                                      "--record); give --scenario");
}

template <class T>
T decode(const mcap::MessageView& m, const std::string& file) {
  T s;
  if (!record::decode_cdr(m.data, m.size, s)) {
    throw std::runtime_error(file + ": a " + m.channel->topic + " message (log time " + std::to_string(m.log_time_ns) +
                             " ns) does not decode as " + (m.schema ? m.schema->name : std::string("its type")));
  }
  return s;
}

// The recorded step in the batch run's terms: the state vector and the model outputs that the
// channel catalogue's accessors read (sim_core/batch/batch_channels.hpp), from the VehicleState,
// its TireForces (nullptr: not in the file, those values NaN) and the RSD command in force (a
// held or stopped command is a zero velocity command). What the recording does not carry is
// NaN in the state (and zero in the outputs).
void recorded_sample(const msg::VehicleState& s, const msg::TireForces* f, const msg::RsdCommand* cmd,
                     std::vector<double>& x, sim_core::ModelOutputs& o) {
  using namespace sim_core;
  x.assign(kStateSize, kNaN);
  x[kPosX] = s.x_m();
  x[kPosY] = s.y_m();
  x[kHeading] = s.heading_rad();
  x[kVelX] = s.vx_mps();
  x[kVelY] = s.vy_mps();
  x[kYawRate] = s.yaw_rate_radps();
  x[kCastor] = s.castor_rad();
  x[kCastorRate] = s.castor_rate_radps();
  const auto& wh = s.wheels();
  x[kSpinLeft] = wh[0].spin_radps();
  x[kSpinRight] = wh[1].spin_radps();
  x[kSpinTail] = wh[2].spin_radps();
  o = ModelOutputs{};
  o.p_DK_D = {s.claw_x_m(), s.claw_y_m()};
  o.f_probe_B = {s.probe_fx_N(), s.probe_fy_N()};
  o.input.deck_roll_rad = s.deck_roll_rad();
  o.input.deck_pitch_rad = s.deck_pitch_rad();
  o.input.mu = wh[0].mu();
  const bool moving = cmd != nullptr && !(cmd->hold() || cmd->emergency_stop());
  o.input.rsd_cmd_D = {moving ? cmd->carriage_vx_cmd_mps() : 0.0, moving ? cmd->carriage_vy_cmd_mps() : 0.0};
  for (std::size_t w = 0; w < o.fz_N.size(); ++w) {
    o.fz_N[w] = wh[w].fz_N();
    o.defl_y_m[w] = f == nullptr ? kNaN : f->wheels()[w].deflection_y_m();
    o.defl_x_m[w] = f == nullptr ? kNaN : f->wheels()[w].deflection_x_m();
    o.tire_W[w].fx_N = f == nullptr ? kNaN : f->wheels()[w].fx_N();
    o.tire_W[w].fy_N = f == nullptr ? kNaN : f->wheels()[w].fy_N();
    o.tire_W[w].mz_Nm = f == nullptr ? kNaN : f->wheels()[w].mz_Nm();
  }
}

}  // namespace

std::string ExportSummary::describe() const {
  std::ostringstream os;
  os << "export: " << rows << " rows, steps " << first_step << ".." << last_step << " (scenario " << scenario << ")";
  if (missing_steps) os << "; " << missing_steps << " output steps without a VehicleState (not in the file)";
  if (missing_tire_answers) os << "; " << missing_tire_answers << " rows without their TireForces (cells left empty)";
  os << "\n";
  return os.str();
}

ExportSummary export_measurement(const std::string& mcap_path, const std::string& csv_path, const ExportOptions& opt) {
  using namespace sim_core;
  const auto r = mcap::McapReader::open(mcap_path);
  ExportSummary sum;
  sum.scenario = scenario_of(r, opt.scenario_path);
  const Scenario sc = load_scenario_file(sum.scenario);

  // Tire answers and commands by step (they may arrive in either order relative to the state).
  std::map<std::uint64_t, msg::TireForces> forces;
  r.for_each_message({{"deckhand/TireForces"}, {}, {}}, [&](const mcap::MessageView& m) {
    const auto f = decode<msg::TireForces>(m, mcap_path);
    if (f.vehicle_id() == opt.vehicle_id) forces[f.stamp().step()] = f;
  });
  std::map<std::uint64_t, msg::RsdCommand> commands;
  r.for_each_message({{"deckhand/RsdCommand"}, {}, {}}, [&](const mcap::MessageView& m) {
    const auto c = decode<msg::RsdCommand>(m, mcap_path);
    if (c.vehicle_id() == opt.vehicle_id) commands[c.stamp().step()] = c;
  });
  std::map<std::uint64_t, msg::VehicleState> states;
  r.for_each_message({{"deckhand/VehicleState"}, {}, {}}, [&](const mcap::MessageView& m) {
    const auto s = decode<msg::VehicleState>(m, mcap_path);
    if (s.vehicle_id() == opt.vehicle_id) states.emplace(s.stamp().step(), s);  // first copy of a step wins
  });
  if (states.empty()) {
    throw std::runtime_error(mcap_path + ": no VehicleState of vehicle " + std::to_string(opt.vehicle_id) +
                             " in the recording");
  }
  const msg::VehicleState& first = states.begin()->second;
  const double frame_dt = first.frame_dt_s();
  if (!(frame_dt > 0.0)) throw std::runtime_error(mcap_path + ": VehicleState frame_dt_s is not positive");
  const double rate = opt.output_rate_hz.value_or(sc.output_rate_hz);
  const auto every = static_cast<std::uint64_t>(std::max(1L, std::lround(1.0 / (frame_dt * rate))));
  const bool claw = first.claw_drive();
  const DriveMode drive = claw ? DriveMode::kClaw : DriveMode::kCommand;

  // The measurement channels the batch run writes (channel catalogue), filled by the batch
  // run's own accessors on the recorded state: the export equals the core's --out on them.
  const measurement::Drive cat_drive = catalogue_drive(drive);
  OutputTable table(measurement::run_measurement_columns(cat_drive));
  std::vector<std::size_t> exported;
  for (std::size_t i = 0; i < measurement::kChannelCount; ++i) {
    const measurement::Channel& c = measurement::kChannels[i];
    if (measurement::run_writes(c, cat_drive) && c.scope == measurement::Scope::kMeasured) exported.push_back(i);
  }
  std::vector<double> row;
  std::vector<double> x;
  ModelOutputs o;
  const double t0 = first.stamp().sim_time_s();
  const std::uint64_t step0 = first.stamp().step();
  sum.first_step = step0;
  const msg::RsdCommand* cmd = nullptr;
  auto cmd_it = commands.begin();
  std::uint64_t expected = step0;
  for (const auto& [k, s] : states) {
    while (cmd_it != commands.end() && cmd_it->first <= k) cmd = &(cmd_it++)->second;
    if ((k - step0) % every != 0) continue;
    if (k > expected) sum.missing_steps += (k - expected) / every;
    expected = k + every;
    const auto f_it = forces.find(k);
    const msg::TireForces* f = f_it == forces.end() ? nullptr : &f_it->second;
    if (f == nullptr) ++sum.missing_tire_answers;
    recorded_sample(s, f, cmd, x, o);
    row.clear();
    row.push_back(s.stamp().sim_time_s() - t0);
    for (const std::size_t i : exported) row.push_back(channel_value(i, x.data(), o));
    table.append_row(row);
    sum.last_step = k;
  }
  sum.rows = table.rows();
  if (sum.missing_tire_answers > 0) {
    // write_run refuses non-finite values: rows without their answer are dropped instead.
    OutputTable kept(table.names());
    std::vector<double> rr(table.names().size());
    for (std::size_t i = 0; i < table.rows(); ++i) {
      bool finite = true;
      for (std::size_t c = 0; c < rr.size(); ++c) {
        rr[c] = table.column(c)[i];
        finite = finite && std::isfinite(rr[c]);
      }
      if (finite) kept.append_row(rr);
    }
    table = kept;
    sum.rows = table.rows();
  }

  RunOptions ro;
  ro.coupling = Coupling::kFrame;
  ro.frame_hz = 1.0 / frame_dt;
  if (!opt.tire_model.empty()) ro.tire_model = opt.tire_model;
  ro.effects = opt.effects;
  const PreparedRun prepared = prepare_run(sc, ro);
  RunInfo info = make_run_info(sc, prepared, ro);
  info.drive = claw ? "claw" : "command";
  info.inputs = measurement::run_input_columns(cat_drive);
  info.heading_deg = first.heading_rad() * kDegPerRad;
  info.castor_deg = first.castor_rad() * kDegPerRad;
  info.claw_x_m = first.claw_x_m();
  info.claw_y_m = first.claw_y_m();
  info.notes += std::string(info.notes.empty() ? "" : "; ") + "recorded live run " + mcap_path + " (steps " +
                std::to_string(sum.first_step) + ".." + std::to_string(sum.last_step) + "), exported by deckhand mcap export";
  write_run(csv_path, table, info);
  return sum;
}

}  // namespace deckhand::record_export
