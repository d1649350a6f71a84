#include "cli/option_checks.hpp"

#include "deckhand/config/decimal.hpp"
#include "deckhand/sim_core/effects/switch_spec.hpp"

namespace deckhand::cli {
namespace {

// "" if `text` is a plain decimal within `q` (and > 0 if asked), else why not.
std::string problem(const std::string& text, config::Quantity q, bool positive) {
  double v = 0.0;
  switch (config::parse_decimal(text, v)) {
    case config::DecimalStatus::kOk: break;
    case config::DecimalStatus::kOutOfRange: return "'" + text + "' is beyond the range of a double";
    case config::DecimalStatus::kNotANumber:
      return "'" + text + "' is not a " + (text.find_first_of("nNiI") != std::string::npos ? "finite number" : "number");
  }
  if (const auto bad = config::check(q, v)) return config::describe(*bad);
  if (positive && !(v > 0.0)) return "'" + text + "' must be positive";
  return "";
}

}  // namespace

CLI::Validator plausible(config::Quantity q) {
  return CLI::Validator([q](std::string& s) { return problem(s, q, false); },
                        "NUMBER in " + config::range_text(q), "plausible");
}

CLI::Validator plausible_positive(config::Quantity q) {
  return CLI::Validator([q](std::string& s) { return problem(s, q, true); },
                        "NUMBER > 0 in " + config::range_text(q), "plausible_positive");
}

CLI::Validator plausible_or_zero(config::Quantity q, const std::string& zero_means) {
  return CLI::Validator(
      [q](std::string& s) {
        double v = 0.0;
        if (config::parse_decimal(s, v) == config::DecimalStatus::kOk && v == 0.0) return std::string();
        return problem(s, q, false);
      },
      "0 (" + zero_means + ") or NUMBER in " + config::range_text(q), "plausible_or_zero");
}

double parse_option_number(const std::string& text, const std::string& option, config::Quantity q) {
  const std::string why = problem(text, q, false);
  if (!why.empty()) throw CLI::ValidationError(option, why);
  double v = 0.0;
  config::parse_decimal(text, v);
  return v;
}

double parse_option_number(const std::string& text, const std::string& option) {
  double v = 0.0;
  switch (config::parse_decimal(text, v)) {
    case config::DecimalStatus::kOk: return v;
    case config::DecimalStatus::kOutOfRange: throw CLI::ValidationError(option, "'" + text + "' is beyond the range of a double");
    case config::DecimalStatus::kNotANumber: break;
  }
  throw CLI::ValidationError(option, "'" + text + "' is not a number");
}

void check_effect_switches(const std::string& spec, const std::string& option) {
  if (const auto bad = sim_core::switch_spec_problem(spec)) throw CLI::ValidationError(option, *bad);
}

}  // namespace deckhand::cli
