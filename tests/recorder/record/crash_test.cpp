// Crash safety: a recorder killed with SIGKILL in the middle of a real-time run leaves a
// `.part` file that `deckhand mcap recover` turns into an indexed file holding every sample up
// to at most one flush period before the kill.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <thread>

#include "../support/recording_support.hpp"

namespace deckhand::testing {
namespace {

TEST_F(RecorderSystemTest, KilledRecorderLeavesAFileRecoverableUpToOneFlushPeriodBeforeTheKill) {
  constexpr double kFlushPeriod_s = 0.25;
  const std::string sc = scenario("case3_straighten");
  start("tire_service", {"--scenario", sc, "--quiet"});
  const pid_t rec = start_cli("record", {"record", "--out", path("rec.mcap"), "--flush-period", "0.25", "--quiet",
                                         "--ready-file", path("gate")});
  ASSERT_TRUE(wait_for_file(path("rec.mcap.part"), std::chrono::seconds(20))) << read_file(path("record.log"));
  const pid_t core = start("sim_core", {sc, "--mode", "realtime", "--duration", "4", "--quiet", "--extra-readers", "1",
                                        "--start-gate", path("gate")});
  // Kill once the run is well under way (the core needs up to ~1 s for discovery).
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  const std::uint64_t killed_ns = wall_ns();
  set_.signal(rec, SIGKILL);
  const auto re = set_.wait(rec, std::chrono::seconds(5));
  ASSERT_TRUE(re.has_value());
  EXPECT_EQ(re->signal, SIGKILL);
  finish(core, std::chrono::seconds(30));

  ASSERT_TRUE(std::filesystem::exists(path("rec.mcap.part")));
  EXPECT_FALSE(std::filesystem::exists(path("rec.mcap")));
  const pid_t recover = start_cli("recover", {"mcap", "recover", path("rec.mcap.part"), "--out", path("rec.mcap")});
  const launch::ProcessExit e = finish(recover, std::chrono::seconds(30));
  ASSERT_TRUE(e.ok()) << read_file(path("recover.log"));

  const auto r = mcap::McapReader::open(path("rec.mcap"));
  EXPECT_TRUE(r.indexed());
  const auto msgs = recorded(r, "deckhand/VehicleState");
  ASSERT_GT(msgs.size(), 200u);
  EXPECT_EQ(sequence_gaps(msgs), 0u) << "every sample up to the last flushed chunk";
  const auto steps = recorded_steps<msg::VehicleState>(r);
  EXPECT_EQ(steps.front(), 0u);
  std::uint64_t last_log_ns = 0;
  for (const auto& m : msgs) last_log_ns = std::max(last_log_ns, m.log_time_ns);
  // Lost: at most the open chunk, i.e. one flush period (plus the recorder loop's 50 ms wake-up
  // and scheduling slack on a loaded machine).
  const double lost_s = static_cast<double>(killed_ns - last_log_ns) * 1e-9;
  EXPECT_LT(lost_s, kFlushPeriod_s + 0.2) << "last recovered message " << lost_s << " s before the kill";
  EXPECT_GT(lost_s, 0.0);
}

}  // namespace
}  // namespace deckhand::testing
