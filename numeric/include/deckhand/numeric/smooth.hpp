// C1-continuous steps used wherever a model must switch without a jump in value or slope
// (rolling direction at standstill, transient loading/unloading). Pure inline functions.
#pragma once

#include <algorithm>

namespace deckhand::numeric {

// Hermite smoothstep: 0 for x <= 0, 1 for x >= 1, 3c^2 - 2c^3 in between (c = x clamped);
// zero slope at both ends.
inline double smoothstep(double x) {
  const double c = std::clamp(x, 0.0, 1.0);
  return c * c * (3.0 - 2.0 * c);
}

// C1 sign: -1 for v <= -width, +1 for v >= width, the cubic x (3 - x^2) / 2 (x = v / width) in
// between; slope 1.5 / width at 0. width > 0. Used as the rolling-direction factor of a tire
// whose trail or caster reverses with the sign of the contact speed.
inline double smooth_sign(double v, double width) {
  const double x = std::clamp(v / width, -1.0, 1.0);
  return 0.5 * x * (3.0 - x * x);
}

}  // namespace deckhand::numeric
