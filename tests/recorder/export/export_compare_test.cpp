// A recorded live run goes straight into the workbench: a lockstep run recorded with
// `deckhand launch --record`, exported with `deckhand mcap export`, equals the core's own
// measurement output (--out) on every exported channel, and `deckhand compare` against the same
// scenario passes with a small error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/recording_support.hpp"

namespace deckhand::testing {
namespace {

TEST_F(RecorderSystemTest, ExportedLockstepRecordingEqualsTheCoresOutputAndComparesWithSmallError) {
  const pid_t launcher = start_cli(
      "launch", {"launch", scenario("case3_straighten"), "--mode", "lockstep", "--duration", "5", "--domain",
                 std::to_string(domain_), "--no-progress", "--log-dir", path("logs"), "--record", path("rec.mcap"), "--out",
                 path("live.csv")});
  ASSERT_TRUE(finish(launcher, std::chrono::seconds(60)).ok()) << read_file(path("launch.log"));

  // The recording names its scenario (launch stores it in the channel metadata).
  const pid_t exporter = start_cli("export", {"mcap", "export", path("rec.mcap"), "--out", path("run.csv")});
  ASSERT_TRUE(finish(exporter, std::chrono::seconds(30)).ok()) << read_file(path("export.log"));

  const Csv live = read_csv(path("live.csv"));
  const Csv exported = read_csv(path("run.csv"));
  ASSERT_EQ(exported.rows.size(), live.rows.size()) << read_file(path("launch.log")) << read_file(path("export.log"));
  ASSERT_EQ(exported.rows.size(), 251u);  // 5 s at the scenario's 50 Hz, both ends
  ASSERT_GE(exported.names.size(), 18u);
  for (std::size_t c = 0; c < exported.names.size(); ++c) {
    const std::size_t lc = live.col(exported.names[c]);
    for (std::size_t r = 0; r < exported.rows.size(); ++r) {
      ASSERT_EQ(exported.rows[r][c], live.rows[r][lc]) << exported.names[c] << " row " << r;
    }
  }
  const std::string sidecar = read_file(path("run.yaml"));
  EXPECT_NE(sidecar.find("vehicle: seahawk_dltv"), std::string::npos) << sidecar;
  EXPECT_NE(sidecar.find("recorded live run"), std::string::npos) << sidecar;

  const pid_t compare = start_cli("compare", {"compare", path("run.csv"), "--json", path("cmp.json")});
  ASSERT_TRUE(finish(compare, std::chrono::seconds(60)).ok()) << read_file(path("compare.log"));
  const auto j = nlohmann::json::parse(read_file(path("cmp.json")));
  std::map<std::string, double> nrmse;
  for (const auto& ch : j.at("channels")) nrmse[ch.at("column").get<std::string>()] = ch.at("nrmse").get<double>();
  // The batch model (tires inside the vehicle's right-hand side) against the frame-coupled
  // distributed run of the same scenario: the same motion to well under 0.1 % of its range.
  for (const char* c : {"heading_deg", "castor_deg", "pos_x_m", "pos_y_m", "fz_left_N", "fz_tail_N"}) {
    ASSERT_TRUE(nrmse.count(c)) << c;
    EXPECT_LT(nrmse[c], 0.01) << c;
  }
  EXPECT_LT(nrmse["heading_deg"], 1e-3);
}

}  // namespace
}  // namespace deckhand::testing
