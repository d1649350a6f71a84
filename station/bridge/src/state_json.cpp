#include "deckhand/station/state_json.hpp"

#include <string>

namespace deckhand::station {

namespace {
nlohmann::json stamp(const msg::SimStamp& s) { return {{"step", s.step()}, {"sim_time_s", s.sim_time_s()}}; }
}  // namespace

nlohmann::json to_json(const msg::VehicleState& s) {
  nlohmann::json wheels = nlohmann::json::array();
  for (const auto& w : s.wheels()) {
    wheels.push_back({{"fz_N", w.fz_N()}, {"mu", w.mu()}, {"vcx_mps", w.vcx_mps()}, {"vcy_mps", w.vcy_mps()}});
  }
  return {{"vehicle_id", s.vehicle_id()},
          {"stamp", stamp(s.stamp())},
          {"x_m", s.x_m()},
          {"y_m", s.y_m()},
          {"heading_rad", s.heading_rad()},
          {"vx_mps", s.vx_mps()},
          {"vy_mps", s.vy_mps()},
          {"yaw_rate_radps", s.yaw_rate_radps()},
          {"castor_rad", s.castor_rad()},
          {"castor_rate_radps", s.castor_rate_radps()},
          {"claw_drive", s.claw_drive()},
          {"claw_x_m", s.claw_x_m()},
          {"claw_y_m", s.claw_y_m()},
          {"probe_fx_N", s.probe_fx_N()},
          {"probe_fy_N", s.probe_fy_N()},
          {"deck_roll_rad", s.deck_roll_rad()},
          {"deck_pitch_rad", s.deck_pitch_rad()},
          {"degraded", s.degraded()},
          {"wheels", wheels}};
}

nlohmann::json to_json(const msg::RsdState& s) {
  return {{"vehicle_id", s.vehicle_id()},
          {"stamp", stamp(s.stamp())},
          {"carriage_x_m", s.carriage_x_m()},
          {"carriage_y_m", s.carriage_y_m()},
          {"carriage_vx_mps", s.carriage_vx_mps()},
          {"carriage_vy_mps", s.carriage_vy_mps()},
          {"drive_fx_N", s.drive_fx_N()},
          {"drive_fy_N", s.drive_fy_N()}};
}

nlohmann::json to_json(const msg::TireForces& s) {
  nlohmann::json wheels = nlohmann::json::array();
  for (const auto& w : s.wheels()) wheels.push_back({{"fx_N", w.fx_N()}, {"fy_N", w.fy_N()}, {"mz_Nm", w.mz_Nm()}});
  return {{"vehicle_id", s.vehicle_id()}, {"stamp", stamp(s.stamp())}, {"wheels", wheels}};
}

nlohmann::json degraded_names(std::uint32_t f) {
  nlohmann::json n = nlohmann::json::array();
  if (f & msg::DEGRADED_TIRE_LATE) n.push_back("tire_late");
  if (f & msg::DEGRADED_TIRE_SERVICE_LOST) n.push_back("tire_service_lost");
  if (f & msg::DEGRADED_CONTROLLER_LOST) n.push_back("controller_lost");
  if (f & msg::DEGRADED_FALLBACK_MODEL) n.push_back("fallback_model");
  if (f & msg::DEGRADED_REJECTED_INPUT) n.push_back("rejected_input");
  return n;
}

nlohmann::json to_json(const msg::Health& s) {
  return {{"process", std::string(s.process().c_str())},
          {"stamp", stamp(s.stamp())},
          {"frame_period_s", s.frame_period_s()},
          {"frames", s.frames()},
          {"lateness_p50_s", s.lateness_p50_s()},
          {"lateness_p99_s", s.lateness_p99_s()},
          {"lateness_max_s", s.lateness_max_s()},
          {"deadline_misses", s.deadline_misses()},
          {"late_tire_answers", s.late_tire_answers()},
          {"tire_misses", s.tire_misses()},
          {"rejected_samples", s.rejected_samples()},
          {"degraded_flags", s.degraded_flags()},
          {"degraded_names", degraded_names(s.degraded_flags())},
          {"degraded", s.degraded()}};
}

}  // namespace deckhand::station
