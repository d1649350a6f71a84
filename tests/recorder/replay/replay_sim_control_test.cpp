// SimControl steers a replay as the keys do (docs/dds_contract.md, "SimControl for the recorder
// and the replay"): a replay started paused is stepped, sought, played at a rate, paused and
// sought again over SimControl; a second recorder captures what it republished, which must be
// exactly the messages those commands select, in order.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <functional>

#include "../support/recording_support.hpp"
#include "deckhand/dds/reader.hpp"
#include "deckhand/mcap/records.hpp"
#include "deckhand/mcap/writer.hpp"
#include "deckhand/record/idl_text.hpp"
#include "deckhand/record/topic_catalog.hpp"

namespace deckhand::testing {
namespace {

constexpr std::uint64_t kSteps = 2000;  // 2 s of VehicleState at 1 kHz

template <class T>
std::vector<std::uint8_t> encode_cdr(T sample) {
  typename dds::TopicTraits<T>::PubSubType support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(support.serialize(&sample, &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

// A recording of VehicleState steps 0 .. kSteps-1, 1 ms apart in log time, as the recorder writes it.
void write_recording(const std::string& file) {
  const record::ContractTopic* t = record::find_contract_topic("deckhand/VehicleState");
  ASSERT_NE(t, nullptr);
  mcap::McapWriter w(file);
  const std::uint16_t schema = w.add_schema(t->type_name, mcap::kSchemaEncodingOmgIdl, record::idl_text());
  const std::uint16_t channel = w.add_channel(schema, t->topic, mcap::kMessageEncodingCdr);
  const std::uint64_t t0 = wall_ns();
  msg::VehicleState s;
  s.vehicle_id(1);
  for (std::uint64_t k = 0; k < kSteps; ++k) {
    s.stamp().step(k);
    s.stamp().sim_time_s(static_cast<double>(k) * 1e-3);
    const auto bytes = encode_cdr(s);
    const std::uint64_t at = t0 + k * 1000000u;
    w.write(channel, static_cast<std::uint32_t>(k + 1), at, at, bytes.data(), bytes.size());
  }
  w.close();
}

class ReplaySimControlTest : public RecorderSystemTest {
 protected:
  // Takes SimClock samples until `done` holds for one (the newest is kept), at most 20 s.
  bool wait_clock(dds::Reader<msg::SimClock>& clock, const std::function<bool(const msg::SimClock&)>& done) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    msg::SimClock c;
    while (std::chrono::steady_clock::now() < until) {
      while (clock.take_next(c)) {
        last_clock_ = c;
        if (done(c)) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }
  msg::SimClock last_clock_;
};

TEST_F(ReplaySimControlTest, StepSeekRateAndPauseOverSimControlReplayExactlyTheSelectedMessages) {
  write_recording(path("rec.mcap"));
  const pid_t rec = start_recorder("record2", path("replayed.mcap"), {"--topics", "VehicleState"});
  dds::ParticipantOptions po;
  po.name = "test_station";
  po.domain_id = domain_;
  dds::Participant p(po);
  dds::Writer<msg::SimControl> control(p);
  dds::Reader<msg::SimClock> clock(p);
  const pid_t rp = start_cli("replay", {"replay", path("rec.mcap"), "--paused", "--wait-readers", "1", "--quiet",
                                        "--no-keys"});
  ASSERT_TRUE(control.wait_for_readers(1, std::chrono::seconds(20))) << read_file(path("replay.log"));
  msg::SimControl c;
  c.vehicle_id(1);
  std::uint64_t sequence = 0;
  auto send = [&](msg::SimCommand command, const std::string& argument = "", double value = 0.0) {
    c.sequence_number(++sequence);
    c.command(command);
    c.argument(argument);
    c.value(value);
    ASSERT_TRUE(control.write(c));
  };
  using msg::SimCommand;
  // Hand-shake: a matched writer does not yet mean the replay's reader knows this writer (and
  // the clock reader the replay's clock): repeat an idempotent command until its clock is seen.
  std::uint64_t handshakes = 0;
  for (bool seen = false; !seen && handshakes < 100;) {
    send(SimCommand::SET_PARAMETER, "replay_rate", 0.25);
    ++handshakes;
    msg::SimClock k;
    for (int i = 0; i < 100 && !seen; ++i) {
      while (clock.take_next(k)) seen = seen || (k.paused() && k.rate_factor() == 0.25);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  // Paused at the start: three messages, one by one (play-next-message).
  send(SimCommand::SET_PARAMETER, "replay_step", 3.0);
  ASSERT_TRUE(wait_clock(clock, [](const msg::SimClock& k) { return k.paused() && k.stamp().step() == 2; }))
      << "newest step " << last_clock_.stamp().step();
  // A live core's command is refused and changes nothing.
  send(SimCommand::SET_PARAMETER, "deck_mu", 0.3);
  // Seek to 1 s (still paused), then play at half speed.
  send(SimCommand::SET_PARAMETER, "replay_seek_s", 1.0);
  ASSERT_TRUE(wait_clock(clock, [](const msg::SimClock& k) {
    return k.paused() && std::abs(k.stamp().sim_time_s() - 1.0) < 1e-6;
  }));
  send(SimCommand::SET_PARAMETER, "replay_rate", 0.5);
  send(SimCommand::START);
  ASSERT_TRUE(wait_clock(clock, [](const msg::SimClock& k) {
    return !k.paused() && k.rate_factor() == 0.5 && k.stamp().step() >= 1050;
  }));
  // Pause in the middle: the clock says where (the newest step published).
  send(SimCommand::PAUSE);
  ASSERT_TRUE(wait_clock(clock, [](const msg::SimClock& k) { return k.paused(); }));
  const std::uint64_t paused_at = last_clock_.stamp().step();
  ASSERT_LT(paused_at, 1900u) << "the replay ran into the last section before the PAUSE";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // nothing goes out while paused
  // The last 0.1 s at four times real time; the replay ends there.
  send(SimCommand::SET_PARAMETER, "replay_seek_s", 1.9);
  send(SimCommand::SET_PARAMETER, "replay_rate", 4.0);
  send(SimCommand::START);
  const launch::ProcessExit e = finish(rp, std::chrono::seconds(30));
  ASSERT_TRUE(e.ok()) << read_file(path("replay.log"));
  const std::string replay_log = read_file(path("replay.log"));
  // 8 commands, the refused deck_mu, and the hand-shakes that reached it (the first may not).
  const auto at = replay_log.find("SimControl commands applied ");
  ASSERT_NE(at, std::string::npos) << replay_log;
  const std::uint64_t applied = std::strtoull(replay_log.c_str() + at + 28, nullptr, 10);
  EXPECT_GE(applied, 9u) << replay_log;
  EXPECT_LE(applied, 8 + handshakes) << replay_log;
  EXPECT_NE(replay_log.find(", refused 1\n"), std::string::npos) << replay_log;
  stop_recorder(rec, "record2");

  std::vector<std::uint64_t> expected = {0, 1, 2};
  for (std::uint64_t k = 1000; k <= paused_at; ++k) expected.push_back(k);
  for (std::uint64_t k = 1900; k < kSteps; ++k) expected.push_back(k);
  const auto replayed = mcap::McapReader::open(path("replayed.mcap"));
  const auto steps = recorded_steps<msg::VehicleState>(replayed);
  ASSERT_EQ(steps, expected) << "paused at step " << paused_at;
  // Half speed: the played section took at least about twice its recorded span.
  const auto msgs = recorded(replayed, "deckhand/VehicleState");
  const double span_s = static_cast<double>(msgs[3 + (paused_at - 1000)].log_time_ns - msgs[3].log_time_ns) * 1e-9;
  EXPECT_GE(span_s, 1.8 * static_cast<double>(paused_at - 1000) * 1e-3);
}

}  // namespace
}  // namespace deckhand::testing
