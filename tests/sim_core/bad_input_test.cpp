// Bad vehicle and scenario files give errors naming the file and key.
#include <gtest/gtest.h>

#include "deckhand/tire_model/model_registry.hpp"

#include <filesystem>
#include <fstream>
#include <regex>

#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/sim_core/io/sim_file_error.hpp"
#include "deckhand/sim_core/io/vehicle_file.hpp"
#include "sim_test_support.hpp"

namespace deckhand::sim_core {
namespace {

namespace fs = std::filesystem;

// A copy of the reference vehicle file with one line replaced, in the data folder so the
// relative tire paths still resolve.
std::string vehicle_variant(const std::string& from, const std::string& to, const std::string& tag) {
  std::ifstream in(testing::repo_path("data/vehicles/seahawk_dltv.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  const std::string path = (fs::temp_directory_path() / ("deckhand_vehicle_" + tag + ".yaml")).string();
  std::ofstream(path) << std::regex_replace(text, std::regex("\\.\\./tires/"), testing::repo_path("data/tires/"));
  return path;
}

void expect_error(const std::string& path, const std::string& key, const std::string& what) {
  try {
    load_vehicle_file(path);
    FAIL() << "no error for " << key;
  } catch (const SimFileError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), key);
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(VehicleFile, ReferenceVehicleLoads) {
  const VehicleParams v = testing::reference_vehicle();
  EXPECT_EQ(v.name, "seahawk_dltv");
  EXPECT_DOUBLE_EQ(v.main_wheel_right_y_m - v.main_wheel_left_y_m, 2.79);  // data-sheet track
}

TEST(VehicleFile, BadFilesNameFileAndKey) {
  expect_error(vehicle_variant("  mass_kg: 9000.0", "  mass_kg: -9000.0", "neg"), "vehicle.mass_kg", "positive");
  expect_error(vehicle_variant("  mass_kg: 9000.0", "  mass_kg: .nan", "nan"), "vehicle.mass_kg", "finite");
  expect_error(vehicle_variant("  mass_kg: 9000.0", "  mass_kg: heavy", "type"), "vehicle.mass_kg", "number");
  expect_error(vehicle_variant("  cg_height_m: 1.60", "  cg_height_m: 1.60\n  wind_mps: 3.0", "unknown"), "vehicle.wind_mps",
               "unknown key");
  expect_error(vehicle_variant("    trail_m: 0.15", "    # trail removed", "missing"), "vehicle.castor.trail_m",
               "missing key");
  // Wrong units: a value with a unit of its own, or a key in the wrong unit.
  expect_error(vehicle_variant("  mass_kg: 9000.0", "  mass_kg: \"9000 lb\"", "unit"), "vehicle.mass_kg", "9000 lb");
  expect_error(vehicle_variant("    trail_m: 0.15", "    trail_m: 0.15\n    trail_ft: 0.5", "ft"),
               "vehicle.castor.trail_ft", "unknown key");
  expect_error(vehicle_variant("  tail_pivot_x_m: -4.13", "  tail_pivot_x_deg: -4.13", "deg"), "vehicle.tail_pivot_x_m",
               "found 'tail_pivot_x_deg'");
}

TEST(ScenarioFile, UnknownKeyAndBadLegNameFileAndKey) {
  const std::string path = (fs::temp_directory_path() / "deckhand_bad_scenario.yaml").string();
  std::ofstream(path) << "vehicle: seahawk_dltv\nduration_s: 5\ninitial: {heading_deg: 0}\ndeck_mu: dry\n"
                         "drive:\n  mode: claw\n  legs:\n    - {dy_m: 0.4, speed_mps: 0.1, duration_s: 2}\n";
  try {
    load_scenario_file(path);
    FAIL() << "no error";
  } catch (const SimFileError& e) {
    EXPECT_EQ(e.key(), "drive.legs[0].speed_mps");
    EXPECT_EQ(e.line(), 8);
  }
  std::ofstream(path) << "vehicle: seahawk_dltv\nduration_s: 5\ninitial: {heading_deg: 0}\ndeck_mu: dry\n"
                         "drive: {mode: claw, legs: []}\noutput_hz: 10\n";
  try {
    load_scenario_file(path);
    FAIL() << "no error";
  } catch (const SimFileError& e) {
    EXPECT_EQ(e.key(), "output_hz");
    EXPECT_EQ(e.line(), 6);
  }
}

// Tire model names come from the registry and are checked when the scenario is read.
TEST(ScenarioFile, UnknownTireModelIsRefusedAtLoadNamingTheKnownOnes) {
  const std::string path = (fs::temp_directory_path() / "deckhand_bad_tire_model.yaml").string();
  std::ofstream(path) << "vehicle: seahawk_dltv\nduration_s: 5\ninitial: {heading_deg: 0}\ndeck_mu: dry\n"
                         "drive: {mode: claw, legs: []}\ntires: {main: mf, tail: pacejka89}\n";
  try {
    load_scenario_file(path);
    FAIL() << "no error";
  } catch (const SimFileError& e) {
    EXPECT_EQ(e.key(), "tires.tail");
    EXPECT_EQ(e.line(), 6);
    for (const auto& name : tire_model::steady_state_model_names()) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(ScenarioFile, WrongUnitsNameFileAndKey) {
  const std::string path = (fs::temp_directory_path() / "deckhand_units_scenario.yaml").string();
  // A radian key where the format asks for degrees.
  std::ofstream(path) << "vehicle: seahawk_dltv\nduration_s: 5\ninitial: {heading_rad: 0.4}\ndeck_mu: dry\n"
                         "drive: {mode: claw, legs: []}\n";
  try {
    load_scenario_file(path);
    FAIL() << "no error";
  } catch (const SimFileError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "initial.heading_deg");  // the expected key is named as missing
    EXPECT_NE(std::string(e.what()).find("found 'heading_rad'"), std::string::npos) << e.what();
  }
  // A duration given with a unit string.
  std::ofstream(path) << "vehicle: seahawk_dltv\nduration_s: \"5 min\"\ninitial: {heading_deg: 0}\ndeck_mu: dry\n"
                         "drive: {mode: claw, legs: []}\n";
  try {
    load_scenario_file(path);
    FAIL() << "no error";
  } catch (const SimFileError& e) {
    EXPECT_EQ(e.key(), "duration_s");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("5 min"), std::string::npos) << e.what();
  }
}

TEST(ScenarioFile, LegShorterThanItsTwoRampsNamesTheLeg) {
  const std::string path = (fs::temp_directory_path() / "deckhand_short_leg_scenario.yaml").string();
  // 0.04 m at 0.1 m/s takes 0.4 s, less than two 0.3 s ramps.
  std::ofstream(path) << "vehicle: seahawk_dltv\nduration_s: 5\ninitial: {heading_deg: 0}\ndeck_mu: dry\n"
                         "drive:\n  mode: claw\n  ramp_s: 0.3\n  legs:\n    - {dy_m: 0.4, speed_mps: 0.1}\n"
                         "    - {dy_m: 0.04, speed_mps: 0.1}\n";
  try {
    load_scenario_file(path);
    FAIL() << "no error";
  } catch (const SimFileError& e) {
    EXPECT_EQ(e.key(), "drive.legs[1].speed_mps");
    EXPECT_EQ(e.line(), 10);
    EXPECT_NE(e.reason().find("ramp"), std::string::npos) << e.what();
  }
  // A negative ramp is refused.
  std::ofstream(path) << "vehicle: seahawk_dltv\nduration_s: 5\ninitial: {heading_deg: 0}\ndeck_mu: dry\n"
                         "drive: {mode: claw, ramp_s: -0.1, legs: []}\n";
  try {
    load_scenario_file(path);
    FAIL() << "no error";
  } catch (const SimFileError& e) {
    EXPECT_EQ(e.key(), "drive.ramp_s");
    EXPECT_NE(e.reason().find("must not be negative"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace deckhand::sim_core
