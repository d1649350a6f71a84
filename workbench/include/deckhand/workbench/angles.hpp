// Circular angle channels (heading, castor, deck roll/pitch: every channel whose dimension in
// measurement.hpp is an angle). Values in degrees. A logger wraps them (castor to (-180, 180]),
// so they are interpolated on the unwrapped angle and compared on the circle: the error of an
// angle is the difference wrapped to (-180, 180].
#pragma once

#include <string_view>
#include <vector>

namespace deckhand::workbench {

// True if `column` (canonical, e.g. "castor_deg") is a channel of angle dimension.
bool is_angle_column(std::string_view column);

// a wrapped to (-180, 180] degrees.
double wrap_deg(double a);

// Unwraps a sampled angle (degrees): each finite value is moved by a multiple of 360 so that it
// lies within 180 of the previous finite value. NaN entries stay NaN and do not break the chain.
std::vector<double> unwrap_deg(std::vector<double> v);

}  // namespace deckhand::workbench
