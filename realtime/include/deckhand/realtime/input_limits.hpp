// Plausible ranges of every input topic (idl/deckhand.idl), in one place: the limits
// InputGuard checks incoming samples against, and the field tables (order = the array a
// translator fills). A value outside these is not physics but a fault (a rogue or broken
// publisher): the sample is rejected. Ranges are generous on purpose (several times what
// the Seahawk on a ship deck can reach, data/vehicles/seahawk_dltv.yaml) so no real state
// is ever refused. SI units, in the names; angles in rad on the wire (the _deg constants
// are for reading). Field names are the IDL member paths.
//
// Layout of each table (a translator writes values[i] for entry i):
//   TireForces:   0 stamp.sim_time_s, then per wheel w (0 left main, 1 right main, 2 tail)
//                 1 + 7 w + {fx_N, fy_N, mz_Nm, deflection_x_m, deflection_y_m,
//                 kappa_transient, alpha_transient_rad}, 22 compute_time_s   (23 fields)
//   RsdCommand:   stamp.sim_time_s, carriage_vx_cmd_mps, carriage_vy_cmd_mps  (hold: bool, not checked)
//   ShipMotion:   stamp.sim_time_s, roll_rad, pitch_rad, heave_m, roll_rate_radps,
//                 pitch_rate_radps, heave_accel_mps2
//   SimControl:   value (unstamped; command and argument are checked by the consumer)
//   VehicleState: 0 stamp.sim_time_s, 1 x_m, y_m, heading_rad, vx_mps, vy_mps,
//                 yaw_rate_radps, castor_rad, 8 castor_rate_radps, then per wheel w
//                 9 + 8 w + {vcx_mps, vcy_mps, spin_radps, yaw_rate_radps, camber_rad,
//                 camber_rate_radps, fz_N, mu}, 33 claw_x_m, claw_y_m, probe_fx_N,
//                 probe_fy_N, deck_roll_rad, 38 deck_pitch_rad               (39 fields)
//   RsdState:     stamp.sim_time_s, carriage_x_m, carriage_y_m, carriage_vx_mps,
//                 carriage_vy_mps, drive_fx_N, drive_fy_N
// The k*Stamp rules are the suggested stamp checks for each consumer (input_guard.hpp).
#pragma once

#include <cstddef>

#include "deckhand/realtime/input_guard.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::realtime::limits {

using numeric::kRadPerDeg;

// Common
constexpr double kSimTimeMax_s = 1.0e7;                  // about 115 days of simulation
// Tire answers
constexpr double kTireForceMax_N = 1.0e6;                // |Fx|, |Fy| (Seahawk main wheel: Fz 38 kN, mu 0.9)
constexpr double kTireMomentMax_Nm = 1.0e5;              // |Mz|
constexpr double kTireDeflectionMax_m = 0.5;
constexpr double kTireSlipRatioMax = 10.0;               // |kappa| (dimensionless)
constexpr double kTireSlipAngleMax_rad = 90.0 * kRadPerDeg;
constexpr double kTireComputeTimeMax_s = 1.0;
// RSD
constexpr double kRsdVelocityCommandMax_mps = 5.0;       // ten times the carriage speed limit
constexpr double kCarriagePositionMax_m = 1000.0;        // deck frame
constexpr double kCarriageSpeedMax_mps = 5.0;
constexpr double kDriveForceMax_N = 1.0e6;
// Ship motion
constexpr double kDeckRollMax_deg = 45.0;
constexpr double kDeckRollMax_rad = kDeckRollMax_deg * kRadPerDeg;
constexpr double kDeckPitchMax_deg = 30.0;
constexpr double kDeckPitchMax_rad = kDeckPitchMax_deg * kRadPerDeg;
constexpr double kHeaveMax_m = 20.0;
constexpr double kDeckAngleRateMax_radps = 2.0;
constexpr double kHeaveAccelMax_mps2 = 30.0;             // about 3 g
// Vehicle state
constexpr double kDeckPositionMax_m = 1000.0;            // any point of any deck, deck frame
constexpr double kVehicleSpeedMax_mps = 20.0;
constexpr double kVehicleYawRateMax_radps = 10.0;
constexpr double kAngleMax_rad = 100.0;                  // heading / castor, wrapped or not
constexpr double kCastorRateMax_radps = 100.0;
constexpr double kContactSpeedMax_mps = 50.0;
constexpr double kWheelSpinMax_radps = 1000.0;
constexpr double kWheelYawRateMax_radps = 100.0;
constexpr double kCamberMax_rad = 0.5;
constexpr double kCamberRateMax_radps = 10.0;
constexpr double kNormalLoadMax_N = 1.0e6;               // Fz in [0, this]
constexpr double kFrictionMax = 2.0;                     // mu in [0, this]
constexpr double kProbeForceMax_N = 1.0e6;               // claw-probe spring 2e6 N/m: 0.5 m
// Simulation control
constexpr double kParameterValueMax = 1.0e12;            // SimControl.value, any unit

inline constexpr FieldRange kTireForcesFields[] = {
    {"stamp.sim_time_s", 0.0, kSimTimeMax_s},
    {"wheels[0].fx_N", -kTireForceMax_N, kTireForceMax_N},
    {"wheels[0].fy_N", -kTireForceMax_N, kTireForceMax_N},
    {"wheels[0].mz_Nm", -kTireMomentMax_Nm, kTireMomentMax_Nm},
    {"wheels[0].deflection_x_m", -kTireDeflectionMax_m, kTireDeflectionMax_m},
    {"wheels[0].deflection_y_m", -kTireDeflectionMax_m, kTireDeflectionMax_m},
    {"wheels[0].kappa_transient", -kTireSlipRatioMax, kTireSlipRatioMax},
    {"wheels[0].alpha_transient_rad", -kTireSlipAngleMax_rad, kTireSlipAngleMax_rad},
    {"wheels[1].fx_N", -kTireForceMax_N, kTireForceMax_N},
    {"wheels[1].fy_N", -kTireForceMax_N, kTireForceMax_N},
    {"wheels[1].mz_Nm", -kTireMomentMax_Nm, kTireMomentMax_Nm},
    {"wheels[1].deflection_x_m", -kTireDeflectionMax_m, kTireDeflectionMax_m},
    {"wheels[1].deflection_y_m", -kTireDeflectionMax_m, kTireDeflectionMax_m},
    {"wheels[1].kappa_transient", -kTireSlipRatioMax, kTireSlipRatioMax},
    {"wheels[1].alpha_transient_rad", -kTireSlipAngleMax_rad, kTireSlipAngleMax_rad},
    {"wheels[2].fx_N", -kTireForceMax_N, kTireForceMax_N},
    {"wheels[2].fy_N", -kTireForceMax_N, kTireForceMax_N},
    {"wheels[2].mz_Nm", -kTireMomentMax_Nm, kTireMomentMax_Nm},
    {"wheels[2].deflection_x_m", -kTireDeflectionMax_m, kTireDeflectionMax_m},
    {"wheels[2].deflection_y_m", -kTireDeflectionMax_m, kTireDeflectionMax_m},
    {"wheels[2].kappa_transient", -kTireSlipRatioMax, kTireSlipRatioMax},
    {"wheels[2].alpha_transient_rad", -kTireSlipAngleMax_rad, kTireSlipAngleMax_rad},
    {"compute_time_s", 0.0, kTireComputeTimeMax_s},
};
inline constexpr FieldRange kRsdCommandFields[] = {
    {"stamp.sim_time_s", 0.0, kSimTimeMax_s},
    {"carriage_vx_cmd_mps", -kRsdVelocityCommandMax_mps, kRsdVelocityCommandMax_mps},
    {"carriage_vy_cmd_mps", -kRsdVelocityCommandMax_mps, kRsdVelocityCommandMax_mps},
};
inline constexpr FieldRange kShipMotionFields[] = {
    {"stamp.sim_time_s", 0.0, kSimTimeMax_s},
    {"roll_rad", -kDeckRollMax_rad, kDeckRollMax_rad},
    {"pitch_rad", -kDeckPitchMax_rad, kDeckPitchMax_rad},
    {"heave_m", -kHeaveMax_m, kHeaveMax_m},
    {"roll_rate_radps", -kDeckAngleRateMax_radps, kDeckAngleRateMax_radps},
    {"pitch_rate_radps", -kDeckAngleRateMax_radps, kDeckAngleRateMax_radps},
    {"heave_accel_mps2", -kHeaveAccelMax_mps2, kHeaveAccelMax_mps2},
};
inline constexpr FieldRange kSimControlFields[] = {
    {"value", -kParameterValueMax, kParameterValueMax},
};
inline constexpr FieldRange kVehicleStateFields[] = {
    {"stamp.sim_time_s", 0.0, kSimTimeMax_s},
    {"x_m", -kDeckPositionMax_m, kDeckPositionMax_m},
    {"y_m", -kDeckPositionMax_m, kDeckPositionMax_m},
    {"heading_rad", -kAngleMax_rad, kAngleMax_rad},
    {"vx_mps", -kVehicleSpeedMax_mps, kVehicleSpeedMax_mps},
    {"vy_mps", -kVehicleSpeedMax_mps, kVehicleSpeedMax_mps},
    {"yaw_rate_radps", -kVehicleYawRateMax_radps, kVehicleYawRateMax_radps},
    {"castor_rad", -kAngleMax_rad, kAngleMax_rad},
    {"castor_rate_radps", -kCastorRateMax_radps, kCastorRateMax_radps},
    {"wheels[0].vcx_mps", -kContactSpeedMax_mps, kContactSpeedMax_mps},
    {"wheels[0].vcy_mps", -kContactSpeedMax_mps, kContactSpeedMax_mps},
    {"wheels[0].spin_radps", -kWheelSpinMax_radps, kWheelSpinMax_radps},
    {"wheels[0].yaw_rate_radps", -kWheelYawRateMax_radps, kWheelYawRateMax_radps},
    {"wheels[0].camber_rad", -kCamberMax_rad, kCamberMax_rad},
    {"wheels[0].camber_rate_radps", -kCamberRateMax_radps, kCamberRateMax_radps},
    {"wheels[0].fz_N", 0.0, kNormalLoadMax_N},
    {"wheels[0].mu", 0.0, kFrictionMax},
    {"wheels[1].vcx_mps", -kContactSpeedMax_mps, kContactSpeedMax_mps},
    {"wheels[1].vcy_mps", -kContactSpeedMax_mps, kContactSpeedMax_mps},
    {"wheels[1].spin_radps", -kWheelSpinMax_radps, kWheelSpinMax_radps},
    {"wheels[1].yaw_rate_radps", -kWheelYawRateMax_radps, kWheelYawRateMax_radps},
    {"wheels[1].camber_rad", -kCamberMax_rad, kCamberMax_rad},
    {"wheels[1].camber_rate_radps", -kCamberRateMax_radps, kCamberRateMax_radps},
    {"wheels[1].fz_N", 0.0, kNormalLoadMax_N},
    {"wheels[1].mu", 0.0, kFrictionMax},
    {"wheels[2].vcx_mps", -kContactSpeedMax_mps, kContactSpeedMax_mps},
    {"wheels[2].vcy_mps", -kContactSpeedMax_mps, kContactSpeedMax_mps},
    {"wheels[2].spin_radps", -kWheelSpinMax_radps, kWheelSpinMax_radps},
    {"wheels[2].yaw_rate_radps", -kWheelYawRateMax_radps, kWheelYawRateMax_radps},
    {"wheels[2].camber_rad", -kCamberMax_rad, kCamberMax_rad},
    {"wheels[2].camber_rate_radps", -kCamberRateMax_radps, kCamberRateMax_radps},
    {"wheels[2].fz_N", 0.0, kNormalLoadMax_N},
    {"wheels[2].mu", 0.0, kFrictionMax},
    {"claw_x_m", -kDeckPositionMax_m, kDeckPositionMax_m},
    {"claw_y_m", -kDeckPositionMax_m, kDeckPositionMax_m},
    {"probe_fx_N", -kProbeForceMax_N, kProbeForceMax_N},
    {"probe_fy_N", -kProbeForceMax_N, kProbeForceMax_N},
    {"deck_roll_rad", -kDeckRollMax_rad, kDeckRollMax_rad},
    {"deck_pitch_rad", -kDeckPitchMax_rad, kDeckPitchMax_rad},
};
inline constexpr FieldRange kRsdStateFields[] = {
    {"stamp.sim_time_s", 0.0, kSimTimeMax_s},
    {"carriage_x_m", -kCarriagePositionMax_m, kCarriagePositionMax_m},
    {"carriage_y_m", -kCarriagePositionMax_m, kCarriagePositionMax_m},
    {"carriage_vx_mps", -kCarriageSpeedMax_mps, kCarriageSpeedMax_mps},
    {"carriage_vy_mps", -kCarriageSpeedMax_mps, kCarriageSpeedMax_mps},
    {"drive_fx_N", -kDriveForceMax_N, kDriveForceMax_N},
    {"drive_fy_N", -kDriveForceMax_N, kDriveForceMax_N},
};

template <std::size_t N>
constexpr FieldTable table(const FieldRange (&fields)[N]) {
  return FieldTable{fields, N};
}

// Index helpers for the translators (see the layout above).
namespace tire_forces {
constexpr std::size_t kFieldsPerWheel = 7;
constexpr std::size_t kSimTime = 0;
constexpr std::size_t wheel(std::size_t w, std::size_t k) { return 1 + kFieldsPerWheel * w + k; }
enum WheelField : std::size_t { kFx, kFy, kMz, kDeflectionX, kDeflectionY, kKappa, kAlpha };
constexpr std::size_t kComputeTime = 22;
constexpr std::size_t kCount = 23;
}  // namespace tire_forces
namespace vehicle_state {
constexpr std::size_t kFieldsPerWheel = 8;
enum Field : std::size_t { kSimTime, kX, kY, kHeading, kVx, kVy, kYawRate, kCastor, kCastorRate };
constexpr std::size_t wheel(std::size_t w, std::size_t k) { return 9 + kFieldsPerWheel * w + k; }
enum WheelField : std::size_t { kVcx, kVcy, kSpin, kWheelYawRate, kCamber, kCamberRate, kFz, kMu };
enum Tail : std::size_t { kClawX = 33, kClawY, kProbeFx, kProbeFy, kDeckRoll, kDeckPitch, kCount };
}  // namespace vehicle_state

// Suggested stamp rules (steps are simulation steps):
// sim_core (reference: its frame step): a tire answer answers the current frame's step, or
// the previous one at worst; an RSD command older than one second (1000 steps at 1 kHz)
// is stale; neither can come from the future;
constexpr StampRule kTireForcesStamp{true, true, 1, 0, StampReference::kNow};
constexpr StampRule kRsdCommandStamp{true, true, 1000, 0, StampReference::kNow};
// ship motion (external source) and the states followed by tire_service / rsd_controller
// (reference: the last accepted step): in order, at most 10 s (at 1 kHz) ahead of the last
// accepted sample;
constexpr StampRule kShipMotionStamp{true, true, StampRule::kAny, 10000, StampReference::kLastAccepted};
constexpr StampRule kVehicleStateStamp{true, true, StampRule::kAny, 10000, StampReference::kLastAccepted};
constexpr StampRule kRsdStateStamp{true, true, StampRule::kAny, 10000, StampReference::kLastAccepted};
// SimControl has no stamp.
constexpr StampRule kSimControlStamp{false, false, StampRule::kAny, StampRule::kAny, StampReference::kNow};

}  // namespace deckhand::realtime::limits
