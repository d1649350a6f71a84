// `deckhand mcap export` writes exactly the channel catalogue's measurement channels that the
// batch run writes (measurement/channel_catalogue.hpp), in its order, each from the recorded
// field the batch run's accessor reads (no DDS: the recording is written here, with the CDR the
// generated types serialize).
#include <fastrtps/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "deckhand/mcap/writer.hpp"
#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/record_export/measurement_export.hpp"
#include "deckhand_idl/deckhandPubSubTypes.h"

namespace deckhand {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180.0 / 3.141592653589793;

template <class T, class PubSub>
std::vector<unsigned char> cdr(T& sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return std::vector<unsigned char>(payload.data, payload.data + payload.length);
}

msg::VehicleState state(std::uint64_t k, bool claw) {
  msg::VehicleState v;
  v.vehicle_id(1);
  v.stamp().step(k);
  v.stamp().sim_time_s(static_cast<double>(k) * 1e-3);
  v.frame_dt_s(1e-3);
  v.claw_drive(claw);
  v.x_m(1.0 + 0.01 * static_cast<double>(k));
  v.y_m(-0.5);
  v.heading_rad(0.3);
  v.castor_rad(3.5);  // 200.5 deg: exported wrapped, -159.5 deg
  v.claw_x_m(0.25);
  v.claw_y_m(-0.75);
  v.probe_fx_N(-120.0);
  v.probe_fy_N(2500.0);
  v.deck_roll_rad(0.02);
  v.deck_pitch_rad(-0.01);
  for (std::size_t w = 0; w < 3; ++w) {
    v.wheels()[w].fz_N(1e4 * static_cast<double>(w + 1));
    v.wheels()[w].mu(0.8);
    v.wheels()[w].spin_radps(3.0);
  }
  return v;
}

msg::TireForces forces(std::uint64_t k) {
  msg::TireForces f;
  f.vehicle_id(1);
  f.stamp().step(k);
  f.stamp().sim_time_s(static_cast<double>(k) * 1e-3);
  for (std::size_t w = 0; w < 3; ++w) f.wheels()[w].deflection_y_m(0.001 * static_cast<double>(w + 1));
  return f;
}

struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  double at(std::size_t r, const std::string& col) const {
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (names[c] == col) return rows[r][c];
    }
    ADD_FAILURE() << "no column " << col;
    return std::nan("");
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream f(path);
  Csv csv;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (csv.names.empty()) {
      csv.names = cells;
    } else {
      std::vector<double> row;
      for (const auto& c : cells) row.push_back(std::stod(c));
      csv.rows.push_back(row);
    }
  }
  return csv;
}

// Records steps 0..40 of one vehicle (1 kHz) and exports them at 100 Hz.
Csv record_and_export(bool claw, const std::string& stem) {
  const fs::path dir = fs::temp_directory_path() / ("deckhand_export_channels_" + stem);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string mcap_path = (dir / "rec.mcap").string();
  {
    mcap::McapWriter w(mcap_path, {});
    const std::uint16_t sv = w.add_schema("deckhand::msg::VehicleState", mcap::kSchemaEncodingOmgIdl, "");
    const std::uint16_t sf = w.add_schema("deckhand::msg::TireForces", mcap::kSchemaEncodingOmgIdl, "");
    const std::uint16_t sc = w.add_schema("deckhand::msg::RsdCommand", mcap::kSchemaEncodingOmgIdl, "");
    const std::uint16_t cv = w.add_channel(sv, "deckhand/VehicleState", mcap::kMessageEncodingCdr, {});
    const std::uint16_t cf = w.add_channel(sf, "deckhand/TireForces", mcap::kMessageEncodingCdr, {});
    const std::uint16_t cc = w.add_channel(sc, "deckhand/RsdCommand", mcap::kMessageEncodingCdr, {});
    for (std::uint64_t k = 0; k <= 40; ++k) {
      const std::uint64_t t = 1'000'000'000 + k * 1'000'000;
      msg::RsdCommand cmd;
      cmd.vehicle_id(1);
      cmd.stamp().step(k);
      cmd.carriage_vx_cmd_mps(0.2);
      cmd.carriage_vy_cmd_mps(-0.1);
      cmd.hold(k >= 30);  // a held command is a zero velocity command
      const auto bc = cdr<msg::RsdCommand, msg::RsdCommandPubSubType>(cmd);
      w.write(cc, static_cast<std::uint32_t>(k), t, t, bc.data(), bc.size());
      msg::VehicleState v = state(k, claw);
      const auto bv = cdr<msg::VehicleState, msg::VehicleStatePubSubType>(v);
      w.write(cv, static_cast<std::uint32_t>(k), t + 1, t + 1, bv.data(), bv.size());
      if (k != 20) {  // step 20 lost its tire answer: that row is dropped
        msg::TireForces f = forces(k);
        const auto bf = cdr<msg::TireForces, msg::TireForcesPubSubType>(f);
        w.write(cf, static_cast<std::uint32_t>(k), t + 2, t + 2, bf.data(), bf.size());
      }
    }
    w.close();
  }
  record_export::ExportOptions opt;
  opt.scenario_path = std::string(DECKHAND_SOURCE_DIR) + "/data/scenarios/case3_straighten.yaml";
  opt.output_rate_hz = 100.0;
  const std::string csv_path = (dir / "run.csv").string();
  const auto sum = record_export::export_measurement(mcap_path, csv_path, opt);
  EXPECT_EQ(sum.missing_tire_answers, 1u);
  Csv csv = read_csv(csv_path);
  fs::remove_all(dir);
  return csv;
}

std::vector<std::string> catalogue_export_columns(measurement::Drive d) {
  std::vector<std::string> v = {"time_s"};
  for (const auto& c : measurement::kChannels) {
    if (c.scope == measurement::Scope::kMeasured && measurement::run_writes(c, d)) {
      v.push_back(measurement::column_name(c));
    }
  }
  return v;
}

TEST(ExportChannels, ClawDriveWritesTheCataloguesMeasurementChannelsFromTheRecording) {
  const Csv csv = record_and_export(true, "claw");
  EXPECT_EQ(csv.names, catalogue_export_columns(measurement::Drive::kClaw));
  ASSERT_EQ(csv.rows.size(), 4u);  // steps 0, 10, 30, 40
  EXPECT_NEAR(csv.at(2, "time_s"), 0.03, 1e-12);
  EXPECT_EQ(csv.at(0, "claw_y_m"), -0.75);
  EXPECT_NEAR(csv.at(0, "deck_roll_deg"), 0.02 * kDeg, 1e-12);
  EXPECT_EQ(csv.at(0, "deck_mu"), 0.8);
  EXPECT_EQ(csv.at(0, "probe_fy_N"), 2500.0);
  EXPECT_NEAR(csv.at(0, "heading_deg"), 0.3 * kDeg, 1e-12);
  EXPECT_NEAR(csv.at(0, "castor_deg"), 3.5 * kDeg - 360.0, 1e-9);
  EXPECT_NEAR(csv.at(1, "pos_x_m"), 1.1, 1e-12);
  EXPECT_EQ(csv.at(0, "defl_tail_y_m"), 0.003);
  EXPECT_EQ(csv.at(0, "fz_right_N"), 2e4);
}

TEST(ExportChannels, CommandDriveAddsTheRsdCommandInForce) {
  const Csv csv = record_and_export(false, "command");
  EXPECT_EQ(csv.names, catalogue_export_columns(measurement::Drive::kCommand));
  ASSERT_EQ(csv.rows.size(), 4u);
  EXPECT_EQ(csv.at(0, "rsd_cmd_vx_mps"), 0.2);
  EXPECT_EQ(csv.at(1, "rsd_cmd_vy_mps"), -0.1);
  EXPECT_EQ(csv.at(2, "rsd_cmd_vx_mps"), 0.0);  // held from step 30
}

}  // namespace
}  // namespace deckhand
