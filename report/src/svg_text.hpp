// Text in Deckhand's SVG plots: number formatting, pixel values, text width estimates, axis
// titles, dash patterns and tick labels with a common multiplier. Internal to deckhand::report.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "deckhand/report/svg_plot.hpp"

namespace deckhand::report::detail {

// Tick labels share one number of decimals derived from the step. Very large or very
// small ticks are written as mantissas with a common multiplier ("x1e6") that goes into
// the axis title, as in most plotting tools.
struct TickText {
  std::vector<std::string> labels;
  std::string multiplier;  // e.g. " (×1e6)" in UTF-8; empty if none
};

// Fixed-point text with `decimals` digits, trailing zeros (and '.') removed, "-0" -> "0".
std::string fixed_trimmed(double v, int decimals);

// Pixel coordinate text: 2 decimals is 1/100 px, far below what a screen shows.
std::string px(double v);

std::size_t utf8_length(std::string_view s);

double text_width(std::string_view s, double font_px);

std::string axis_title(const Axis& a);

const char* dash_array(LineStyle s);

TickText tick_labels(const std::vector<double>& ticks);

}  // namespace deckhand::report::detail
