#include "deckhand/workbench/angles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deckhand/measurement/channel_catalogue.hpp"

namespace deckhand::workbench {

bool is_angle_column(std::string_view column) {
  const measurement::Channel* c = measurement::find_column(column);
  return c != nullptr && measurement::is_circular(*c);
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

std::vector<double> align_angle_deg(const std::vector<double>& measured, const std::vector<double>& model) {
  if (measured.size() != model.size()) throw std::invalid_argument("align_angle_deg: length mismatch");
  std::vector<double> out = unwrap_deg(measured);
  std::vector<double> d;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (std::isfinite(out[i]) && std::isfinite(model[i])) d.push_back(model[i] - out[i]);
  }
  if (d.empty()) return out;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  const double turns = std::round((d[d.size() / 2] - wrap_deg(d[d.size() / 2])) / 360.0);
  for (double& v : out) v += 360.0 * turns;
  return out;
}

}  // namespace deckhand::workbench
