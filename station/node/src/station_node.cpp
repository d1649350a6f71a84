#include "deckhand/station_node/station_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "deckhand/dds/callback_reader_thread.hpp"
#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/reader.hpp"
#include "deckhand/dds/topic_traits.hpp"
#include "deckhand/dds/writer.hpp"
#include "deckhand/rsd_control/controller_file.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/sim_core/io/vehicle_file.hpp"
#include "deckhand/sim_core/node/sim_commands.hpp"
#include "deckhand/station/access.hpp"
#include "deckhand/station/browser_command.hpp"
#include "deckhand/station/command_rate.hpp"
#include "deckhand/station/drive_arbiter.hpp"
#include "deckhand/station/run_score.hpp"
#include "deckhand/station/state_json.hpp"
#include "deckhand/station_node/replay_view.hpp"
#include "deckhand/station_node/window_export.hpp"
#include "deckhand/station_server/web_server.hpp"

namespace deckhand::station_node {
namespace {

using nlohmann::json;
using station::BrowserCommand;
using Clock = std::chrono::steady_clock;

constexpr double kMinScoredRun_s = 0.5;  // shorter runs (a reset right after a reset) are not scored
constexpr const char* kSource = "station";
constexpr double kOwnerWindow_s = 0.5;  // the owner's stream is "commanding" while this recent

double now_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }
double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The command thread's tick of a view-only station (it writes nothing).
constexpr double kViewOnlyTickHz = 10.0;

// The deadline period a writer offers, in s (+inf: none); command_rate.hpp derives the rate.
double deadline_s(const eprosima::fastrtps::Duration_t& deadline) {
  if (deadline == eprosima::fastrtps::c_TimeInfinite) return std::numeric_limits<double>::infinity();
  return static_cast<double>(deadline.to_ns()) * 1e-9;
}

// The next tick of a periodic thread. A thread descheduled for several periods (a loaded
// machine) skips the ticks it missed instead of firing them back to back: a burst of display
// frames of nearly the same state is useless to a browser (a clean-clone CI run drew 114
// frames in one second at 30 Hz that way) and a burst of RsdCommands says nothing new.
Clock::time_point next_tick(Clock::time_point previous, Clock::duration period) {
  const Clock::time_point now = Clock::now();
  const Clock::time_point next = previous + period;
  return next + period < now ? now : next;  // more than a period late: one tick now, then on from it
}

std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  return buf;
}

json vehicle_geometry(const sim_core::VehicleParams& v) {
  return {{"name", v.name},
          {"main_wheel_x_m", v.main_wheel_x_m},
          {"main_wheel_left_y_m", v.main_wheel_left_y_m},
          {"main_wheel_right_y_m", v.main_wheel_right_y_m},
          {"tail_pivot_x_m", v.tail_pivot_x_m},
          {"castor_trail_m", v.castor.trail_m},
          {"probe_x_m", v.probe_x_m},
          {"carriage_speed_limit_mps", v.rsd.speed_limit_mps},
          {"deck_mu_dry", v.deck.friction_mu},
          {"deck_mu_wet", v.deck.friction_mu_wet}};
}

// Everything the DDS threads hand over, under one short lock (copies only).
struct Shared {
  std::mutex m;
  msg::VehicleState vs;
  msg::RsdState rs;
  msg::TireForces tf;
  msg::Health health;
  bool have_vs = false, have_rs = false, have_tf = false, have_health = false;
  double window_peak_probe_N = 0.0;   // largest |probe force| since the last display frame
  std::uint64_t vs_received = 0;
  double vs_seen_s = -1e300;          // steady clock of the newest VehicleState
  // The owner of the vehicle's RsdCommand as this station's reader sees it: the reader has
  // the topic's QoS (EXCLUSIVE, deckhand_command_reader, as sim_core's), so it takes only the
  // strongest live writer's samples, the stream sim_core obeys.
  std::string owner_source;
  bool owner_is_us = false;           // the sample came from this station's own writer
  double owner_seen_s = -1e300;
  // Scoring.
  station::RunScorer scorer;
  bool run_active = false;            // false after end_run until a reset or load
  bool have_step = false;
  std::uint64_t last_step = 0;
  std::string scenario_name;
  int run_index = 0;
  std::deque<json> finished;          // scores to save and show (display thread)
  explicit Shared(station::ScoringParams p) : scorer(std::move(p)) {}

  void finish_run_locked(const char* why) {
    if (!run_active) return;
    run_active = false;
    const station::RunScore& s = scorer.score();
    if (s.end_s - s.start_s < kMinScoredRun_s) return;
    json j = station::to_json(s);
    j["run"] = ++run_index;
    j["ended_by"] = why;
    j["limits_file"] = scorer.params().source;
    finished.push_back(std::move(j));
  }
};

// Instructor conditions this station has set (shown on screen; the core's own report is
// VehicleState wheel mu and Health flags).
struct Conditions {
  json set = json::object();
};

struct PendingControl {
  std::uint64_t session;
  msg::SimControl sample;
  std::string what;
};

}  // namespace

int run_station(const StationOptions& o_in, const std::atomic<bool>& stop) {
  StationOptions o = o_in;
  const std::string src = DECKHAND_SOURCE_DIR;
  if (o.web_root.empty()) o.web_root = src + "/station/web";
  if (o.scoring_file.empty()) o.scoring_file = src + "/data/station/scoring.yaml";
  if (o.operator_file.empty()) o.operator_file = src + "/data/controllers/rsd_operator.yaml";
  if (o.scenario_dir.empty()) o.scenario_dir = std::filesystem::absolute(o.scenario).parent_path().string();

  const sim_core::Scenario scenario = sim_core::load_scenario_file(o.scenario);
  const sim_core::VehicleParams vehicle = sim_core::load_vehicle_file(scenario.vehicle_file);
  const rsd_control::OperatorParams op = rsd_control::load_operator_params(o.operator_file);
  const station::ScoringParams scoring = station::load_scoring_params(o.scoring_file);
  if (!std::filesystem::is_regular_file(std::filesystem::path(o.web_root) / "index.html")) {
    throw std::runtime_error("station: no index.html in the web root " + o.web_root);
  }

  station::CommandLimits limits;
  limits.max_speed_mps = op.max_speed_mps > 0.0 ? std::min(op.max_speed_mps, vehicle.rsd.speed_limit_mps)
                                                : vehicle.rsd.speed_limit_mps;
  json catalogue_params = json::array(), catalogue_faults = json::array();
  for (const auto& p : sim_core::node::settable_parameters()) {
    limits.parameters.push_back({std::string(p.name), p.min, p.max});
    catalogue_params.push_back(
        {{"name", p.name}, {"min", p.min}, {"max", p.max}, {"unit", p.unit}, {"what", p.what}});
  }
  for (const auto& f : sim_core::node::injectable_faults()) {
    limits.faults.emplace_back(f.name);
    catalogue_faults.push_back({{"name", f.name}, {"what", f.what}});
  }
  json scenarios = json::array();
  {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(o.scenario_dir)) {
      const std::string n = e.path().filename().string();
      if (e.is_regular_file() && station::valid_scenario_name(n)) names.push_back(n);
    }
    std::sort(names.begin(), names.end());
    for (const auto& n : names) scenarios.push_back(n);
  }

  Shared sh(scoring);
  sh.scenario_name = scenario.name;
  Conditions cond;
  std::mutex arb_m;  // arbiter, conditions
  station::DriveArbiter arbiter(o.deadman_s);
  std::mutex pend_m;
  std::deque<PendingControl> pending;
  std::uint64_t sequence = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());

  const bool local = station::is_loopback_address(o.address);
  const std::string token = local && !o.require_token ? std::string() : station::make_token();

  // --- DDS
  dds::ParticipantOptions po;
  po.name = "station";
  po.profile = o.dds_profile;
  dds::Participant participant(po);
  dds::Reader<msg::VehicleState> vs_reader(participant);
  dds::Reader<msg::RsdState> rs_reader(participant);
  dds::Reader<msg::TireForces> tf_reader(participant);
  dds::Reader<msg::Health> health_reader(participant);
  dds::Reader<msg::RsdCommand> cmd_reader(participant);
  std::unique_ptr<dds::Writer<msg::RsdCommand>> cmd_writer;
  std::unique_ptr<dds::Writer<msg::SimControl>> ctl_writer;
  double command_hz = o.command_hz > 0.0 ? o.command_hz : kViewOnlyTickHz;  // set with the writer below
  eprosima::fastdds::dds::InstanceHandle_t own_writer;  // to tell our samples from another station's
  if (!o.view_only) {
    // rsd_controller's QoS (deckhand_command_writer), strength 0 while the station does not
    // command (it writes nothing then), kCommandTakeoverStrength while it commands (the
    // commander thread below switches it).
    cmd_writer = std::make_unique<dds::Writer<msg::RsdCommand>>(participant);
    if (!cmd_writer->set_ownership_strength(0)) {
      throw std::runtime_error("station: cannot set the RsdCommand writer's ownership strength (profile " +
                               cmd_writer->profile() + ")");
    }
    own_writer = cmd_writer->native()->get_instance_handle();
    command_hz = station::command_rate_hz(o.command_hz, deadline_s(cmd_writer->native()->get_qos().deadline().period),
                                          cmd_writer->profile());
    ctl_writer = std::make_unique<dds::Writer<msg::SimControl>>(participant);
  }
  const std::uint32_t vid = o.vehicle_id;
  std::unique_ptr<ReplayView> replay;
  if (!o.recordings_dir.empty()) {
    ReplayViewOptions ro;
    ro.recordings_dir = o.recordings_dir;
    ro.domain_id = o.replay_domain >= 0 ? static_cast<std::uint32_t>(o.replay_domain) : participant.domain_id() + 1;
    if (ro.domain_id == participant.domain_id()) {
      throw std::runtime_error("station: --replay-domain must differ from the live domain (a live core would read the replay)");
    }
    ro.dds_profile = o.dds_profile;
    ro.vehicle_id = vid;
    replay = std::make_unique<ReplayView>(ro);
    spdlog::info("station: recordings of {} replay on DDS domain {}", o.recordings_dir, ro.domain_id);
  }

  // --- web server and browser commands (I/O thread: parse, apply to the arbiter, queue)
  std::unique_ptr<station_server::WebServer> server;
  auto reply = [&](std::uint64_t session, json j) {
    if (server) server->send(session, j.dump());
  };
  auto hello = [&](std::uint64_t session, bool authorized) {
    json h = {{"type", "hello"},
              {"session", session},
              {"authorized", authorized},
              {"token_required", !token.empty()},
              {"view_only", o.view_only},
              {"scenario", scenario.name},
              {"scenario_file", std::filesystem::path(o.scenario).filename().string()},
              {"scenarios", scenarios},
              {"vehicle", vehicle_geometry(vehicle)},
              {"catalogue", {{"parameters", catalogue_params}, {"faults", catalogue_faults}}},
              {"max_speed_mps", limits.max_speed_mps},
              {"deadman_s", o.deadman_s},
              {"display_hz", o.display_hz},
              {"replay_available", replay != nullptr},
              {"scoring",
               {{"heading_tolerance_deg", scoring.heading_tolerance_deg},
                {"settle_s", scoring.settle_s},
                {"probe_force_limit_N", scoring.probe_force_limit_N},
                {"castor_rate_limit_degps", scoring.castor_rate_limit_degps},
                {"carriage_speed_limit_mps", scoring.carriage_speed_limit_mps}}}};
    reply(session, h);
  };
  auto queue_control = [&](std::uint64_t session, const station::SimRequest& r) {
    msg::SimControl c;
    c.vehicle_id(vid);
    std::string what;
    switch (r.action) {
      case station::SimAction::kStart: c.command(msg::SimCommand::START); what = "start"; break;
      case station::SimAction::kPause: c.command(msg::SimCommand::PAUSE); what = "pause"; break;
      case station::SimAction::kReset: c.command(msg::SimCommand::RESET); what = "reset"; break;
      case station::SimAction::kLoad: c.command(msg::SimCommand::LOAD_SCENARIO); what = "load " + r.argument; break;
      case station::SimAction::kSet:
        c.command(msg::SimCommand::SET_PARAMETER);
        what = "set " + r.argument + " " + json(r.value).dump();
        break;
      case station::SimAction::kFault:
        c.command(msg::SimCommand::INJECT_FAULT);
        what = "fault " + r.argument + " " + json(r.value).dump();
        break;
    }
    c.argument(r.argument);
    c.value(r.value);
    {
      std::lock_guard<std::mutex> lk(arb_m);
      if (r.action == station::SimAction::kSet) cond.set[r.argument] = r.value;
      if (r.action == station::SimAction::kFault) {
        if (r.argument == "clear_all") {
          for (const auto& f : limits.faults) cond.set.erase(f);
        } else if (r.value == 0.0) {
          cond.set.erase(r.argument);
        } else {
          cond.set[r.argument] = r.value;
        }
      }
    }
    if (r.action == station::SimAction::kLoad) {
      std::lock_guard<std::mutex> lk(sh.m);
      sh.scenario_name = r.argument.substr(0, r.argument.size() - 5);
    }
    std::lock_guard<std::mutex> lk(pend_m);
    c.sequence_number(++sequence);
    pending.push_back({session, c, what});
  };
  auto on_message = [&](std::uint64_t session, bool authorized, const std::string& text) {
    if (!authorized) {
      reply(session, {{"type", "error"},
                      {"message", "command refused: this station listens on " + o.address +
                                      "; commands need the token printed when it started (open the URL with ?token=...)"}});
      return;
    }
    station::ParsedCommand p = station::parse_browser_command(text, limits);
    if (!p.ok()) {
      reply(session, {{"type", "error"}, {"message", p.error}});
      return;
    }
    const double t = now_s();
    const BrowserCommand& bc = *p.command;
    if (o.view_only && !std::holds_alternative<station::Mark>(bc)) {
      reply(session, {{"type", "error"}, {"message", "command refused: this station is view-only (a replay or an observer)"}});
      return;
    }
    const bool replaying = replay && replay->active();
    if (replaying && (std::holds_alternative<station::TakeControl>(bc) || std::holds_alternative<station::Drive>(bc))) {
      reply(session, {{"type", "error"},
                      {"message", "command refused: the view shows a replay; go back to live to drive"}});
      return;
    }
    if (const auto* rr = std::get_if<station::ReplayRequest>(&bc)) {
      if (!replay) {
        reply(session, {{"type", "error"}, {"message", "command refused: no recordings (start the station with --recordings-dir)"}});
        return;
      }
      try {
        switch (rr->action) {
          case station::ReplayAction::kList: {
            reply(session, {{"type", "recordings"}, {"files", replay->list()}});
            return;
          }
          case station::ReplayAction::kOpen: {
            {
              std::lock_guard<std::mutex> lk(arb_m);
              if (arbiter.held()) {
                spdlog::info("station: replay opened: {} released control, carriage held", arbiter.holder_name());
                arbiter.release(arbiter.holder());
              }
            }
            replay->open(rr->file);
            spdlog::info("station: replaying {}", rr->file);
            if (server) server->broadcast(json{{"type", "event"}, {"what", "replay " + rr->file}, {"wall_ms", wall_ms()}}.dump());
            break;
          }
          case station::ReplayAction::kPlay: replay->play(); break;
          case station::ReplayAction::kPause: replay->pause(); break;
          case station::ReplayAction::kSeek: replay->seek_sim_time(rr->value); break;
          case station::ReplayAction::kRate: replay->set_rate(rr->value); break;
          case station::ReplayAction::kLive:
            replay->close();
            if (server) server->broadcast(json{{"type", "event"}, {"what", "live view"}, {"wall_ms", wall_ms()}}.dump());
            break;
        }
        reply(session, {{"type", "ack"}, {"what", "replay"}, {"replay", replay->status()}});
      } catch (const std::exception& e) {
        reply(session, {{"type", "error"}, {"message", std::string("replay: ") + e.what()}});
      }
      return;
    }
    if (const auto* ew = std::get_if<station::ExportWindow>(&bc)) {
      if (!replaying) {
        reply(session, {{"type", "error"}, {"message", "command refused: export works on a replayed recording (open one first)"}});
        return;
      }
      const auto from = replay->log_time_at_or_after(ew->from_s);
      const auto to = replay->log_time_at_or_before(ew->to_s);
      if (!from || !to || *to <= *from) {
        reply(session, {{"type", "error"}, {"message", "command refused: the window holds no recorded state"}});
        return;
      }
      try {
        const std::string rec = replay->path();
        char window[64];
        std::snprintf(window, sizeof window, "_%lld-%lldms", static_cast<long long>(std::llround(ew->from_s * 1e3)),
                      static_cast<long long>(std::llround(ew->to_s * 1e3)));
        std::filesystem::create_directories(o.export_dir);
        const std::string csv =
            (std::filesystem::path(o.export_dir) / (std::filesystem::path(rec).stem().string() + window + ".csv")).string();
        const record_export::ExportSummary sum = export_window(rec, *from, *to, csv, vid);
        const std::string abs_csv = std::filesystem::absolute(csv).string();
        spdlog::info("station: exported {} ({})", abs_csv, sum.describe());
        reply(session, {{"type", "exported"},
                        {"csv", abs_csv},
                        {"sidecar", std::filesystem::path(abs_csv).replace_extension(".yaml").string()},
                        {"rows", sum.rows},
                        {"from_s", ew->from_s},
                        {"to_s", ew->to_s},
                        {"summary", sum.describe()}});
      } catch (const std::exception& e) {
        reply(session, {{"type", "error"}, {"message", std::string("export failed: ") + e.what()}});
      }
      return;
    }
    if (const auto* tc = std::get_if<station::TakeControl>(&bc)) {
      // The station replaces a controller of the base strength (rsd_controller, a user's tool:
      // ownership, docs/dds_contract.md); another station commanding has the same strength,
      // so taking over from it would be decided by GUID order, not by the trainee: refused.
      bool other_station = false;
      {
        std::lock_guard<std::mutex> lk(sh.m);
        other_station = t - sh.owner_seen_s < kOwnerWindow_s && !sh.owner_is_us && sh.owner_source == kSource;
      }
      std::lock_guard<std::mutex> lk(arb_m);
      if (other_station && arbiter.holder() != session) {
        reply(session, {{"type", "error"},
                        {"message", "command refused: another station commands this vehicle (one controller at a time)"}});
      } else if (!arbiter.take(session, tc->name, t)) {
        reply(session, {{"type", "error"}, {"message", "command refused: " + arbiter.holder_name() + " holds control"}});
      } else {
        reply(session, {{"type", "ack"}, {"what", "take_control"}});
      }
    } else if (std::holds_alternative<station::ReleaseControl>(bc)) {
      std::lock_guard<std::mutex> lk(arb_m);
      arbiter.release(session);
      reply(session, {{"type", "ack"}, {"what", "release_control"}});
    } else if (const auto* d = std::get_if<station::Drive>(&bc)) {
      std::lock_guard<std::mutex> lk(arb_m);
      if (!arbiter.drive(session, *d, t)) {
        reply(session, {{"type", "error"}, {"message", "command refused: take control first (one controller at a time)"}});
      }
    } else if (const auto* e = std::get_if<station::EmergencyStop>(&bc)) {
      std::lock_guard<std::mutex> lk(arb_m);
      arbiter.emergency_stop(e->on);
      spdlog::warn("station: emergency stop {} by session {}", e->on ? "PRESSED" : "cleared", session);
      reply(session, {{"type", "ack"}, {"what", e->on ? "estop" : "estop_cleared"}});
    } else if (const auto* r = std::get_if<station::SimRequest>(&bc)) {
      queue_control(session, *r);
    } else if (const auto* m = std::get_if<station::Mark>(&bc)) {
      if (replaying) {  // a mark in the recording's time (for the export window), not in the live run
        const double ts = replay->status().value("t_s", 0.0);
        reply(session, {{"type", "ack"}, {"what", "mark"}, {"t_s", ts}, {"replay", true}});
        return;
      }
      std::lock_guard<std::mutex> lk(sh.m);
      const double ts = sh.have_vs ? sh.vs.stamp().sim_time_s() : 0.0;
      sh.scorer.mark(ts, m->label);
      reply(session, {{"type", "ack"}, {"what", "mark"}, {"t_s", ts}});
    } else if (std::holds_alternative<station::EndRun>(bc)) {
      std::lock_guard<std::mutex> lk(sh.m);
      if (!sh.run_active) {
        reply(session, {{"type", "error"}, {"message", "command refused: no run in progress (reset or load first)"}});
      } else {
        sh.finish_run_locked("instructor");
        reply(session, {{"type", "ack"}, {"what", "end_run"}});
      }
    }
  };
  station_server::WebServerOptions wo;
  wo.address = o.address;
  wo.port = o.port;
  wo.web_root = o.web_root;
  wo.token = token;
  station_server::WebServerHandlers wh;
  wh.on_open = hello;
  wh.on_message = on_message;
  wh.on_close = [&](std::uint64_t session) {
    std::lock_guard<std::mutex> lk(arb_m);
    if (arbiter.holder() == session) spdlog::info("station: the controller's browser left: carriage held");
    arbiter.release(session);
  };

  // --- DDS readers: copy the newest sample, score every one
  dds::CallbackReaderThread<msg::VehicleState> vs_in(
      vs_reader,
      [&](const msg::VehicleState& s, const eprosima::fastdds::dds::SampleInfo&) {
        if (s.vehicle_id() != vid) return;
        std::lock_guard<std::mutex> lk(sh.m);
        const std::uint64_t step = s.stamp().step();
        if (!sh.have_step || step < sh.last_step) {  // first sample, or a reset / load: a new run
          if (sh.have_step) sh.finish_run_locked("reset");
          sh.scorer.begin(s.stamp().sim_time_s(), sh.scenario_name);
          sh.run_active = true;
        }
        sh.have_step = true;
        sh.last_step = step;
        sh.vs = s;
        sh.have_vs = true;
        ++sh.vs_received;
        sh.vs_seen_s = now_s();
        const double probe = std::hypot(s.probe_fx_N(), s.probe_fy_N());
        sh.window_peak_probe_N = std::max(sh.window_peak_probe_N, probe);
        if (sh.run_active) {
          station::ScoreSample ss;
          ss.t_s = s.stamp().sim_time_s();
          ss.heading_rad = s.heading_rad();
          ss.castor_rate_radps = s.castor_rate_radps();
          ss.probe_force_N = probe;
          ss.carriage_speed_mps = sh.have_rs ? std::hypot(sh.rs.carriage_vx_mps(), sh.rs.carriage_vy_mps()) : 0.0;
          sh.scorer.observe(ss);
        }
      },
      dds::ThreadOptions{"station-vs", 0});
  dds::CallbackReaderThread<msg::RsdState> rs_in(
      rs_reader,
      [&](const msg::RsdState& s, const eprosima::fastdds::dds::SampleInfo&) {
        if (s.vehicle_id() != vid) return;
        std::lock_guard<std::mutex> lk(sh.m);
        sh.rs = s;
        sh.have_rs = true;
      },
      dds::ThreadOptions{"station-rs", 0});
  dds::CallbackReaderThread<msg::TireForces> tf_in(
      tf_reader,
      [&](const msg::TireForces& s, const eprosima::fastdds::dds::SampleInfo&) {
        if (s.vehicle_id() != vid) return;
        std::lock_guard<std::mutex> lk(sh.m);
        sh.tf = s;
        sh.have_tf = true;
      },
      dds::ThreadOptions{"station-tf", 0});
  dds::CallbackReaderThread<msg::Health> health_in(
      health_reader,
      [&](const msg::Health& s, const eprosima::fastdds::dds::SampleInfo&) {
        if (std::string(s.process().c_str()) != "sim_core") return;
        std::lock_guard<std::mutex> lk(sh.m);
        sh.health = s;
        sh.have_health = true;
      },
      dds::ThreadOptions{"station-health", 0});
  dds::CallbackReaderThread<msg::RsdCommand> cmd_in(
      cmd_reader,
      [&](const msg::RsdCommand& c, const eprosima::fastdds::dds::SampleInfo& info) {
        if (c.vehicle_id() != vid) return;
        std::lock_guard<std::mutex> lk(sh.m);
        sh.owner_source = c.source().c_str();
        sh.owner_is_us = !o.view_only && info.publication_handle == own_writer;
        sh.owner_seen_s = now_s();
      },
      dds::ThreadOptions{"station-cmd", 0});

  server = std::make_unique<station_server::WebServer>(wo, wh);
  const std::uint16_t port = server->port();
  const std::string shown = o.address == "0.0.0.0" ? "<this host's address>" : o.address;
  std::cout << "station: open http://" << shown << ":" << port << "/" << (token.empty() ? "" : "?token=" + token)
            << "  (DDS domain " << participant.domain_id() << ", vehicle " << vid << (o.view_only ? ", view-only" : "")
            << ")" << std::endl;
  if (!token.empty()) {
    std::cout << "station: bound to " << o.address << (local ? "" : ", not loopback") << ": commands need the token " << token
              << std::endl;
  }
  if (!o.port_file.empty()) {
    std::ofstream pf(o.port_file + ".tmp");
    pf << port << "\n";
    pf.close();
    std::filesystem::rename(o.port_file + ".tmp", o.port_file);
  }

  // --- command thread: RsdCommand while the station commands, queued SimControl
  std::atomic<bool> threads_stop{false};
  std::thread commander([&] {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / command_hz));
    auto next = Clock::now();
    msg::RsdCommand cmd;
    cmd.vehicle_id(vid);
    bool strong = false;  // the writer has kCommandTakeoverStrength
    while (!threads_stop.load()) {
      next = next_tick(next, period);
      std::this_thread::sleep_until(next);
      if (o.view_only) continue;
      station::DriveOutput out;
      {
        std::lock_guard<std::mutex> lk(arb_m);
        out = arbiter.command(now_s());
      }
      // Ownership: strong while the station commands, so every reader of RsdCommand (sim_core,
      // the recorder) takes its commands instead of rsd_controller's; on release unregister
      // the vehicle (the readers hand it to the next writer at once; best effort) and drop to
      // strength 0 (announced reliably through discovery: the readers re-elect even when the
      // unregister was lost).
      if (out.active != strong) {
        if (!out.active) cmd_writer->unregister(cmd);
        const std::uint32_t strength = out.active ? dds::kCommandTakeoverStrength : 0u;
        if (cmd_writer->set_ownership_strength(strength)) {
          strong = out.active;
          spdlog::info("station: RsdCommand ownership strength {} ({})", strength,
                       out.active ? "the station commands" : "control handed back");
        } else {
          spdlog::error("station: Fast DDS refused ownership strength {}", strength);
        }
      }
      if (out.active) {
        msg::SimStamp stamp;
        {
          std::lock_guard<std::mutex> lk(sh.m);
          if (sh.have_rs) stamp = sh.rs.stamp();
        }
        cmd.vehicle_id(vid);
        cmd.stamp(stamp);
        cmd.carriage_vx_cmd_mps(out.hold ? 0.0 : out.vx_mps);
        cmd.carriage_vy_cmd_mps(out.hold ? 0.0 : out.vy_mps);
        cmd.hold(out.hold);
        cmd.emergency_stop(out.emergency_stop);
        cmd.tail_wheel_lock(out.tail_wheel_lock);
        cmd.source(kSource);
        cmd_writer->write(cmd);
      }
      std::deque<PendingControl> todo;
      {
        std::lock_guard<std::mutex> lk(pend_m);
        todo.swap(pending);
      }
      for (const PendingControl& p : todo) {
        if (ctl_writer->matched_readers() < 1) {
          reply(p.session, {{"type", "error"}, {"message", "not sent: no sim_core reads SimControl (" + p.what + ")"}});
          continue;
        }
        if (!ctl_writer->write(p.sample)) {
          reply(p.session, {{"type", "error"}, {"message", "not sent: DDS refused the SimControl sample (" + p.what + ")"}});
          continue;
        }
        spdlog::info("station: SimControl {} sent", p.what);
        reply(p.session, {{"type", "ack"}, {"what", "sim " + p.what}});
        if (server) server->broadcast(json{{"type", "event"}, {"what", p.what}, {"wall_ms", wall_ms()}}.dump());
      }
    }
  });

  // --- display thread: one JSON snapshot per display frame to every browser
  std::thread display([&] {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.display_hz));
    auto next = Clock::now();
    msg::VehicleState vs;
    msg::RsdState rs;
    msg::TireForces tf;
    msg::Health health;
    while (!threads_stop.load()) {
      next = next_tick(next, period);
      std::this_thread::sleep_until(next);
      bool have_vs, have_rs, have_tf, have_health, run_active;
      double peak, owner_age, vs_age;
      bool owner_is_us;
      std::string owner, scen;
      std::uint64_t received;
      json live;
      std::deque<json> finished;
      {
        std::lock_guard<std::mutex> lk(sh.m);
        have_vs = sh.have_vs;
        have_rs = sh.have_rs;
        have_tf = sh.have_tf;
        have_health = sh.have_health;
        if (have_vs) vs = sh.vs;
        if (have_rs) rs = sh.rs;
        if (have_tf) tf = sh.tf;
        if (have_health) health = sh.health;
        peak = sh.window_peak_probe_N;
        sh.window_peak_probe_N = 0.0;
        owner = sh.owner_source;
        owner_is_us = sh.owner_is_us;
        owner_age = now_s() - sh.owner_seen_s;
        received = sh.vs_received;
        vs_age = now_s() - sh.vs_seen_s;
        run_active = sh.run_active;
        scen = sh.scenario_name;
        if (run_active) live = station::to_json(sh.scorer.score());
        finished.swap(sh.finished);
      }
      station::DriveOutput out;
      json control;
      {
        std::lock_guard<std::mutex> lk(arb_m);
        out = arbiter.command(now_s());
        control = {{"holder", arbiter.held() ? json(arbiter.holder_name()) : json()},
                   {"holder_session", arbiter.holder()},
                   {"estop", arbiter.estop()},
                   {"station_commanding", out.active && !o.view_only},
                   {"cmd", {{"vx_mps", out.vx_mps}, {"vy_mps", out.vy_mps}, {"hold", out.hold}}},
                   {"deadman_tripped", out.deadman_tripped},
                   {"tail_wheel_lock", out.tail_wheel_lock},
                   // Whose commands the carriage obeys, from this station's reader of the topic's
                   // QoS (EXCLUSIVE, as sim_core's reader): null when nobody commands.
                   {"carriage_owner", owner_age < kOwnerWindow_s
                                          ? json{{"source", owner}, {"this_station", owner_is_us}}
                                          : json()},
                   {"conditions", cond.set}};
      }
      json replay_status;
      if (replay && replay->active()) {
        // The replayed samples take the live ones' place in the frame; the live run's score waits.
        const ReplaySnapshot rsnap = replay->take_snapshot();
        replay_status = replay->status();
        have_vs = rsnap.have_vs;
        have_rs = rsnap.have_rs;
        have_tf = rsnap.have_tf;
        have_health = rsnap.have_health;
        vs = rsnap.vs;
        rs = rsnap.rs;
        tf = rsnap.tf;
        health = rsnap.health;
        peak = rsnap.peak_probe_N;
        vs_age = 0.0;
        run_active = false;
      }
      json frame = {{"type", "state"}, {"wall_ms", wall_ms()}, {"samples", received}, {"scenario", scen},
                    {"vs_age_s", have_vs ? json(vs_age) : json()}, {"replay", replay_status}};
      frame["vs"] = have_vs ? station::to_json(vs) : json();
      frame["rsd"] = have_rs ? station::to_json(rs) : json();
      frame["tires"] = have_tf ? station::to_json(tf) : json();
      frame["health"] = have_health ? station::to_json(health) : json();
      frame["probe_peak_N"] = peak;
      frame["control"] = control;
      frame["run"] = run_active ? live : json();
      server->broadcast(frame.dump(), /*droppable=*/true);
      for (json& f : finished) {
        std::string file;
        try {
          std::filesystem::create_directories(o.score_dir);
          file = (std::filesystem::path(o.score_dir) /
                  (timestamp() + "_" + f["scenario"].get<std::string>() + "_run" + std::to_string(f["run"].get<int>()) +
                   ".json"))
                     .string();
          {
            std::ofstream out_file(file + ".tmp");
            out_file << f.dump(2) << "\n";
            if (!out_file) throw std::runtime_error("write failed");
          }
          std::filesystem::rename(file + ".tmp", file);
          f["saved_to"] = std::filesystem::absolute(file).string();
          spdlog::info("station: run {} scored, saved to {}", f["run"].get<int>(), file);
        } catch (const std::exception& e) {
          f["saved_to"] = json();
          f["save_error"] = std::string("cannot save the score to ") + file + ": " + e.what();
          spdlog::error("station: {}", f["save_error"].get<std::string>());
        }
        server->broadcast(json{{"type", "score"}, {"score", f}}.dump());
      }
    }
  });

  while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  threads_stop.store(true);
  commander.join();
  display.join();
  replay.reset();
  const auto st = server->stats();
  server.reset();
  spdlog::info("station: stopped; {} browsers served, {} frames sent, {} dropped (slow browsers), {} VehicleState samples",
               st.sessions_total, st.frames_sent, st.frames_dropped, sh.vs_received);
  return 0;
}

}  // namespace deckhand::station_node
