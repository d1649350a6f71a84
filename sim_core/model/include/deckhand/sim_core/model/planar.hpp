// Small planar-geometry helpers for the deck plane. Frames D (deck) and B (body) are both
// x forward, y starboard, z down; a positive angle turns x toward y (clockwise seen from
// above). rotate(v, a) expresses in frame F a vector given in a frame turned by a from F:
// v_D = rotate(v_B, psi), v_B = rotate(v_D, -psi).
#pragma once

#include <cmath>
#include "deckhand/numeric/constants.hpp"

namespace deckhand::sim_core {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }

inline Vec2 rotate(Vec2 v, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// z component of a x b (moment about +z, down: positive clockwise seen from above).
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// omega (about +z) cross r: velocity of a point at r on a body turning at omega.
inline Vec2 omega_cross(double omega_radps, Vec2 r) { return {-omega_radps * r.y, omega_radps * r.x}; }

using numeric::kDegPerRad;
using numeric::kPi;
using numeric::kRadPerDeg;

// Angle wrapped to (-180, 180] degrees.
inline double wrap_deg(double angle_deg) {
  double a = std::fmod(angle_deg, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

}  // namespace deckhand::sim_core
