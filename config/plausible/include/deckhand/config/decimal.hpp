// Strict parsing of a number written in a file or on the command line: an optional sign,
// digits with an optional point, an optional exponent, nothing else. No 'nan', 'inf',
// 'infinity', hexadecimal ('0x1p3') or trailing text, all of which strtod and from_chars
// would take; a value beyond the range of a double is refused too. No allocation.
#pragma once

#include <string_view>

namespace deckhand::config {

enum class DecimalStatus { kOk, kNotANumber, kOutOfRange };

// Parses all of `text` (already trimmed) into `out`.
DecimalStatus parse_decimal(std::string_view text, double& out) noexcept;

}  // namespace deckhand::config
