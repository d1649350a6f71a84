// Circular angle channels (heading, castor, deck roll/pitch: every channel the channel catalogue,
// measurement/channel_catalogue.hpp, marks as an angle on the circle). Values in degrees. A logger wraps them (castor to (-180, 180]),
// so they are interpolated on the unwrapped angle and compared on the circle. The measured
// series is unwrapped in time and moved by whole turns onto the model's branch (the median
// difference within (-180, 180]); the error is the difference to that. Sample by sample this
// is the difference wrapped to (-180, 180] while model and measurement stay within half a turn,
// and beyond that it stays continuous (a castor that swung the other way round is 190 deg off,
// not -170): a fit sees a smooth cost, not one folded at every half turn.
#pragma once

#include <string_view>
#include <vector>

namespace deckhand::workbench {

// True if `column` (canonical, e.g. "castor_deg") is a circular channel of the catalogue.
bool is_angle_column(std::string_view column);

// a wrapped to (-180, 180] degrees.
double wrap_deg(double a);

// Unwraps a sampled angle (degrees): each finite value is moved by a multiple of 360 so that it
// lies within 180 of the previous finite value. NaN entries stay NaN and do not break the chain.
std::vector<double> unwrap_deg(std::vector<double> v);

// The measured angle unwrapped and moved by whole turns onto the branch of `model` (same
// samples; NaN where measured is NaN). Throws std::invalid_argument if the lengths differ.
std::vector<double> align_angle_deg(const std::vector<double>& measured, const std::vector<double>& model);

}  // namespace deckhand::workbench
