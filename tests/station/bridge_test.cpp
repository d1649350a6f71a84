// station/bridge: the JSON browsers get, the validation of what browsers send, the
// one-controller arbiter with its dead-man, scoring, the token rule.
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/station/access.hpp"
#include "deckhand/station/browser_command.hpp"
#include "deckhand/station/drive_arbiter.hpp"
#include "deckhand/station/run_score.hpp"
#include "deckhand/station/state_json.hpp"

namespace deckhand::station {
namespace {

CommandLimits limits() {
  CommandLimits l;
  l.max_speed_mps = 0.3;
  l.parameters = {{"deck_mu", 0.05, 1.5}, {"ship_motion_scale", 0.0, 3.0}};
  l.faults = {"tire_service_failure", "rsd_axis_x_stuck", "sensor_probe_bias", "clear_all"};
  return l;
}

TEST(StationJson, VehicleStateCarriesPoseClawProbeDeckAndWheelMu) {
  msg::VehicleState s;
  s.vehicle_id(7);
  s.stamp().step(1234);
  s.stamp().sim_time_s(1.234);
  s.x_m(-1.5);
  s.y_m(0.25);
  s.heading_rad(0.4);
  s.castor_rad(-0.3);
  s.castor_rate_radps(0.05);
  s.claw_x_m(-0.9);
  s.claw_y_m(0.1);
  s.probe_fx_N(-1200.0);
  s.probe_fy_N(340.0);
  s.deck_roll_rad(0.02);
  s.deck_pitch_rad(-0.01);
  s.degraded(true);
  for (std::size_t w = 0; w < 3; ++w) {
    s.wheels()[w].mu(0.3 + 0.1 * static_cast<double>(w));
    s.wheels()[w].fz_N(1000.0 * static_cast<double>(w + 1));
  }
  const nlohmann::json j = to_json(s);
  // Round trip through text, as the browser receives it.
  const nlohmann::json r = nlohmann::json::parse(j.dump());
  EXPECT_EQ(r["vehicle_id"], 7);
  EXPECT_EQ(r["stamp"]["step"], 1234);
  EXPECT_DOUBLE_EQ(r["stamp"]["sim_time_s"].get<double>(), 1.234);
  EXPECT_DOUBLE_EQ(r["x_m"].get<double>(), -1.5);
  EXPECT_DOUBLE_EQ(r["y_m"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(r["heading_rad"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(r["castor_rad"].get<double>(), -0.3);
  EXPECT_DOUBLE_EQ(r["claw_x_m"].get<double>(), -0.9);
  EXPECT_DOUBLE_EQ(r["probe_fx_N"].get<double>(), -1200.0);
  EXPECT_DOUBLE_EQ(r["probe_fy_N"].get<double>(), 340.0);
  EXPECT_DOUBLE_EQ(r["deck_roll_rad"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(r["deck_pitch_rad"].get<double>(), -0.01);
  EXPECT_TRUE(r["degraded"].get<bool>());
  ASSERT_EQ(r["wheels"].size(), 3u);
  EXPECT_DOUBLE_EQ(r["wheels"][2]["mu"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(r["wheels"][1]["fz_N"].get<double>(), 2000.0);
}

TEST(StationJson, HealthNamesEveryDegradedBit) {
  msg::Health h;
  h.process("sim_core");
  h.degraded_flags(msg::DEGRADED_TIRE_SERVICE_LOST | msg::DEGRADED_CONTROLLER_LOST);
  h.degraded(true);
  h.deadline_misses(3);
  const nlohmann::json j = to_json(h);
  EXPECT_EQ(j["process"], "sim_core");
  EXPECT_EQ(j["deadline_misses"], 3);
  EXPECT_EQ(j["degraded_names"], nlohmann::json({"tire_service_lost", "controller_lost"}));
  EXPECT_EQ(degraded_names(31).size(), 5u);
  EXPECT_TRUE(degraded_names(0).empty());
}

TEST(BrowserCommand, AcceptsAValidDriveWithinTheSpeedLimit) {
  const ParsedCommand p = parse_browser_command(R"({"type":"drive","vx_mps":-0.2,"vy_mps":0.3,"tail_wheel_lock":true})", limits());
  ASSERT_TRUE(p.ok()) << p.error;
  const auto& d = std::get<Drive>(*p.command);
  EXPECT_DOUBLE_EQ(d.vx_mps, -0.2);
  EXPECT_DOUBLE_EQ(d.vy_mps, 0.3);
  EXPECT_TRUE(d.tail_wheel_lock);
}

TEST(BrowserCommand, RefusesBadCommandsWithAClearError) {
  struct Case {
    const char* text;
    const char* says;
  };
  const Case cases[] = {
      {"not json", "not valid JSON"},
      {"[1,2]", "must be a JSON object"},
      {R"({"vx_mps":0.1})", "missing field 'type'"},
      {R"({"type":"fly"})", "unknown command type 'fly'"},
      {R"({"type":"drive","vx_mps":0.31,"vy_mps":0})", "'vx_mps' = 0.31 is outside [-0.3, 0.3]"},
      {R"({"type":"drive","vx_mps":"fast","vy_mps":0})", "'vx_mps' must be a number"},
      {R"({"type":"drive","vx_mps":0.1})", "missing field 'vy_mps'"},
      {R"({"type":"drive","vx_mps":0.1,"vy_mps":0,"turbo":1})", "unknown field 'turbo'"},
      {R"({"type":"drive","vx_mps":1e999,"vy_mps":0})", "not valid JSON"},
      {R"({"type":"estop","on":"yes"})", "'on' must be true or false"},
      {R"({"type":"sim","command":"explode"})", "unknown sim command 'explode'"},
      {R"({"type":"sim","command":"set","argument":"deck_mu","value":2.0})", "'value' = 2 is outside [0.05, 1.5]"},
      {R"({"type":"sim","command":"set","argument":"gravity","value":1})", "unknown parameter 'gravity'"},
      {R"({"type":"sim","command":"fault","argument":"wing_fell_off"})", "unknown fault 'wing_fell_off'"},
      {R"({"type":"sim","command":"load","argument":"../../etc/passwd.yaml"})", "plain file name"},
      {R"({"type":"sim","command":"load","argument":"/abs/case3.yaml"})", "plain file name"},
      {R"({"type":"sim","command":"load","argument":"case3"})", "ending in .yaml"},
      {R"({"type":"sim","command":"start","argument":"x"})", "unknown field 'argument'"},
      {R"({"type":"mark","label":"a\u0001b"})", "control character"},
  };
  for (const Case& c : cases) {
    const ParsedCommand p = parse_browser_command(c.text, limits());
    EXPECT_FALSE(p.ok()) << c.text;
    EXPECT_NE(p.error.find("command refused: "), std::string::npos) << p.error;
    EXPECT_NE(p.error.find(c.says), std::string::npos) << c.text << " -> " << p.error;
  }
  EXPECT_FALSE(parse_browser_command(std::string(5000, ' '), limits()).ok());
}

TEST(BrowserCommand, ParsesEveryInstructorCommand) {
  auto sim = [](const char* t) {
    const ParsedCommand p = parse_browser_command(t, limits());
    EXPECT_TRUE(p.ok()) << t << ": " << p.error;
    return p.ok() ? std::get<SimRequest>(*p.command) : SimRequest{};
  };
  EXPECT_EQ(sim(R"({"type":"sim","command":"start"})").action, SimAction::kStart);
  EXPECT_EQ(sim(R"({"type":"sim","command":"pause"})").action, SimAction::kPause);
  EXPECT_EQ(sim(R"({"type":"sim","command":"reset"})").action, SimAction::kReset);
  const SimRequest load = sim(R"({"type":"sim","command":"load","argument":"case7_traverse_reverse.yaml"})");
  EXPECT_EQ(load.action, SimAction::kLoad);
  EXPECT_EQ(load.argument, "case7_traverse_reverse.yaml");
  const SimRequest wet = sim(R"({"type":"sim","command":"set","argument":"deck_mu","value":0.3})");
  EXPECT_EQ(wet.action, SimAction::kSet);
  EXPECT_DOUBLE_EQ(wet.value, 0.3);
  const SimRequest fault = sim(R"({"type":"sim","command":"fault","argument":"rsd_axis_x_stuck"})");
  EXPECT_EQ(fault.action, SimAction::kFault);
  EXPECT_DOUBLE_EQ(fault.value, 1.0);  // no value: inject
  EXPECT_TRUE(std::holds_alternative<EndRun>(*parse_browser_command(R"({"type":"end_run"})", limits()).command));
  EXPECT_EQ(std::get<Mark>(*parse_browser_command(R"({"type":"mark"})", limits()).command).label, "mark");
}

// Replay and export: recordings by plain name only (never a path from the browser), rates and
// windows checked before anything reaches the replay.
TEST(BrowserCommand, ReplayAndExportCommandsParsedAndPathsRefused) {
  auto replay = [](const char* t) {
    const ParsedCommand p = parse_browser_command(t, limits());
    EXPECT_TRUE(p.ok()) << t << ": " << p.error;
    return p.ok() ? std::get<ReplayRequest>(*p.command) : ReplayRequest{};
  };
  EXPECT_EQ(replay(R"({"type":"replay","action":"list"})").action, ReplayAction::kList);
  EXPECT_EQ(replay(R"({"type":"replay","action":"play"})").action, ReplayAction::kPlay);
  EXPECT_EQ(replay(R"({"type":"replay","action":"pause"})").action, ReplayAction::kPause);
  EXPECT_EQ(replay(R"({"type":"replay","action":"live"})").action, ReplayAction::kLive);
  const ReplayRequest open = replay(R"({"type":"replay","action":"open","file":"run_1.mcap"})");
  EXPECT_EQ(open.action, ReplayAction::kOpen);
  EXPECT_EQ(open.file, "run_1.mcap");
  EXPECT_DOUBLE_EQ(replay(R"({"type":"replay","action":"seek","t_s":12.5})").value, 12.5);
  EXPECT_DOUBLE_EQ(replay(R"({"type":"replay","action":"rate","value":4})").value, 4.0);
  const ParsedCommand ex = parse_browser_command(R"({"type":"export","from_s":3,"to_s":5.5})", limits());
  ASSERT_TRUE(ex.ok()) << ex.error;
  EXPECT_DOUBLE_EQ(std::get<ExportWindow>(*ex.command).to_s, 5.5);

  for (const char* bad : {R"({"type":"replay","action":"open","file":"../secret.mcap"})",
                          R"({"type":"replay","action":"open","file":"/tmp/x.mcap"})",
                          R"({"type":"replay","action":"open","file":"sub/x.mcap"})",
                          R"({"type":"replay","action":"open","file":".hidden.mcap"})",
                          R"({"type":"replay","action":"open","file":"x.yaml"})",
                          R"({"type":"replay","action":"rate","value":100})",
                          R"({"type":"replay","action":"rate","value":0})",
                          R"({"type":"replay","action":"seek","t_s":-1})",
                          R"({"type":"replay","action":"rewind"})",
                          R"({"type":"export","from_s":5,"to_s":5})",
                          R"({"type":"export","from_s":5})"}) {
    const ParsedCommand p = parse_browser_command(bad, limits());
    EXPECT_FALSE(p.ok()) << bad;
    EXPECT_NE(p.error.find("command refused: "), std::string::npos) << bad << " -> " << p.error;
  }
  EXPECT_TRUE(valid_recording_name("2026-12-16_run.mcap"));
  EXPECT_FALSE(valid_recording_name("a..b.mcap"));
  EXPECT_FALSE(valid_recording_name(".mcap"));
}

TEST(DriveArbiter, OneControllerAtATime) {
  DriveArbiter a(0.3);
  EXPECT_FALSE(a.command(0.0).active);  // nobody: the station does not command
  EXPECT_TRUE(a.take(1, "alice", 0.0));
  EXPECT_FALSE(a.take(2, "bob", 0.1));
  EXPECT_EQ(a.holder_name(), "alice");
  EXPECT_FALSE(a.drive(2, Drive{0.1, 0.0, false}, 0.1));  // bob's drive is not applied
  EXPECT_TRUE(a.command(0.1).hold);
  a.release(2);  // not bob's to release
  EXPECT_EQ(a.holder(), 1u);
  a.release(1);
  EXPECT_TRUE(a.take(2, "bob", 0.2));
}

TEST(DriveArbiter, ReleaseOfTheInputHoldsAndSilenceTripsTheDeadMan) {
  DriveArbiter a(0.3);
  ASSERT_TRUE(a.take(1, "alice", 0.0));
  ASSERT_TRUE(a.drive(1, Drive{-0.2, 0.1, false}, 1.0));
  DriveOutput o = a.command(1.1);
  EXPECT_TRUE(o.active);
  EXPECT_FALSE(o.hold);
  EXPECT_DOUBLE_EQ(o.vx_mps, -0.2);
  EXPECT_DOUBLE_EQ(o.vy_mps, 0.1);
  // Silence longer than the dead-man: zero and hold.
  o = a.command(1.31);
  EXPECT_TRUE(o.hold);
  EXPECT_TRUE(o.deadman_tripped);
  EXPECT_DOUBLE_EQ(o.vx_mps, 0.0);
  // Key released: the browser sends zero: hold at once.
  ASSERT_TRUE(a.drive(1, Drive{0.1, 0.0, false}, 2.0));
  ASSERT_TRUE(a.drive(1, Drive{0.0, 0.0, false}, 2.05));
  o = a.command(2.06);
  EXPECT_TRUE(o.hold);
  EXPECT_FALSE(o.deadman_tripped);
}

TEST(DriveArbiter, EmergencyStopOverridesAndIsLatchedForAnySession) {
  DriveArbiter a(0.3);
  a.emergency_stop(true);  // pressed by a session that does not hold control
  DriveOutput o = a.command(0.0);
  EXPECT_TRUE(o.active);   // the station commands the stop even with nobody in control
  EXPECT_TRUE(o.emergency_stop);
  ASSERT_TRUE(a.take(1, "alice", 0.0));
  ASSERT_TRUE(a.drive(1, Drive{0.3, 0.0, true}, 0.1));
  o = a.command(0.15);
  EXPECT_TRUE(o.hold);
  EXPECT_DOUBLE_EQ(o.vx_mps, 0.0);
  a.emergency_stop(false);
  o = a.command(0.16);
  EXPECT_FALSE(o.hold);
  EXPECT_TRUE(o.tail_wheel_lock);
}

TEST(RunScorer, TimeToStraightenIsWhenHeadingEnteredTheToleranceForGood) {
  ScoringParams p;
  p.heading_tolerance_deg = 1.0;
  p.settle_s = 1.0;
  RunScorer s(p);
  s.begin(2.0, "case3");
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  // Heading falls linearly from 10 deg at t = 2 s to 0 at t = 7 s, dips inside briefly at
  // t = 3.0..3.2 s (a glitch shorter than settle_s must not count).
  for (int i = 0; i <= 10000; ++i) {
    const double t = 2.0 + i * 0.001;
    double h = std::max(0.0, 10.0 - 2.0 * (t - 2.0));
    if (t >= 3.0 && t < 3.2) h = 0.5;
    s.observe({t, h * kDeg, 0.0, 0.0, 0.0});
  }
  ASSERT_TRUE(s.score().time_to_straighten_s.has_value());
  // |h| <= 1 deg from t = 6.5 s: 4.5 s after the start (one sample of slack).
  EXPECT_NEAR(*s.score().time_to_straighten_s, 4.5, 0.0015);
  EXPECT_TRUE(s.score().straight_at_end);
}

TEST(RunScorer, PeakAndLimitExceedancesCountedPerCrossing) {
  ScoringParams p;
  p.probe_force_limit_N = 1000.0;
  p.castor_rate_limit_degps = 60.0;
  p.carriage_speed_limit_mps = 0.35;
  RunScorer s(p);
  s.begin(0.0, "x");
  // Probe force: two humps over the limit (peak 1500 N at t = 1 s, 1200 N at t = 3 s), each
  // over the limit for 0.5 s (triangles); carriage speed never over.
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * 0.001;
    const double f1 = 1500.0 * std::max(0.0, 1.0 - std::fabs(t - 1.0));
    const double f2 = 1200.0 * std::max(0.0, 1.0 - std::fabs(t - 3.0));
    s.observe({t, 0.0, 0.0, std::max(f1, f2), 0.2});
  }
  const RunScore& r = s.score();
  EXPECT_DOUBLE_EQ(r.peak_probe_force_N, 1500.0);
  EXPECT_NEAR(r.peak_probe_force_at_s, 1.0, 1e-9);
  EXPECT_EQ(r.limits[0].exceedances, 2);
  // Over 1000 N: |t - 1| < 1/3 s (0.667 s) and |t - 3| < 1/6 s (0.333 s): 1.0 s in total.
  EXPECT_NEAR(r.limits[0].time_over_s, 1.0, 0.003);
  EXPECT_EQ(r.limits[2].exceedances, 0);
  EXPECT_DOUBLE_EQ(r.limits[2].worst, 0.2);
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["limits_exceeded"], 2);
  EXPECT_TRUE(j["time_to_straighten_s"].is_number());  // heading 0 throughout: straight after settle_s
}

TEST(StationAccess, OnlyLoopbackBindsGoWithoutAToken) {
  EXPECT_TRUE(is_loopback_address("127.0.0.1"));
  EXPECT_TRUE(is_loopback_address("127.1.2.3"));
  EXPECT_TRUE(is_loopback_address("::1"));
  EXPECT_FALSE(is_loopback_address("0.0.0.0"));
  EXPECT_FALSE(is_loopback_address("192.168.1.5"));
  const std::string t = make_token();
  EXPECT_EQ(t.size(), 32u);
  EXPECT_NE(t, make_token());
  EXPECT_TRUE(tokens_equal(t, t));
  EXPECT_FALSE(tokens_equal(t, t.substr(0, 31)));
  EXPECT_FALSE(tokens_equal("", ""));
  EXPECT_EQ(query_value("/ws?a=1&token=abc", "token"), "abc");
  EXPECT_EQ(query_value("/ws", "token"), "");
}

}  // namespace
}  // namespace deckhand::station
