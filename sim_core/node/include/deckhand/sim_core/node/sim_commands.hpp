// What SimControl SET_PARAMETER and INJECT_FAULT change on a running sim_core
// (docs/dds_contract.md, "SimControl"): the catalogue of settable parameters and injectable
// faults, each with its allowed values, and the pure functions that apply one command.
//
// SET_PARAMETER  argument = parameter name, value in its range:
//   deck_mu            deck friction coefficient (replaces the scenario's; wet deck ~0.3)
//   ship_motion_scale  ship motion level: scales deck roll, pitch and accelerations (0 = calm)
//   tail_wheel_lock    1 pulls the tail-wheel lock lever, 0 releases it. The pin engages at the
//                      first frame boundary where |castor| <= tail_wheel_lock_tolerance_deg (a
//                      spring-loaded pin drops into its hole only when the castor comes round to
//                      centre); engaged, the castor stays at its angle to the body (model
//                      ConditionOverride::castor_pinned). Kept over RESET and LOAD_SCENARIO.
//   tail_wheel_lock_tolerance_deg  how far from centre the pin still drops in, deg (default 2)
// INJECT_FAULT   argument = fault name; value 0 clears it, non-zero injects it:
//   tire_service_failure  the core takes no tire_service answer: the in-process model answers,
//                         VehicleState and Health say degraded (as when the service is lost)
//   rsd_axis_x_stuck      the carriage's deck-x axis is braked whatever it is commanded
//   rsd_axis_y_stuck      the same for deck y
//   sensor_castor_frozen  VehicleState.castor_rad stays at its value when injected
//   sensor_probe_bias     value N is added to the probe force sensor's body-x reading
//                         (VehicleState.probe_fx_N; RsdState drive_f* in deck axes); 0 clears
//   clear_all             every fault cleared (parameters stay)
// Sensor faults change only what is published for controllers and displays, never the
// wheel kinematics the tire side computes from, nor the physics.
// Applying is allocation-free (the frame thread calls it); a refusal returns a static text.
#pragma once

#include <array>
#include <string_view>

#include "deckhand_idl/deckhand.h"
#include "deckhand/sim_core/model/helicopter_model.hpp"

namespace deckhand::sim_core::node {

struct ParameterSpec {
  std::string_view name;
  double min;
  double max;
  std::string_view unit;
  std::string_view what;
};

struct FaultSpec {
  std::string_view name;
  std::string_view what;
};

const std::array<ParameterSpec, 4>& settable_parameters();
const std::array<FaultSpec, 6>& injectable_faults();

struct SensorFaults {
  bool castor_frozen = false;
  double castor_frozen_rad = 0.0;
  double probe_bias_N = 0.0;
};

// The tail-wheel lock lever and its pin (see tail_wheel_lock above).
struct TailWheelLock {
  static constexpr double kDefaultTolerance_deg = 2.0;
  bool requested = false;             // the lever: pin engages when the castor is near centre
  double tolerance_deg = kDefaultTolerance_deg;
};

// Everything SimControl has set on the run (kept over RESET and LOAD_SCENARIO).
struct RunConditions {
  ConditionOverride model;            // physics: deck friction, motion level, stuck axes, lock pin
  bool tire_service_failed = false;
  SensorFaults sensors;
  TailWheelLock tail_wheel_lock;
};

// nullptr when applied; otherwise why the command was refused (conditions unchanged).
const char* apply_parameter(std::string_view name, double value, RunConditions& c);
// castor_now_rad: the castor angle when the command arrives (what a frozen sensor keeps).
const char* apply_fault(std::string_view name, double value, double castor_now_rad, RunConditions& c);

// At a frame boundary: engages the lock pin when it is requested and |castor_rad| is within the
// tolerance, releases it when the lever is released. Returns whether model.castor_pinned changed
// (the caller then hands the conditions to the session).
bool update_tail_wheel_lock(double castor_rad, RunConditions& c);

// The sensor faults on the samples about to be published (wheel kinematics untouched).
void apply_sensor_faults(const SensorFaults& f, msg::VehicleState& vs, msg::RsdState& rs);

}  // namespace deckhand::sim_core::node
