// The measurement reader and the angle handling take their channels from the channel catalogue
// (measurement/channel_catalogue.hpp): every measurement channel reads in its unit and range, a
// run's extra columns are ignored, unknown names are refused where the format refuses them
// (sidecar keys) naming them, and exactly the catalogue's circular channels are angles.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "deckhand/config/plausible.hpp"
#include "deckhand/config/yaml_reader.hpp"
#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/workbench/angles.hpp"
#include "deckhand/workbench/measurement.hpp"

namespace wb = deckhand::workbench;
namespace cat = deckhand::measurement;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> measurement_columns() {
  std::vector<std::string> v;
  for (const auto& c : cat::kChannels) {
    if (c.scope == cat::Scope::kMeasured) v.push_back(cat::column_name(c));
  }
  return v;
}

std::string csv_with(const std::vector<std::string>& columns, const std::string& value = "0") {
  std::string h = "time_s", r0 = "0", r1 = "0.1";
  for (const auto& c : columns) {
    h += "," + c;
    r0 += "," + value;
    r1 += "," + value;
  }
  return h + "\n" + r0 + "\n" + r1 + "\n";
}

TEST(MeasurementChannels, ReaderAcceptsEveryMeasurementChannelInItsUnit) {
  const auto cols = measurement_columns();
  const wb::Measurement m = wb::parse_measurement_csv(csv_with(cols), "all.csv");
  ASSERT_EQ(m.channels.size(), cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i) {
    EXPECT_EQ(m.channels[i].column, cols[i]);
    const cat::Channel* c = cat::find_column(cols[i]);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(m.channels[i].unit, c->unit);
    EXPECT_EQ(m.channels[i].channel, c->name);
  }
  EXPECT_EQ(wb::known_channels().size(), cols.size());
}

TEST(MeasurementChannels, CircularChannelsAlsoReadInRadians) {
  for (const auto& c : cat::kChannels) {
    if (c.scope != cat::Scope::kMeasured || !cat::is_circular(c)) continue;
    const wb::Measurement m =
        wb::parse_measurement_csv("time_s," + std::string(c.name) + "_rad\n0,0\n0.1,0.01\n", "rad.csv");
    ASSERT_EQ(m.channels.size(), 1u) << c.name;
    EXPECT_EQ(m.channels[0].column, cat::column_name(c));
    EXPECT_NEAR(m.channels[0].values[1], 0.01 * 180.0 / 3.141592653589793, 1e-12);
  }
}

TEST(MeasurementChannels, ReaderRefusesAValueBeyondTheCataloguesRange) {
  for (const auto& c : cat::kChannels) {
    if (c.scope != cat::Scope::kMeasured) continue;
    const double beyond = 2.0 * deckhand::config::info(c.range).max;
    const std::string col = cat::column_name(c);
    try {
      wb::parse_measurement_csv("time_s," + col + "\n0," + std::to_string(beyond) + "\n", "range.csv");
      ADD_FAILURE() << col << " accepted " << beyond;
    } catch (const wb::MeasurementError& e) {
      EXPECT_EQ(e.column(), 2) << e.what();
      EXPECT_NE(std::string(e.what()).find(col), std::string::npos) << e.what();
    }
  }
  // The deck angles have their own, narrower range: 95 deg of roll is refused, of heading not.
  EXPECT_THROW(wb::parse_measurement_csv("time_s,deck_roll_deg\n0,95\n", "r.csv"), wb::MeasurementError);
  EXPECT_NO_THROW(wb::parse_measurement_csv("time_s,heading_deg\n0,95\n", "r.csv"));
}

TEST(MeasurementChannels, ARunsExtraColumnsAreIgnored) {
  // A command-drive run's CSV (every column the batch run writes) reads as a measurement of
  // exactly the catalogue's measurement channels among them.
  const auto run = cat::run_columns(cat::Drive::kCommand);
  const wb::Measurement m =
      wb::parse_measurement_csv(csv_with(std::vector<std::string>(run.begin() + 1, run.end())), "run.csv");
  const auto expected = cat::run_measurement_columns(cat::Drive::kCommand);
  ASSERT_EQ(m.channels.size() + 1, expected.size());
  for (std::size_t i = 0; i < m.channels.size(); ++i) EXPECT_EQ(m.channels[i].column, expected[i + 1]);
  EXPECT_EQ(wb::find_channel("spin_left"), nullptr);  // a catalogue channel, but run-only
  EXPECT_NE(cat::find_channel("spin_left"), nullptr);
}

TEST(MeasurementChannels, SidecarRefusesNoiseOfAnUnknownChannelNamingIt) {
  const fs::path dir = fs::temp_directory_path() / "deckhand_wb_measurement_channels";
  fs::create_directories(dir);
  const std::string yaml = (dir / "s.yaml").string();
  std::ofstream(yaml) << "vehicle: seahawk_dltv\ndrive: claw\ninitial: {heading_deg: 0, castor_deg: 0}\n"
                         "deck_mu: 0.9\ninputs: [claw_x_m, claw_y_m]\nnoise:\n  probe_fy_N: 10\n  wind_speed_mps: 1\n";
  try {
    wb::read_sidecar(yaml, {"claw_x_m", "claw_y_m", "probe_fy_N"});
    ADD_FAILURE() << "noise of an unknown channel accepted";
  } catch (const deckhand::config::ConfigError& e) {
    EXPECT_EQ(e.key(), "noise.wind_speed_mps") << e.what();
  }
  // Every measurement channel may state a noise sigma.
  std::string all = "vehicle: seahawk_dltv\ndrive: claw\ninitial: {heading_deg: 0, castor_deg: 0}\n"
                    "deck_mu: 0.9\ninputs: [claw_x_m, claw_y_m]\nnoise:\n";
  for (const auto& col : measurement_columns()) all += "  " + col + ": 0.01\n";
  std::ofstream(yaml) << all;
  const wb::Sidecar s = wb::read_sidecar(yaml, measurement_columns());
  EXPECT_EQ(s.noise.size(), measurement_columns().size());
  // The command drive's own inputs (catalogue role) must be logged.
  std::ofstream(yaml) << "vehicle: seahawk_dltv\ndrive: command\ninitial: {heading_deg: 0, castor_deg: 0}\n"
                         "deck_mu: 0.9\ninputs: [rsd_cmd_vx_mps]\n";
  try {
    wb::read_sidecar(yaml, {"rsd_cmd_vx_mps", "rsd_cmd_vy_mps"});
    ADD_FAILURE() << "command drive without rsd_cmd_vy_mps accepted";
  } catch (const deckhand::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("drive: command needs rsd_cmd_vx_mps and rsd_cmd_vy_mps among the inputs"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(MeasurementChannels, AnglesAreExactlyTheCataloguesCircularChannels) {
  std::set<std::string> angles;
  for (const auto& c : cat::kChannels) {
    EXPECT_EQ(wb::is_angle_column(cat::column_name(c)), cat::is_circular(c)) << c.name;
    if (wb::is_angle_column(cat::column_name(c))) angles.insert(cat::column_name(c));
  }
  EXPECT_EQ(angles, (std::set<std::string>{"deck_roll_deg", "deck_pitch_deg", "heading_deg", "castor_deg"}));
  EXPECT_FALSE(wb::is_angle_column("castor_rate_degps"));
  EXPECT_FALSE(wb::is_angle_column("castor_rad"));  // canonical columns only
}

}  // namespace
