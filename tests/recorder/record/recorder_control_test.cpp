// The recorder's controls end to end: a `deckhand record` child fed by a VehicleState writer in
// the test process. Pause (SIGUSR2 and SimControl recorder_pause) records nothing while paused
// and reports the samples it skipped as "discarded while paused", not lost; the event window
// writes exactly the last N s when an event is marked; rotation by size and by duration gives
// files that each open and together hold every sample once.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <regex>
#include <set>

#include "../support/recording_support.hpp"

namespace deckhand::testing {
namespace {

constexpr double kRate_Hz = 1000.0;

std::uint64_t number_after(const std::string& text, const std::string& key) {
  const auto p = text.find(key);
  return p == std::string::npos ? 0 : std::strtoull(text.c_str() + p + key.size(), nullptr, 10);
}

// The samples published after the recorder's reader had matched the writer: a writer's DDS
// sequence numbers start at 1, and the first samples may go out before the reader side of the
// match is complete (the writer's side is what wait_for_readers sees); they are not losses.
std::uint64_t published_since(std::uint32_t first_recorded, std::uint64_t published) {
  EXPECT_LT(first_recorded, 200u) << "the recorder joined late";
  return published - (first_recorded - 1);
}

// The recorder's reader has matched the publisher: the writer's side (wait_for_readers), then
// time for the reader's side of the match.
void wait_until_matched(StatePublisher& pub) {
  ASSERT_TRUE(pub.wait_for_readers(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

// A pause leaves exactly one hole in the recorded sequence numbers, as long as the number of
// samples the recorder says it discarded while paused, and nothing else is missing.
void expect_one_paused_hole(const std::vector<std::uint32_t>& seq, std::uint64_t published_total,
                            const std::string& report) {
  ASSERT_FALSE(seq.empty()) << report;
  const std::uint64_t published = published_since(seq.front(), published_total);
  const std::uint64_t discarded = number_after(report, "discarded while paused ");
  EXPECT_GT(discarded, 0u) << report;
  EXPECT_NE(report.find("record: nothing lost"), std::string::npos) << report;
  EXPECT_EQ(seq.size() + discarded, published) << report;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> holes;  // (last before, first after)
  for (std::size_t i = 1; i < seq.size(); ++i) {
    ASSERT_NE(seq[i], seq[i - 1]) << "sample recorded twice";
    if (seq[i] != seq[i - 1] + 1) holes.emplace_back(seq[i - 1], seq[i]);
  }
  ASSERT_EQ(holes.size(), 1u) << report;
  EXPECT_EQ(holes[0].second - holes[0].first - 1, discarded);
  EXPECT_EQ(seq.back() - seq.front() + 1, published) << "first and last sample recorded";
}

TEST_F(RecorderSystemTest, PauseBySigusr2RecordsNothingWhilePausedAndCountsTheGapAsPaused) {
  StatePublisher pub(domain_);
  const pid_t rec = start_recorder("record", path("rec.mcap"), {"--topics", "VehicleState"});
  ASSERT_NO_FATAL_FAILURE(wait_until_matched(pub));
  constexpr std::uint64_t kN = 2000;
  const std::uint64_t sent = pub.publish(kN, kRate_Hz, [&](std::uint64_t k) {
    if (k == 500 || k == 1500) set_.signal(rec, SIGUSR2);  // pause for 1 s, then resume
  });
  ASSERT_EQ(sent, kN);
  const std::string report = stop_recorder(rec, "record");
  const auto seq = sorted_sequences(recorded(mcap::McapReader::open(path("rec.mcap")), "deckhand/VehicleState"));
  expect_one_paused_hole(seq, kN, report);
}

TEST_F(RecorderSystemTest, PauseBySimControlRecordsNothingWhilePausedAndIgnoresTheCoresPause) {
  StatePublisher pub(domain_);
  dds::Writer<msg::SimControl> control(pub.participant());
  const pid_t rec = start_recorder("record", path("rec.mcap"), {"--topics", "VehicleState"});
  ASSERT_NO_FATAL_FAILURE(wait_until_matched(pub));
  ASSERT_TRUE(control.wait_for_readers(1, std::chrono::seconds(20)));  // the recorder's SimControl listener
  msg::SimControl c;
  c.vehicle_id(0);
  std::uint64_t sequence = 0;
  auto send = [&](msg::SimCommand command, const std::string& argument, double value) {
    c.sequence_number(++sequence);
    c.command(command);
    c.argument(argument);
    c.value(value);
    EXPECT_TRUE(control.write(c));
  };
  constexpr std::uint64_t kN = 2000;
  const std::uint64_t sent = pub.publish(kN, kRate_Hz, [&](std::uint64_t k) {
    if (k == 100) send(msg::SimCommand::PAUSE, "", 0.0);  // the core's pause: not the recorder's
    if (k == 700) send(msg::SimCommand::SET_PARAMETER, "recorder_pause", 1.0);
    if (k == 1500) send(msg::SimCommand::SET_PARAMETER, "recorder_pause", 0.0);
  });
  ASSERT_EQ(sent, kN);
  const std::string report = stop_recorder(rec, "record");
  EXPECT_NE(report.find("2 SimControl commands"), std::string::npos) << report;
  const auto seq = sorted_sequences(recorded(mcap::McapReader::open(path("rec.mcap")), "deckhand/VehicleState"));
  expect_one_paused_hole(seq, kN, report);
  // Recording went on well past the core's PAUSE (sent 600 samples = 0.6 s before the recorder's).
  for (std::size_t i = 1; i < seq.size(); ++i) {
    if (seq[i] != seq[i - 1] + 1) {
      EXPECT_GT(seq[i - 1] - seq.front(), 100u) << "paused by the core's PAUSE";
    }
  }
}

TEST_F(RecorderSystemTest, EventMarkWritesExactlyTheLastWindowOfSamples) {
  constexpr double kWindow_s = 0.5;
  StatePublisher pub(domain_);
  const pid_t rec = start_recorder("record", path("rec.mcap"), {"--topics", "VehicleState", "--event-window", "0.5"});
  ASSERT_NO_FATAL_FAILURE(wait_until_matched(pub));
  constexpr std::uint64_t kN = 1500;
  ASSERT_EQ(pub.publish(kN, kRate_Hz), kN);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the window ends at the newest sample, not the mark
  set_.signal(rec, SIGUSR1);
  const std::string report = stop_recorder(rec, "record", std::chrono::milliseconds(500));
  const auto r = mcap::McapReader::open(path("rec.mcap"));
  const auto msgs = recorded(r, "deckhand/VehicleState");
  ASSERT_FALSE(msgs.empty()) << report;
  EXPECT_EQ(recorded(r, "deckhand/recorder/event").size(), 1u);
  const auto seq = sorted_sequences(msgs);
  // Contiguous, ending with the last sample published, and spanning at most the window.
  for (std::size_t i = 1; i < seq.size(); ++i) ASSERT_EQ(seq[i], seq[i - 1] + 1) << "hole in the window";
  std::uint64_t lo = msgs.front().log_time_ns, hi = lo;
  for (const auto& m : msgs) {
    lo = std::min(lo, m.log_time_ns);
    hi = std::max(hi, m.log_time_ns);
  }
  EXPECT_LE(static_cast<double>(hi - lo) * 1e-9, kWindow_s);
  // The window is full: at 1 kHz it holds about 500 samples (more or fewer when reception
  // bunched up or stalled: the window is in reception time), never all of them.
  EXPECT_GE(msgs.size(), 250u);
  EXPECT_LT(msgs.size(), 1000u);
  EXPECT_NE(report.find("record: nothing lost"), std::string::npos) << report;
  // Every sample after the first one kept is there: the recording ends at the newest.
  std::vector<std::uint64_t> steps;
  for (const auto& m : msgs) {
    msg::VehicleState s;
    ASSERT_TRUE(record::decode_cdr(m.bytes.data(), m.bytes.size(), s));
    steps.push_back(s.stamp().step());
  }
  EXPECT_EQ(*std::max_element(steps.begin(), steps.end()), kN - 1);
}

// Every rec_NNNN.mcap file opens (indexed) and the files together hold each sample once.
void expect_split_files_hold_every_sample_once(const std::filesystem::path& dir, std::uint64_t published,
                                               std::size_t min_files) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (std::regex_match(n, std::regex(R"(rec_\d{4}\.mcap)"))) files.push_back(e.path().string());
    EXPECT_EQ(n.find(".part"), std::string::npos) << n << " left unclosed";
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), min_files);
  std::multiset<std::uint32_t> all;
  for (const auto& f : files) {
    const auto r = mcap::McapReader::open(f);
    EXPECT_TRUE(r.indexed()) << f;
    const auto seq = sorted_sequences(recorded(r, "deckhand/VehicleState"));
    EXPECT_FALSE(seq.empty()) << f;
    all.insert(seq.begin(), seq.end());
  }
  ASSERT_FALSE(all.empty());
  ASSERT_EQ(all.size(), published_since(*all.begin(), published));
  std::uint32_t expect = *all.begin();
  for (const std::uint32_t s : all) EXPECT_EQ(s, expect++) << "sample missing or recorded twice";
}

TEST_F(RecorderSystemTest, RotationByDurationGivesFilesThatEachOpenAndTogetherHoldEverySampleOnce) {
  StatePublisher pub(domain_);
  const pid_t rec = start_recorder("record", path("rec.mcap"), {"--topics", "VehicleState", "--split-duration", "0.4"});
  ASSERT_NO_FATAL_FAILURE(wait_until_matched(pub));
  constexpr std::uint64_t kN = 1500;
  ASSERT_EQ(pub.publish(kN, kRate_Hz), kN);
  const std::string report = stop_recorder(rec, "record");
  EXPECT_NE(report.find("record: nothing lost"), std::string::npos) << report;
  expect_split_files_hold_every_sample_once(dir_, kN, 3);  // 1.5 s of log time in files of 0.4 s
}

TEST_F(RecorderSystemTest, RotationBySizeGivesFilesThatEachOpenAndTogetherHoldEverySampleOnce) {
  StatePublisher pub(domain_);
  // ~1 MB of uncompressed VehicleState in chunks of 16 KiB, files of 0.1 MiB.
  const pid_t rec = start_recorder("record", path("rec.mcap"),
                                   {"--topics", "VehicleState", "--split-size", "0.1", "--compression", "none",
                                    "--chunk-size", "16384"});
  ASSERT_NO_FATAL_FAILURE(wait_until_matched(pub));
  constexpr std::uint64_t kN = 1500;
  ASSERT_EQ(pub.publish(kN, kRate_Hz), kN);
  const std::string report = stop_recorder(rec, "record");
  EXPECT_NE(report.find("record: nothing lost"), std::string::npos) << report;
  expect_split_files_hold_every_sample_once(dir_, kN, 5);
}

}  // namespace
}  // namespace deckhand::testing
