// Measurement sidecars (workbench::read_sidecar) for a CSV with every measurement channel of the
// channel catalogue (measurement/channel_catalogue.hpp): refused with a ConfigError naming file,
// line and key, or accepted with inputs that are CSV columns, a positive plausible deck friction
// and positive noise sigmas.
#include <cmath>
#include <string>
#include <vector>

#include "deckhand/config/plausible.hpp"
#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/workbench/measurement.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> kColumns = [] {
    std::vector<std::string> v;
    for (const auto& c : deckhand::measurement::kChannels) {
      if (c.scope == deckhand::measurement::Scope::kMeasured) v.push_back(deckhand::measurement::column_name(c));
    }
    return v;
  }();
  const std::string path = deckhand::fuzz::temp_file("sidecar.yaml", data, size);
  deckhand::fuzz::expect_only<deckhand::workbench::MeasurementError>([&] {
    const auto s = deckhand::workbench::read_sidecar(path, kColumns);
    using deckhand::fuzz::require;
    for (const auto& in : s.inputs) {
      bool known = false;
      for (const auto& c : kColumns) known = known || c == in;
      require(known, "an input that is not a column accepted");
    }
    if (s.deck_mu) require(*s.deck_mu > 0.0 && !deckhand::config::check(deckhand::config::Quantity::kFriction, *s.deck_mu), "deck mu");
    for (const auto& [col, sigma] : s.noise) require(std::isfinite(sigma) && sigma > 0.0, "noise sigma of " + col);
    require(std::isfinite(s.initial.heading_deg) && std::isfinite(s.initial.castor_deg), "initial state");
  });
  return 0;
}
