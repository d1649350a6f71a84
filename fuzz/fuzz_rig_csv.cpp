// Tire-rig CSV files (tire_fit::parse_rig_csv): refused with a RigDataError naming file,
// line and column, or accepted with at least one point, finite non-negative loads and
// finite slips and measured values.
#include <cmath>
#include <sstream>
#include <string>

#include "deckhand/tire_fit/rig_data.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  deckhand::fuzz::expect_only<deckhand::tire_fit::RigDataError>([&] {
    std::istringstream in(text);
    const auto rig = deckhand::tire_fit::parse_rig_csv(in, "fuzz_rig.csv");
    using deckhand::fuzz::require;
    require(!rig.points.empty(), "no points accepted");
    for (const auto& p : rig.points) {
      require(std::isfinite(p.fz_N) && p.fz_N >= 0.0, "load");
      require(std::isfinite(p.alpha_rad) && std::isfinite(p.gamma_rad) && std::isfinite(p.kappa) &&
                  std::isfinite(p.phi_per_m),
              "slip");
      require(std::isfinite(p.fx_N) && std::isfinite(p.fy_N) && std::isfinite(p.mz_Nm), "measured value");
    }
  });
  return 0;
}
