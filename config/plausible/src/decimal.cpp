#include "deckhand/config/decimal.hpp"

#include <charconv>
#include <cmath>

namespace deckhand::config {

DecimalStatus parse_decimal(std::string_view text, double& out) noexcept {
  std::size_t i = 0;
  const std::size_t n = text.size();
  const auto digit = [&](std::size_t k) { return k < n && text[k] >= '0' && text[k] <= '9'; };
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  const std::size_t mantissa = i;
  bool digits = false;
  while (digit(i)) { ++i; digits = true; }
  if (i < n && text[i] == '.') {
    ++i;
    while (digit(i)) { ++i; digits = true; }
  }
  if (!digits) return DecimalStatus::kNotANumber;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digit(i)) return DecimalStatus::kNotANumber;
    while (digit(i)) ++i;
  }
  if (i != n) return DecimalStatus::kNotANumber;
  // Grammar checked: from_chars (no leading '+') does the conversion.
  const char* first = text.data() + (mantissa > 0 && text[0] == '+' ? 1 : 0);
  const auto res = std::from_chars(first, text.data() + n, out);
  if (res.ec == std::errc::result_out_of_range || !std::isfinite(out)) return DecimalStatus::kOutOfRange;
  if (res.ec != std::errc() || res.ptr != text.data() + n) return DecimalStatus::kNotANumber;
  return DecimalStatus::kOk;
}

}  // namespace deckhand::config
