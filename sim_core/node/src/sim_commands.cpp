#include "deckhand/sim_core/node/sim_commands.hpp"
#include "deckhand/numeric/constants.hpp"

#include <cmath>

namespace deckhand::sim_core::node {
namespace {

// Deck friction an instructor may set: from an icy or oily deck to a dry non-skid coating.
constexpr double kDeckMuMin = 0.05;
constexpr double kDeckMuMax = 1.5;
// Ship motion level: calm (0) to three times the scenario's motion.
constexpr double kShipMotionScaleMax = 3.0;
// Tail-wheel lock pin: how far from centre it may still drop in (a pin in a 10 deg slot is no pin).
constexpr double kLockToleranceMin_deg = 0.1;
constexpr double kLockToleranceMax_deg = 10.0;
using numeric::kRadPerDeg;
// A probe force sensor bias beyond this is a broken sensor, not a bias.
constexpr double kProbeBiasMax_N = 1e5;

constexpr std::array<ParameterSpec, 4> kParameters = {{
    {"deck_mu", kDeckMuMin, kDeckMuMax, "-", "deck friction coefficient (replaces the scenario's)"},
    {"ship_motion_scale", 0.0, kShipMotionScaleMax, "-", "ship motion level: scales deck roll, pitch, accelerations"},
    {"tail_wheel_lock", 0.0, 1.0, "-", "1: lock lever pulled (the pin engages near castor centre), 0: released"},
    {"tail_wheel_lock_tolerance_deg", kLockToleranceMin_deg, kLockToleranceMax_deg, "deg",
     "how far from castor centre the lock pin still engages"},
}};

constexpr std::array<FaultSpec, 6> kFaults = {{
    {"tire_service_failure", "tire_service answers ignored: the in-process tire model answers (degraded)"},
    {"rsd_axis_x_stuck", "RSD carriage deck-x axis braked whatever it is commanded"},
    {"rsd_axis_y_stuck", "RSD carriage deck-y axis braked whatever it is commanded"},
    {"sensor_castor_frozen", "published castor angle frozen at its value when injected"},
    {"sensor_probe_bias", "value N added to the probe force sensor's body-x reading"},
    {"clear_all", "every fault cleared"},
}};

}  // namespace

const std::array<ParameterSpec, 4>& settable_parameters() { return kParameters; }
const std::array<FaultSpec, 6>& injectable_faults() { return kFaults; }

const char* apply_parameter(std::string_view name, double value, RunConditions& c) {
  if (!std::isfinite(value)) return "SET_PARAMETER: value is not finite";
  if (name == "deck_mu") {
    if (value < kDeckMuMin || value > kDeckMuMax) return "SET_PARAMETER deck_mu: value outside [0.05, 1.5]";
    c.model.deck_mu_set = true;
    c.model.deck_mu = value;
    return nullptr;
  }
  if (name == "ship_motion_scale") {
    if (value < 0.0 || value > kShipMotionScaleMax) return "SET_PARAMETER ship_motion_scale: value outside [0, 3]";
    c.model.deck_motion_scale = value;
    return nullptr;
  }
  if (name == "tail_wheel_lock") {
    if (value != 0.0 && value != 1.0) return "SET_PARAMETER tail_wheel_lock: value must be 0 (release) or 1 (lock)";
    c.tail_wheel_lock.requested = value == 1.0;
    return nullptr;
  }
  if (name == "tail_wheel_lock_tolerance_deg") {
    if (value < kLockToleranceMin_deg || value > kLockToleranceMax_deg) {
      return "SET_PARAMETER tail_wheel_lock_tolerance_deg: value outside [0.1, 10] deg";
    }
    c.tail_wheel_lock.tolerance_deg = value;
    return nullptr;
  }
  return "SET_PARAMETER: unknown parameter (known: deck_mu, ship_motion_scale, tail_wheel_lock, "
         "tail_wheel_lock_tolerance_deg)";
}

bool update_tail_wheel_lock(double castor_rad, RunConditions& c) {
  bool& pinned = c.model.castor_pinned;
  if (!c.tail_wheel_lock.requested) {
    if (!pinned) return false;
    pinned = false;
    return true;
  }
  if (pinned || std::abs(castor_rad) > c.tail_wheel_lock.tolerance_deg * kRadPerDeg) return false;
  pinned = true;
  return true;
}

const char* apply_fault(std::string_view name, double value, double castor_now_rad, RunConditions& c) {
  if (!std::isfinite(value)) return "INJECT_FAULT: value is not finite";
  const bool on = value != 0.0;
  if (name == "tire_service_failure") {
    c.tire_service_failed = on;
  } else if (name == "rsd_axis_x_stuck") {
    c.model.rsd_axis_stuck[0] = on;
  } else if (name == "rsd_axis_y_stuck") {
    c.model.rsd_axis_stuck[1] = on;
  } else if (name == "sensor_castor_frozen") {
    if (on && !c.sensors.castor_frozen) c.sensors.castor_frozen_rad = castor_now_rad;
    c.sensors.castor_frozen = on;
  } else if (name == "sensor_probe_bias") {
    if (std::abs(value) > kProbeBiasMax_N) return "INJECT_FAULT sensor_probe_bias: |value| above 1e5 N";
    c.sensors.probe_bias_N = value;
  } else if (name == "clear_all") {
    c.tire_service_failed = false;
    c.model.rsd_axis_stuck = {false, false};
    c.sensors = SensorFaults{};
  } else {
    return "INJECT_FAULT: unknown fault (known: tire_service_failure, rsd_axis_x_stuck, rsd_axis_y_stuck, "
           "sensor_castor_frozen, sensor_probe_bias, clear_all)";
  }
  return nullptr;
}

void apply_sensor_faults(const SensorFaults& f, msg::VehicleState& vs, msg::RsdState& rs) {
  if (f.castor_frozen) vs.castor_rad(f.castor_frozen_rad);
  if (f.probe_bias_N != 0.0) {
    // The sensor reads along body x; RsdState carries the same force in deck axes.
    vs.probe_fx_N(vs.probe_fx_N() + f.probe_bias_N);
    const double psi = vs.heading_rad();
    rs.drive_fx_N(rs.drive_fx_N() + f.probe_bias_N * std::cos(psi));
    rs.drive_fy_N(rs.drive_fy_N() + f.probe_bias_N * std::sin(psi));
  }
}

}  // namespace deckhand::sim_core::node
