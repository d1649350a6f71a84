// The batch writer's columns are the channel catalogue's (measurement/channel_catalogue.hpp):
// the same CSV columns in the same order as the format the project has always written, one
// value per column, each read from the state and outputs the catalogue's accessor names.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/numeric/constants.hpp"
#include "deckhand/sim_core/batch/batch_channels.hpp"
#include "deckhand/sim_core/batch/batch_run.hpp"
#include "deckhand/sim_core/model/state_layout.hpp"

namespace deckhand::sim_core {
namespace {

// The run CSV of `deckhand run` (README, docs/measurement_format.md): what scripts and earlier
// files rely on. A catalogue edit that reorders or renames a column fails here.
const std::vector<std::string> kClawColumns = {
    "time_s",         "claw_x_m",       "claw_y_m",       "deck_roll_deg",     "deck_pitch_deg", "deck_mu",
    "probe_fx_N",     "probe_fy_N",     "heading_deg",    "castor_deg",        "pos_x_m",        "pos_y_m",
    "defl_left_y_m",  "defl_right_y_m", "defl_tail_y_m",  "fz_left_N",         "fz_right_N",     "fz_tail_N",
    "yaw_rate_degps", "castor_rate_degps", "vel_x_mps",   "vel_y_mps",         "fx_left_N",      "fy_left_N",
    "fx_right_N",     "fy_right_N",     "fx_tail_N",      "fy_tail_N",         "mz_tail_Nm",     "spin_left_radps",
    "spin_right_radps", "spin_tail_radps"};

TEST(BatchChannels, RunColumnsAreTheFormatsInOrder) {
  EXPECT_EQ(output_channel_names(DriveMode::kClaw), kClawColumns);
  std::vector<std::string> command = kClawColumns;
  command.push_back("rsd_cmd_vx_mps");
  command.push_back("rsd_cmd_vy_mps");
  EXPECT_EQ(output_channel_names(DriveMode::kCommand), command);
}

TEST(BatchChannels, RunColumnsAreTheCataloguesWrittenChannels) {
  for (const DriveMode d : {DriveMode::kClaw, DriveMode::kCommand}) {
    const auto names = output_channel_names(d);
    std::size_t k = 1;
    for (const auto& c : measurement::kChannels) {
      if (!measurement::run_writes(c, catalogue_drive(d))) continue;
      ASSERT_LT(k, names.size());
      EXPECT_EQ(names[k++], measurement::column_name(c));
    }
    EXPECT_EQ(k, names.size());
  }
}

// A state and outputs with a distinct value in every field a column may read.
struct Sample {
  std::vector<double> x = std::vector<double>(kStateSize, 0.0);
  ModelOutputs o;
  Sample() {
    for (int i = 0; i < kStateSize; ++i) x[static_cast<std::size_t>(i)] = 0.1 * (i + 1);
    x[kCastor] = 4.0;  // 229.2 deg: written wrapped, -130.8 deg
    o.p_DK_D = {1.5, -2.5};
    o.f_probe_B = {-300.0, 700.0};
    o.input.deck_roll_rad = 0.05;
    o.input.deck_pitch_rad = -0.02;
    o.input.mu = 0.65;
    o.input.rsd_cmd_D = {0.3, -0.4};
    for (std::size_t w = 0; w < 3; ++w) {
      o.defl_y_m[w] = 0.01 * static_cast<double>(w + 1);
      o.fz_N[w] = 1e4 * static_cast<double>(w + 1);
      o.tire_W[w] = {100.0 * static_cast<double>(w + 1), -200.0 * static_cast<double>(w + 1), 5.0 * static_cast<double>(w + 1)};
    }
  }
};

TEST(BatchChannels, RowHoldsEachColumnsQuantityInItsUnit) {
  const Sample s;
  constexpr double kDeg = numeric::kDegPerRad;
  for (const DriveMode d : {DriveMode::kClaw, DriveMode::kCommand}) {
    const auto names = output_channel_names(d);
    std::vector<double> row;
    fill_output_row(12.5, s.x.data(), s.o, d, row);
    ASSERT_EQ(row.size(), names.size());
    auto at = [&](const std::string& col) {
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == col) return row[i];
      }
      ADD_FAILURE() << "no column " << col;
      return std::nan("");
    };
    EXPECT_EQ(at("time_s"), 12.5);
    EXPECT_EQ(at("claw_y_m"), -2.5);
    EXPECT_NEAR(at("deck_roll_deg"), 0.05 * kDeg, 1e-12);
    EXPECT_EQ(at("deck_mu"), 0.65);
    EXPECT_EQ(at("probe_fy_N"), 700.0);
    EXPECT_NEAR(at("heading_deg"), s.x[kHeading] * kDeg, 1e-12);
    EXPECT_NEAR(at("castor_deg"), 4.0 * kDeg - 360.0, 1e-9);
    EXPECT_EQ(at("pos_y_m"), s.x[kPosY]);
    EXPECT_EQ(at("defl_tail_y_m"), 0.03);
    EXPECT_EQ(at("fz_right_N"), 2e4);
    EXPECT_NEAR(at("castor_rate_degps"), s.x[kCastorRate] * kDeg, 1e-12);
    EXPECT_EQ(at("vel_y_mps"), s.x[kVelY]);
    EXPECT_EQ(at("fy_right_N"), -400.0);
    EXPECT_EQ(at("mz_tail_Nm"), 15.0);
    EXPECT_EQ(at("spin_tail_radps"), s.x[kSpinTail]);
    if (d == DriveMode::kCommand) {
      EXPECT_EQ(at("rsd_cmd_vy_mps"), -0.4);
    }
  }
}

TEST(BatchChannels, EveryCatalogueChannelHasAFiniteAccessor) {
  // Also the ones the run does not write (brakes): the accessor names what the model has.
  const Sample s;
  for (std::size_t i = 0; i < measurement::kChannelCount; ++i) {
    EXPECT_TRUE(std::isfinite(channel_value(i, s.x.data(), s.o))) << measurement::kChannels[i].name;
  }
}

}  // namespace
}  // namespace deckhand::sim_core
