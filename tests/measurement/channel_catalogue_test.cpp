// The channel catalogue is consistent in itself and with the measurement format
// (docs/measurement_format.md): unique names, units from the format's list, ranges in the
// channel's unit, the format's table of channels and roles, and the run's column helpers.
#include "deckhand/measurement/channel_catalogue.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace deckhand::measurement {
namespace {

// The plausible-range unit text (config/plausible.cpp) of each channel unit.
const std::map<std::string, std::string> kRangeUnit = {{"m", "m"},     {"mps", "m/s"},     {"N", "N"},     {"Nm", "N m"},
                                                       {"deg", "deg"}, {"degps", "deg/s"}, {"radps", "rad/s"}, {"", ""}};

TEST(ChannelCatalogue, NamesAndColumnsAreUnique) {
  std::set<std::string> names, columns;
  for (const Channel& c : kChannels) {
    EXPECT_TRUE(names.insert(std::string(c.name)).second) << c.name;
    EXPECT_TRUE(columns.insert(column_name(c)).second) << column_name(c);
    EXPECT_NE(column_name(c), kTimeColumn);
  }
  EXPECT_EQ(names.size(), kChannelCount);
}

TEST(ChannelCatalogue, MeasurementChannelsUseTheFormatsUnits) {
  // docs/measurement_format.md: m, mps, N, Nm, deg, degps, rad, s (deg is stored, rad read);
  // the dimensionless deck friction column has no suffix.
  const std::set<std::string> format_units = {"m", "mps", "N", "Nm", "deg", "degps", ""};
  for (const Channel& c : kChannels) {
    if (c.scope != Scope::kMeasured) continue;
    EXPECT_TRUE(format_units.count(std::string(c.unit))) << c.name << " unit '" << c.unit << "'";
  }
}

TEST(ChannelCatalogue, EachRangeIsInTheChannelsUnit) {
  for (const Channel& c : kChannels) {
    const auto it = kRangeUnit.find(std::string(c.unit));
    ASSERT_NE(it, kRangeUnit.end()) << c.name << " has an unknown unit '" << c.unit << "'";
    EXPECT_EQ(std::string(config::info(c.range).unit), it->second) << c.name;
    EXPECT_FALSE(config::check(c.range, 0.0).has_value()) << c.name << ": 0 must be plausible";
  }
}

TEST(ChannelCatalogue, OnlyDegreeChannelsAreCircular) {
  for (const Channel& c : kChannels) {
    if (is_circular(c)) {
      EXPECT_EQ(c.unit, "deg") << c.name;
    }
    EXPECT_EQ(is_circular(c), dimension(c) == Dimension::kAngle) << c.name;
  }
  EXPECT_EQ(find_channel("castor")->angle, Angle::kWrapped);  // the format: wrapped to (-180, 180]
  EXPECT_EQ(find_channel("heading")->angle, Angle::kCircular);
}

TEST(ChannelCatalogue, ColumnsSplitBackIntoChannelAndUnit) {
  for (const Channel& c : kChannels) {
    const ColumnParts p = split_column(column_name(c));
    EXPECT_EQ(p.channel, c.name);
    EXPECT_EQ(p.unit, c.unit);
    EXPECT_EQ(find_column(column_name(c)), &c);
    EXPECT_EQ(&kChannels[index_of(c)], &c);
  }
  EXPECT_EQ(split_column("castor_rad").channel, "castor");
  EXPECT_EQ(split_column("castor_rad").unit, "rad");
  EXPECT_EQ(find_channel("no_such"), nullptr);
  EXPECT_EQ(find_column("probe_fy_kN"), nullptr);
}

// The channel table of docs/measurement_format.md: "| a, b | meaning | role |" rows.
std::map<std::string, std::string> format_table() {
  std::ifstream f(std::string(DECKHAND_SOURCE_DIR) + "/docs/measurement_format.md");
  std::map<std::string, std::string> roles;
  std::string line;
  bool in_table = false;
  while (std::getline(f, line)) {
    if (line.rfind("| channel |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table || line.rfind("|---", 0) == 0) continue;
    if (line.rfind("|", 0) != 0) break;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) cells.push_back(cell);
    if (cells.size() < 3) continue;
    std::stringstream names(cells[0]);
    std::string n;
    while (std::getline(names, n, ',')) {
      n.erase(0, n.find_first_not_of(' '));
      n.erase(n.find_last_not_of(' ') + 1);
      roles[n] = cells[2];
    }
  }
  return roles;
}

TEST(ChannelCatalogue, MatchesTheFormatsChannelTable) {
  const auto table = format_table();
  ASSERT_FALSE(table.empty()) << "no channel table in docs/measurement_format.md";
  std::set<std::string> measured;
  for (const Channel& c : kChannels) {
    if (c.scope != Scope::kMeasured) continue;
    const std::string name(c.name);
    measured.insert(name);
    ASSERT_TRUE(table.count(name)) << name << " is not in the format's table";
    const std::string& role = table.at(name);
    switch (c.role) {
      case Role::kOutput: EXPECT_NE(role.find("output"), std::string::npos) << name; break;
      case Role::kClawInput:
        EXPECT_NE(role.find("input (claw-driven) or output"), std::string::npos) << name;
        break;
      case Role::kCommandInput: EXPECT_NE(role.find("input (command-driven)"), std::string::npos) << name; break;
      case Role::kInput: EXPECT_EQ(role.find("output"), std::string::npos) << name; break;
    }
  }
  for (const auto& [name, role] : table) EXPECT_TRUE(measured.count(name)) << name << " is not a catalogue channel";
}

TEST(ChannelCatalogue, RunColumnsAreTimeThenTheWrittenChannelsInOrder) {
  for (const Drive d : {Drive::kClaw, Drive::kCommand}) {
    const auto cols = run_columns(d);
    ASSERT_FALSE(cols.empty());
    EXPECT_EQ(cols[0], kTimeColumn);
    std::size_t k = 1;
    for (const Channel& c : kChannels) {
      if (c.batch == Batch::kSkipped || (c.role == Role::kCommandInput && d == Drive::kClaw)) continue;
      ASSERT_LT(k, cols.size());
      EXPECT_EQ(cols[k++], column_name(c));
    }
    EXPECT_EQ(k, cols.size());
    // The export's columns: the same, without the run-only ones.
    const auto meas = run_measurement_columns(d);
    std::vector<std::string> expected;
    for (const auto& col : cols) {
      if (col == kTimeColumn || find_column(col)->scope == Scope::kMeasured) expected.push_back(col);
    }
    EXPECT_EQ(meas, expected);
  }
  const auto claw = run_columns(Drive::kClaw);
  EXPECT_EQ(std::count(claw.begin(), claw.end(), "rsd_cmd_vx_mps"), 0);
}

TEST(ChannelCatalogue, RunInputsAreTheDrivesOwnFirst) {
  EXPECT_EQ(run_input_columns(Drive::kClaw),
            (std::vector<std::string>{"claw_x_m", "claw_y_m", "deck_roll_deg", "deck_pitch_deg", "deck_mu"}));
  EXPECT_EQ(run_input_columns(Drive::kCommand),
            (std::vector<std::string>{"rsd_cmd_vx_mps", "rsd_cmd_vy_mps", "deck_roll_deg", "deck_pitch_deg", "deck_mu"}));
  EXPECT_TRUE(drives_model(*find_channel("claw_x"), Drive::kClaw));
  EXPECT_FALSE(drives_model(*find_channel("claw_x"), Drive::kCommand));  // then the model's output
  EXPECT_FALSE(drives_model(*find_channel("probe_fy"), Drive::kClaw));
}

}  // namespace
}  // namespace deckhand::measurement
