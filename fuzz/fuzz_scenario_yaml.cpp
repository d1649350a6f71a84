// Scenario files (sim_core::load_scenario_file): refused with a ConfigError naming file,
// line and key, or accepted with a plausible duration and output rate and inputs that are
// finite over the whole run.
#include <cmath>
#include <string>

#include "deckhand/config/plausible.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = deckhand::fuzz::temp_file("scenario.yaml", data, size);
  deckhand::fuzz::expect_only<>([&] {
    const auto sc = deckhand::sim_core::load_scenario_file(path);
    using deckhand::config::Quantity;
    using deckhand::fuzz::require;
    require(!deckhand::config::check(Quantity::kDuration_s, sc.duration_s), "implausible duration accepted");
    require(!deckhand::config::check(Quantity::kRate_Hz, sc.output_rate_hz), "implausible output rate accepted");
    constexpr int kProbes = 16;
    for (int i = 0; i <= kProbes; ++i) {
      const double t = sc.duration_s * i / kProbes;
      const auto in = sc.inputs.evaluate(t);
      require(std::isfinite(in.p_DK_D.x) && std::isfinite(in.p_DK_D.y) && std::isfinite(in.v_DK_D.x) &&
                  std::isfinite(in.v_DK_D.y) && std::isfinite(in.deck_accel_z_mps2) && std::isfinite(in.rsd_cmd_D.x) &&
                  std::isfinite(in.rsd_cmd_D.y) && std::isfinite(in.deck_roll_rad) && std::isfinite(in.deck_pitch_rad) &&
                  std::isfinite(in.mu) && std::isfinite(in.brake_left_Nm) && std::isfinite(in.brake_right_Nm),
              "an accepted scenario has a non-finite input at t = " + std::to_string(t));
    }
  });
  return 0;
}
