#include "deckhand/realtime/input_limits.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace deckhand::realtime {
namespace {

// The per-message tables that use these ranges (names, units, what happens on a violation)
// are tested with the IDL in tests/transport/translate/message_limits_test.cpp.

TEST(InputLimits, RangesArePhysicallyPlausibleForTheSeahawkOnDeck) {
  // A main wheel at 38 kN and mu 0.9 gives 34 kN: far inside; 1e6 N is a fault.
  EXPECT_DOUBLE_EQ(limits::kTireForceMax_N, 1e6);
  EXPECT_DOUBLE_EQ(limits::kTireMomentMax_Nm, 1e5);
  EXPECT_DOUBLE_EQ(limits::kRsdVelocityCommandMax_mps, 5.0);
  EXPECT_NEAR(limits::kDeckRollMax_rad, 45.0 * 3.14159265358979323846 / 180.0, 1e-15);
  // The RSD speed limit (0.5 m/s, data/vehicles/seahawk_dltv.yaml) is a legal command.
  EXPECT_LT(0.5, limits::kRsdVelocityCommandMax_mps);
}

TEST(InputLimits, EveryRangeIsFiniteAndOpensAroundZeroOrStartsAtZero) {
  for (double max : {limits::kSimTimeMax_s, limits::kTireForceMax_N, limits::kTireMomentMax_Nm,
                     limits::kTireDeflectionMax_m, limits::kTireSlipRatioMax, limits::kTireSlipAngleMax_rad,
                     limits::kTireComputeTimeMax_s, limits::kTireSensitivityMax, limits::kTireTwistMax_rad,
                     limits::kRsdVelocityCommandMax_mps, limits::kCarriagePositionMax_m, limits::kCarriageSpeedMax_mps,
                     limits::kDriveForceMax_N, limits::kDeckRollMax_rad, limits::kDeckPitchMax_rad, limits::kHeaveMax_m,
                     limits::kDeckAngleRateMax_radps, limits::kHeaveAccelMax_mps2, limits::kDeckPositionMax_m,
                     limits::kVehicleSpeedMax_mps, limits::kVehicleYawRateMax_radps, limits::kAngleMax_rad,
                     limits::kCastorRateMax_radps, limits::kContactSpeedMax_mps, limits::kWheelSpinMax_radps,
                     limits::kWheelYawRateMax_radps, limits::kCamberMax_rad, limits::kCamberRateMax_radps,
                     limits::kNormalLoadMax_N, limits::kFrictionMax, limits::kProbeForceMax_N, limits::kFrameDtMax_s,
                     limits::kParameterValueMax}) {
    EXPECT_TRUE(std::isfinite(max) && max > 0.0) << max;
  }
  // A frame is positive and the 1 kHz frame (1 ms) is inside the range.
  EXPECT_GT(limits::kFrameDtMin_s, 0.0);
  EXPECT_LT(limits::kFrameDtMin_s, 1e-3);
  EXPECT_GT(limits::kFrameDtMax_s, 1e-3);
}

}  // namespace
}  // namespace deckhand::realtime
