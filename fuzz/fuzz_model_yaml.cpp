// Model configuration files (workbench::parse_model_file, `--model`): refused with a
// ConfigError naming file, line and key, or accepted with a valid effect specification
// and plausible deck friction and tolerances.
#include <cmath>
#include <string>

#include "deckhand/config/plausible.hpp"
#include "deckhand/sim_core/effects/switch_spec.hpp"
#include "deckhand/workbench/model_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  deckhand::fuzz::expect_only<>([&] {
    const auto m = deckhand::workbench::parse_model_file(text, "fuzz_model.yaml");
    using deckhand::config::Quantity;
    using deckhand::fuzz::require;
    require(!deckhand::sim_core::switch_spec_problem(m.setup.effects), "an invalid effect specification accepted");
    if (m.setup.deck_mu) require(!deckhand::config::check(Quantity::kFriction, *m.setup.deck_mu), "deck mu");
    require(!deckhand::config::check(Quantity::kTolerance, m.runner.integrator.rtol), "rtol");
    for (const auto& [e, p, v] : m.setup.effect_parameters) require(std::isfinite(v), "effect parameter not finite");
  });
  return 0;
}
