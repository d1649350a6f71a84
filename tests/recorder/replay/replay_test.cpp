// Replay drives consumers exactly as the live system did: the replayed VehicleState stream,
// recorded by a second recorder, equals the first recording sample for sample (bytes and
// order), and the scripted rsd_controller fed the replayed RsdState of a lockstep run publishes
// the very commands it published live.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <thread>

#include "../support/recording_support.hpp"

namespace deckhand::testing {
namespace {

class ReplayTest : public RecorderSystemTest {
 protected:
  // A lockstep run of `seconds` with the scripted controller, recorded to rec.mcap.
  void record_live_run(const std::string& seconds) {
    const pid_t launcher = start_cli(
        "launch", {"launch", scenario("case3_straighten"), "--mode", "lockstep", "--duration", seconds, "--controller",
                   "scripted", "--domain", std::to_string(domain_), "--no-progress", "--log-dir", path("logs"),
                   "--record", path("rec.mcap")});
    ASSERT_TRUE(finish(launcher, std::chrono::seconds(60)).ok()) << read_file(path("launch.log"));
  }
  // A second recorder (replayed.mcap), returned once it has joined.
  pid_t start_second_recorder(const std::vector<std::string>& extra) {
    return start_recorder("record2", path("replayed.mcap"), extra);
  }
  void stop_second_recorder(pid_t rec) { stop_recorder(rec, "record2"); }
};

TEST_F(ReplayTest, ReplayedVehicleStateStreamEqualsTheRecordedOneSampleForSample) {
  record_live_run("2");
  const pid_t rec = start_second_recorder({});
  const pid_t rp = start_cli("replay", {"replay", path("rec.mcap"), "--rate", "2", "--wait-readers", "1", "--quiet", "--no-keys"});
  ASSERT_TRUE(finish(rp, std::chrono::seconds(60)).ok()) << read_file(path("replay.log"));
  stop_second_recorder(rec);

  const auto original = mcap::McapReader::open(path("rec.mcap"));
  const auto replayed = mcap::McapReader::open(path("replayed.mcap"));
  const auto a = recorded(original, "deckhand/VehicleState");
  const auto b = recorded(replayed, "deckhand/VehicleState");
  ASSERT_EQ(a.size(), 2001u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].bytes, b[i].bytes) << "sample " << i;
  // Timing: the replayed stream spans the recorded one divided by the rate (10 % plus 0.1 s for
  // a late last sample on a loaded 2-core machine: rate 1 would still be twice as long).
  const double span_a = static_cast<double>(a.back().log_time_ns - a.front().log_time_ns) * 1e-9;
  const double span_b = static_cast<double>(b.back().log_time_ns - b.front().log_time_ns) * 1e-9;
  EXPECT_NEAR(span_b, span_a / 2.0, 0.1 * span_a / 2.0 + 0.1);
  // The replay's clock was published.
  EXPECT_GT(recorded(replayed, "deckhand/SimClock").size(), 10u);
}

TEST_F(ReplayTest, ControllerFedAReplayOfALockstepRunPublishesTheSameCommandsAsLive) {
  record_live_run("2");
  // The controller under test, in lockstep (reliable) QoS, reads only the replay; the replay
  // waits for each command as the lockstep core did (--await), so no sample is overwritten in
  // the controller's reader history however the machine is loaded.
  const pid_t ctl = start("rsd_controller", {scenario("case3_straighten"), "--mode", "scripted", "--lockstep", "--quiet"});
  const pid_t rec = start_second_recorder({"--topics", "RsdCommand"});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // recorder and controller discover each other
  const pid_t rp = start_cli("replay", {"replay", path("rec.mcap"), "--topics", "RsdState", "--qos", "lockstep", "--rate",
                                        "1", "--wait-readers", "1", "--await", "RsdCommand", "--quiet", "--no-keys"});
  ASSERT_TRUE(finish(rp, std::chrono::seconds(60)).ok()) << read_file(path("replay.log"));
  stop_second_recorder(rec);
  set_.signal(ctl, SIGINT);

  const auto live = recorded(mcap::McapReader::open(path("rec.mcap")), "deckhand/RsdCommand");
  const auto again = recorded(mcap::McapReader::open(path("replayed.mcap")), "deckhand/RsdCommand");
  ASSERT_EQ(live.size(), 2001u);
  ASSERT_EQ(again.size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i) ASSERT_EQ(again[i].bytes, live[i].bytes) << "command " << i;
}

}  // namespace
}  // namespace deckhand::testing
