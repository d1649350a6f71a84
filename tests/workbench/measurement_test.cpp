// Measurement files: reading per docs/measurement_format.md, clear errors, writer round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "deckhand/config/yaml_reader.hpp"
#include "deckhand/workbench/measurement.hpp"

namespace wb = deckhand::workbench;
namespace fs = std::filesystem;

namespace {

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("deckhand_wb_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

const char* kSidecar =
    "vehicle: seahawk_dltv\n"
    "drive: claw\n"
    "initial:\n"
    "  heading_deg: 25.0\n"
    "  castor_deg: 20.0\n"
    "  claw_x_m: 0.0\n"
    "  claw_y_m: 0.0\n"
    "deck_mu: 0.90\n"
    "castor_locked: false\n"
    "inputs: [claw_x_m, claw_y_m]\n"
    "noise:\n"
    "  probe_fy_N: 150.0\n"
    "notes: \"free text\"\n";

// Expects parse_measurement_csv to throw, at the given line and column, with `fragment` in the text.
void expect_csv_error(const std::string& csv, int line, int column, const std::string& fragment) {
  try {
    wb::parse_measurement_csv(csv, "run.csv");
    FAIL() << "no error for:\n" << csv;
  } catch (const wb::MeasurementError& e) {
    EXPECT_EQ(e.file(), "run.csv");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(MeasurementCsv, ReadsCommentsHeaderGapsAndUnevenTimes) {
  const std::string csv =
      "# a comment\n"
      "time_s,claw_x_m,claw_y_m,probe_fy_N,heading_rad\n"
      "0.0,0.0,0.0,10.5,0.0\n"
      "# comment inside\n"
      "0.1,0.01,0.0,,0.5\n"
      "0.35,0.02,0.0,-3e2,\n";
  const wb::Measurement m = wb::parse_measurement_csv(csv, "run.csv");
  ASSERT_EQ(m.time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(m.time_s[2], 0.35);
  const wb::Channel* fy = m.find("probe_fy_N");
  ASSERT_NE(fy, nullptr);
  EXPECT_DOUBLE_EQ(fy->values[0], 10.5);
  EXPECT_TRUE(std::isnan(fy->values[1]));  // empty = not measured
  EXPECT_DOUBLE_EQ(fy->values[2], -300.0);
  // rad columns are stored in the canonical unit, degrees.
  const wb::Channel* h = m.find("heading_deg");
  ASSERT_NE(h, nullptr);
  EXPECT_NEAR(h->values[1], 0.5 * 180.0 / M_PI, 1e-12);
  EXPECT_TRUE(std::isnan(h->values[2]));
}

TEST(MeasurementCsv, UnknownChannelIsIgnored) {
  const wb::Measurement m =
      wb::parse_measurement_csv("time_s,wind_speed_mps,probe_fx_N\n0,1,2\n1,1,3\n", "run.csv");
  ASSERT_EQ(m.channels.size(), 1u);
  EXPECT_EQ(m.channels[0].column, "probe_fx_N");
}

// What a batch or distributed run writes (deckhand run / sim_core --out) reads as a
// measurement: its columns the workbench has no channel for (wheel spins in rad/s) are
// ignored whatever their unit.
TEST(MeasurementCsv, ColumnsOfUnknownChannelsAreIgnoredWhateverTheirUnit) {
  const wb::Measurement m = wb::parse_measurement_csv(
      "time_s,probe_fx_N,spin_left_radps,tire_state_x3\n0,1,2,3\n1,1,3,4\n", "run.csv");
  ASSERT_EQ(m.channels.size(), 1u);
  EXPECT_EQ(m.channels[0].column, "probe_fx_N");
}

TEST(MeasurementCsv, ErrorsNameFileLineAndColumn) {
  expect_csv_error("# c\nclaw_x_m,time_s\n0,0\n", 2, 1, "time_s");
  expect_csv_error("time_s,probe_fy_N\n0,1\n0.1,2\n0.1,3\n", 4, 1, "strictly increasing");
  expect_csv_error("time_s,probe_fy_N\n0,1\n0.2,2\n0.1,3\n", 4, 1, "strictly increasing");
  expect_csv_error("time_s,claw_x_m,probe_fy_kN\n0,1,2\n", 1, 3, "unknown unit suffix 'kN'");
  expect_csv_error("time_s,probe_fy_N,claw_x_m\n0,1,2\n1,abc,2\n", 3, 2, "not a number");
  expect_csv_error("time_s,probe_fy_N,claw_x_m\n0,1,2\n1,1,NaN\n", 3, 3, "not a finite number");
  expect_csv_error("time_s,probe_fy_N,claw_x_m\n0,1,2\n1,inf,2\n", 3, 2, "not a finite number");
  expect_csv_error("time_s,probe_fy_N\n0,1\n1,2,3\n", 3, 0, "cells");
  expect_csv_error("time_s,heading_m\n0,1\n", 1, 2, "does not fit");
  expect_csv_error("time_s,probe_fy_N\n0,1.5x\n", 2, 2, "not a number");
}

TEST(MeasurementFiles, ReadsSidecarAndChecksInputs) {
  TempDir dir;
  const std::string csv = dir.file("run42.csv", "time_s,claw_x_m,claw_y_m,probe_fy_N\n0,0,0,1\n1,0.1,0,2\n");
  dir.file("run42.yaml", kSidecar);
  const wb::Measurement m = wb::read_measurement(csv);
  EXPECT_EQ(m.sidecar.vehicle, "seahawk_dltv");
  EXPECT_EQ(m.sidecar.drive, wb::Drive::Claw);
  EXPECT_DOUBLE_EQ(m.sidecar.initial.heading_deg, 25.0);
  ASSERT_TRUE(m.sidecar.deck_mu.has_value());
  EXPECT_DOUBLE_EQ(*m.sidecar.deck_mu, 0.9);
  ASSERT_TRUE(m.noise_sigma("probe_fy_N").has_value());
  EXPECT_DOUBLE_EQ(*m.noise_sigma("probe_fy_N"), 150.0);
  EXPECT_TRUE(m.is_input("claw_x_m"));
  ASSERT_EQ(m.outputs().size(), 1u);
  EXPECT_EQ(m.outputs()[0]->column, "probe_fy_N");
}

TEST(MeasurementFiles, SidecarErrorsNameFileLineAndKey) {
  TempDir dir;
  const std::string csv = dir.file("r.csv", "time_s,claw_x_m,claw_y_m\n0,0,0\n");
  const auto expect_key_error = [&](const std::string& yaml, const std::string& key, int line) {
    dir.file("r.yaml", yaml);
    try {
      wb::read_measurement(csv);
      FAIL() << "no error for sidecar:\n" << yaml;
    } catch (const deckhand::config::ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find("r.yaml"), std::string::npos);
    }
  };
  std::string unknown_vehicle = kSidecar;
  unknown_vehicle.replace(unknown_vehicle.find("seahawk_dltv"), 12, "kingfisher");
  expect_key_error(unknown_vehicle, "vehicle", 1);
  expect_key_error(std::string(kSidecar) + "colour: red\n", "colour", 14);
  std::string bad_input = kSidecar;
  bad_input.replace(bad_input.find("[claw_x_m, claw_y_m]"), 20, "[claw_x_m, claw_y_m, deck_roll_deg]");
  expect_key_error(bad_input, "inputs", 10);
  std::string bad_noise = kSidecar;
  bad_noise.replace(bad_noise.find("probe_fy_N: 150.0"), 17, "probe_fy_kN: 0.15");
  expect_key_error(bad_noise, "noise.probe_fy_kN", 12);
  std::string no_mu = kSidecar;
  no_mu.erase(no_mu.find("deck_mu: 0.90\n"), 14);
  expect_key_error(no_mu, "deck_mu", 1);
}

TEST(MeasurementFiles, MissingSidecarIsAnError) {
  TempDir dir;
  const std::string csv = dir.file("lonely.csv", "time_s,claw_x_m\n0,0\n");
  EXPECT_THROW(wb::read_measurement(csv), wb::MeasurementError);
}

TEST(MeasurementFiles, WriterRoundTripsExactly) {
  TempDir dir;
  wb::Measurement m;
  m.time_s = {0.0, 0.1, 0.30000000000000004, 1.0 / 3.0};
  m.channels.push_back({"claw_x_m", "claw_x", "m", {0.0, 1e-17, 0.1 + 0.2, -2.5}});
  m.channels.push_back({"claw_y_m", "claw_y", "m", {0.0, 0.0, 0.0, 0.0}});
  m.channels.push_back({"probe_fy_N", "probe_fy", "N", {1.0, NAN, 123456.789, -0.0}});
  m.sidecar.vehicle = "seahawk_dltv";
  m.sidecar.initial = {12.5, -170.0, 0.25, -0.5};
  m.sidecar.deck_mu = 0.7;
  m.sidecar.castor_locked = true;
  m.sidecar.inputs = {"claw_x_m", "claw_y_m"};
  m.sidecar.noise["probe_fy_N"] = 42.0;
  m.sidecar.notes = "said \"hi\"";
  m.sidecar.effects = {"turn_slip", "load_sensitivity"};
  const std::string csv = dir.path("out.csv");
  wb::write_measurement(m, csv, {"written by a test"});
  const wb::Measurement r = wb::read_measurement(csv);
  ASSERT_EQ(r.time_s, m.time_s);
  ASSERT_EQ(r.channels.size(), m.channels.size());
  for (std::size_t c = 0; c < m.channels.size(); ++c) {
    EXPECT_EQ(r.channels[c].column, m.channels[c].column);
    for (std::size_t i = 0; i < m.time_s.size(); ++i) {
      const double a = m.channels[c].values[i];
      const double b = r.channels[c].values[i];
      if (std::isnan(a)) {
        EXPECT_TRUE(std::isnan(b));
      } else {
        EXPECT_EQ(a, b);  // shortest round-trip formatting: bit-exact
      }
    }
  }
  EXPECT_DOUBLE_EQ(r.sidecar.initial.castor_deg, -170.0);
  EXPECT_TRUE(r.sidecar.castor_locked);
  EXPECT_EQ(r.sidecar.notes, m.sidecar.notes);
  EXPECT_EQ(r.sidecar.effects, m.sidecar.effects);
  EXPECT_DOUBLE_EQ(*r.noise_sigma("probe_fy_N"), 42.0);
}

TEST(MeasurementFiles, ShippedExamplesParse) {
  const fs::path dir = fs::path(DECKHAND_SOURCE_DIR) / "data" / "measurements";
  int found = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    ++found;
    EXPECT_NO_THROW(wb::read_measurement(e.path().string())) << e.path();
  }
  EXPECT_GT(found, 0);
}

TEST(MeasurementFiles, AcceptsTheProvenanceBlockOfDeckhandRun) {
  // The sidecar layout sim_core's result writer produces (model: effects, tires, integrator).
  TempDir dir;
  const std::string csv = dir.file("run.csv", "# deckhand run: scenario x\ntime_s,claw_x_m,claw_y_m,heading_deg\n0,0,0,1\n0.02,0,0,1.5\n");
  dir.file("run.yaml",
           "vehicle: seahawk_dltv\ndrive: claw\ninitial: {heading_deg: 0, castor_deg: 0, claw_x_m: 0, claw_y_m: 0}\n"
           "deck_mu: 0.9\ncastor_locked: false\ninputs: [claw_x_m, claw_y_m]\nnotes: simulated\n"
           "model:\n  effects: [load_sensitivity, deck_motion]\n  effect_parameters: {castor_friction: {torque_Nm: 1}}\n"
           "  tires: {main: mf, tail: mf, transient: true}\n  integrator: {method: cvode_bdf, rtol: 1e-6}\n");
  const wb::Measurement m = wb::read_measurement(csv);
  EXPECT_EQ(m.sidecar.effects, (std::vector<std::string>{"load_sensitivity", "deck_motion"}));
}
