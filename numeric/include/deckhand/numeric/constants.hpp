// Angle constants shared by every folder: pi and the degree/radian factors (exact double
// values of the decimal literals; M_PI is not standard C++).
#pragma once

namespace deckhand::numeric {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = 0.5 * kPi;
constexpr double kDegPerRad = 180.0 / kPi;  // deg = rad * kDegPerRad
constexpr double kRadPerDeg = kPi / 180.0;  // rad = deg * kRadPerDeg

}  // namespace deckhand::numeric
