#include "deckhand/workbench/angles.hpp"

#include <cmath>

#include "deckhand/workbench/measurement.hpp"

namespace deckhand::workbench {

bool is_angle_column(std::string_view column) {
  for (const auto& info : known_channels()) {
    if (info.dimension == Dimension::Angle && canonical_column(info) == column) return true;
  }
  return false;
}

double wrap_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a <= 0.0) a += 360.0;
  return a - 180.0;
}

std::vector<double> unwrap_deg(std::vector<double> v) {
  bool have = false;
  double prev = 0.0;
  for (double& x : v) {
    if (!std::isfinite(x)) continue;
    if (have) x = prev + wrap_deg(x - prev);
    prev = x;
    have = true;
  }
  return v;
}

}  // namespace deckhand::workbench
