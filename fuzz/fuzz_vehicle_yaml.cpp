// Vehicle files (sim_core::load_vehicle_file): refused with a ConfigError naming file,
// line and key, or accepted with finite positive masses and inertias. The input is
// written to <tmp>/vehicles/vehicle.yaml next to a tires/ folder linking the shipped tire
// files, so that the shipped vehicle's relative tire paths resolve.
#include <cmath>
#include <filesystem>
#include <string>

#include "deckhand/sim_core/io/vehicle_file.hpp"
#include "fuzz_support.hpp"

namespace {

std::string vehicle_path(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path file = deckhand::fuzz::temp_file("vehicle.yaml", data, size);
  const fs::path root = fs::path(file).parent_path();
  const fs::path vehicles = root / "vehicles";
  const fs::path tires = root / "tires";
  static bool prepared = false;
  if (!prepared) {
    fs::create_directories(vehicles);
    fs::create_directories(tires);
    std::error_code ec;
    for (const char* t : {"seahawk_main.yaml", "seahawk_tail.yaml", "seahawk_main.tir", "seahawk_tail.tir"}) {
      fs::create_symlink(fs::path(DECKHAND_SOURCE_DIR) / "data" / "tires" / t, tires / t, ec);
    }
    prepared = true;
  }
  const fs::path target = vehicles / "vehicle.yaml";
  fs::rename(file, target);
  return target.string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vehicle_path(data, size);
  deckhand::fuzz::expect_only<>([&] {
    const auto v = deckhand::sim_core::load_vehicle_file(path);
    using deckhand::fuzz::require;
    require(std::isfinite(v.mass_kg) && v.mass_kg > 0.0, "mass not finite positive");
    require(std::isfinite(v.yaw_inertia_kgm2) && v.yaw_inertia_kgm2 > 0.0, "yaw inertia not finite positive");
    require(std::isfinite(v.claw_probe.stiffness_N_per_m) && v.claw_probe.stiffness_N_per_m > 0.0,
            "probe stiffness not finite positive");
    require(std::isfinite(v.deck.friction_mu) && v.deck.friction_mu > 0.0, "deck friction not finite positive");
  });
  return 0;
}
