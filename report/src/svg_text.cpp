#include "svg_text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "svg_style.hpp"

namespace deckhand::report {
namespace detail {

std::string fixed_trimmed(double v, int decimals) {
  std::array<char, 64> buf{};
  auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed,
                           decimals);
  if (res.ec != std::errc()) return "0";
  std::string s(buf.data(), res.ptr);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0" || s.empty()) s = "0";
  return s;
}

std::string px(double v) {
  constexpr int kPixelDecimals = 2;
  return fixed_trimmed(std::clamp(v, -kPixelClamp_px, kPixelClamp_px), kPixelDecimals);
}

std::size_t utf8_length(std::string_view s) {
  std::size_t n = 0;
  for (char c : s) {
    if ((static_cast<unsigned char>(c) & 0xC0U) != 0x80U) ++n;
  }
  return n;
}

double text_width(std::string_view s, double font_px) {
  return static_cast<double>(utf8_length(s)) * kCharWidthEm * font_px;
}

std::string axis_title(const Axis& a) {
  if (a.unit.empty()) return a.label;
  if (a.label.empty()) return "[" + a.unit + "]";
  return a.label + " [" + a.unit + "]";
}

const char* dash_array(LineStyle s) {
  switch (s) {
    case LineStyle::Dashed: return "6 4";
    case LineStyle::Dotted: return "1.5 3";
    default: return nullptr;
  }
}

TickText tick_labels(const std::vector<double>& ticks) {
  TickText out;
  if (ticks.empty()) return out;
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  double max_abs = 0.0;
  for (double t : ticks) max_abs = std::max(max_abs, std::fabs(t));
  constexpr double kSciAbove = 1e6;
  constexpr double kSciStepBelow = 1e-4;
  const bool scientific = max_abs >= kSciAbove || (step > 0.0 && step < kSciStepBelow);
  double scale = 1.0;
  if (scientific && max_abs > 0.0) {
    const int e = static_cast<int>(std::floor(std::log10(max_abs)));
    scale = std::pow(10.0, e);
    out.multiplier = " (\xC3\x97" "1e" + std::to_string(e) + ")";
  }
  const double s = step / scale;
  const int decimals =
      s > 0.0 ? std::max(0, static_cast<int>(std::ceil(-std::log10(s) - kTickEps))) : 0;
  for (double t : ticks) out.labels.push_back(fixed_trimmed(t / scale, decimals));
  return out;
}

}  // namespace detail

using namespace detail;

double nice_step(double lo, double hi, int target_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return 0.0;
  const double raw = (hi - lo) / static_cast<double>(std::max(1, target_count));
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  // Thresholds at the geometric means of neighbouring steps (sqrt(2), sqrt(10), sqrt(50)).
  double mult = 10.0;
  if (norm < 1.4142135623730951) {
    mult = 1.0;
  } else if (norm < 3.1622776601683795) {
    mult = 2.0;
  } else if (norm < 7.0710678118654755) {
    mult = 5.0;
  }
  return mult * mag;
}

std::vector<double> nice_ticks(double lo, double hi, int target_count) {
  std::vector<double> ticks;
  const double step = nice_step(lo, hi, target_count);
  if (!(step > 0.0)) return ticks;
  const double k0 = std::ceil(lo / step - kTickEps);
  const double k1 = std::floor(hi / step + kTickEps);
  constexpr double kMaxTicks = 1000.0;  // guards against absurd target counts
  if (k1 - k0 > kMaxTicks) return ticks;
  for (double k = k0; k <= k1; k += 1.0) {
    double v = k * step;
    if (std::fabs(v) < step * kTickEps) v = 0.0;
    ticks.push_back(v);
  }
  return ticks;
}

std::string format_number(double value, int significant) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return "0";
  const int sig = std::max(1, significant);
  const double a = std::fabs(value);
  constexpr double kFixedLow = 1e-4;
  constexpr double kFixedHigh = 1e6;
  if (a >= kFixedLow && a < kFixedHigh) {
    const int exponent = static_cast<int>(std::floor(std::log10(a)));
    const int decimals = std::max(0, sig - 1 - exponent);
    return fixed_trimmed(value, decimals);
  }
  std::array<char, 64> buf{};
  auto res = std::to_chars(buf.data(), buf.data() + buf.size(), value,
                           std::chars_format::scientific, sig - 1);
  std::string s(buf.data(), res.ptr);
  const auto e = s.find('e');
  std::string mant = s.substr(0, e);
  const std::string exp = s.substr(e);
  if (mant.find('.') != std::string::npos) {
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  return mant + exp;
}

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace deckhand::report
