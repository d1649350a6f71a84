// Checks of command-line values, on the text as typed: numbers are plain decimals
// (config/decimal.hpp: no 'nan', 'inf', hex) within the plausible range of their quantity
// (config/plausible.hpp); effect switches are valid specifications (switch_spec.hpp).
// CLI11's own numeric validators let NaN through (every comparison with NaN is false), so
// every numeric option of the tool uses these instead.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "deckhand/config/plausible.hpp"

namespace deckhand::cli {

// A number within the plausible range of `q`.
CLI::Validator plausible(config::Quantity q);
// Same, and > 0 (for quantities whose range includes 0, e.g. a distance).
CLI::Validator plausible_positive(config::Quantity q);
// 0 (meaning `zero_means`, e.g. "estimated from the residual"), or within the range of `q`.
CLI::Validator plausible_or_zero(config::Quantity q, const std::string& zero_means);

// `text` as a plain decimal within the range of `q`; CLI::ValidationError naming `option`.
double parse_option_number(const std::string& text, const std::string& option, config::Quantity q);
// Same without a range (effect parameters: the effect checks its own bounds).
double parse_option_number(const std::string& text, const std::string& option);

// CLI::ValidationError naming `option` if `spec` is not a valid effect-switch specification.
void check_effect_switches(const std::string& spec, const std::string& option);

}  // namespace deckhand::cli
