// RsdCommand's EXCLUSIVE ownership (deckhand_profiles.xml, docs/dds_contract.md "Who
// commands"), over real DDS in one process, default profile (loopback + SHM), domains 84..86, 89:
// a reader with the topic's QoS takes a vehicle's commands only from the strongest live
// writer; lowering the owner's strength at run time (DataWriter::set_qos) hands the vehicle
// back although the owner keeps writing; a reader with the recorder's QoS records only the
// owner's stream and the releasing owner's vehicle goes back; a SHARED profile is refused;
// the owner's unread command survives a weaker writer's later sample (reader depth 8).
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>
#include <thread>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "dds_test_support.hpp"
#include "deckhand/dds/dds_error.hpp"
#include "deckhand/dds/reader.hpp"
#include "deckhand/dds/reader_thread.hpp"
#include "deckhand/dds/writer.hpp"

namespace {

using namespace deckhand::dds;
using deckhand::dds::testing::DdsTest;
using deckhand::dds::testing::eventually;
using deckhand::msg::RsdCommand;
using std::chrono::milliseconds;

constexpr std::uint32_t kVehicle = 1;

RsdCommand command(const char* source, double vx) {
  RsdCommand c;
  c.vehicle_id(kVehicle);
  c.carriage_vx_cmd_mps(vx);
  c.hold(false);
  c.source(source);
  return c;
}

// Two controllers writing the same vehicle every 2 ms from their own participants (as two
// processes would): "rsd_controller" at the profile's base strength and "station".
class TwoControllers : public DdsTest {
 protected:
  void start(std::uint32_t domain) {
    // Several participants of one process: Fast DDS 2.9.1 can deadlock delivering liveliness
    // (WLP) messages intraprocess between two of them (each holds its PDP mutex and waits for
    // the other's; seen once in ~10 runs of this suite, gdb). Processes never share that path;
    // here samples go through SHM / UDP as between processes.
    eprosima::fastrtps::LibrarySettingsAttributes lib;
    lib.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(lib);
    base_p_ = std::make_unique<Participant>(options(domain, "rsd_controller"));
    strong_p_ = std::make_unique<Participant>(options(domain, "station"));
    base_ = std::make_unique<Writer<RsdCommand>>(*base_p_);
    strong_ = std::make_unique<Writer<RsdCommand>>(*strong_p_);
  }
  // Both write for `duration` (the strong one only while `strong_writes`), the consumer
  // counting the sources it takes in that time. The expected owner writes first: a reader
  // with a deadline (sim_core's, 20 ms) drops an owner that a descheduled test thread left
  // silent that long, and the first writer after that takes the free vehicle (DDS
  // behaviour, docs/dds_contract.md), which would mix a sample of the other in.
  template <class Take>
  std::map<std::string, int> run(milliseconds duration, bool strong_writes, Take take, bool strong_first = true) {
    std::map<std::string, int> seen;
    const RsdCommand a = command("rsd_controller", 0.1), b = command("station", -0.1);
    const auto end = std::chrono::steady_clock::now() + duration;
    while (std::chrono::steady_clock::now() < end) {
      if (strong_writes && strong_first) strong_->write(b);
      base_->write(a);
      if (strong_writes && !strong_first) strong_->write(b);
      std::this_thread::sleep_for(milliseconds(2));
      RsdCommand got;
      while (take(got)) ++seen[std::string(got.source().c_str())];
    }
    return seen;
  }
  std::unique_ptr<Participant> base_p_, strong_p_;
  std::unique_ptr<Writer<RsdCommand>> base_, strong_;
};

TEST_F(TwoControllers, ProfilesGiveRsdCommandExclusiveOwnershipAndTheBaseStrength) {
  start(84);
  EXPECT_EQ(base_->profile(), "deckhand_command_writer");
  EXPECT_EQ(base_->ownership_strength(), kCommandBaseStrength);
  EXPECT_TRUE(base_->set_ownership_strength(kCommandTakeoverStrength));
  EXPECT_EQ(base_->ownership_strength(), kCommandTakeoverStrength);
  // A SHARED profile on the exclusive topic would match nobody: refused with its name.
  EXPECT_THROW(Writer<RsdCommand>(*base_p_, "deckhand_frame_writer"), DdsError);
  EXPECT_THROW(Reader<RsdCommand>(*base_p_, "deckhand_frame_reader"), DdsError);
  // The lockstep, recorder and replay roles map to their EXCLUSIVE variants.
  EXPECT_EQ(Writer<RsdCommand>(*base_p_, kLockstepWriterProfile).profile(), "deckhand_lockstep_command_writer");
  EXPECT_EQ(Reader<RsdCommand>(*base_p_, kRecorderReaderProfile).profile(), "deckhand_recorder_command_reader");
}

// sim_core's command reader (Reader<RsdCommand> with the topic's profile, ReaderThread polled
// per vehicle): once the stronger writer's first command arrived, only its commands come.
// Lowering its strength below the base at run time hands the vehicle back to the base
// writer although the stronger one keeps writing.
TEST_F(TwoControllers, CoreReaderTakesOnlyTheStrongerWriterAndLoweredStrengthHandsBack) {
  start(85);
  ASSERT_TRUE(strong_->set_ownership_strength(kCommandTakeoverStrength));
  Participant core(options(85, "sim_core"));
  Reader<RsdCommand> reader(core);
  ReaderThread<RsdCommand> commands(reader, {kVehicle});
  ASSERT_TRUE(base_->wait_for_readers(1, milliseconds(10000)));
  ASSERT_TRUE(strong_->wait_for_readers(1, milliseconds(10000)));
  auto take = [&](RsdCommand& c) { return commands.take(kVehicle, c); };

  // Until the reader has both writers' discovery data, the base writer may own for a moment.
  ASSERT_TRUE(eventually([&] { return run(milliseconds(20), true, take)["station"] > 0; }, milliseconds(10000)));
  const auto owned = run(milliseconds(600), true, take);
  EXPECT_GT(owned.count("station") ? owned.at("station") : 0, 20);
  EXPECT_EQ(owned.count("rsd_controller"), 0u) << "the weaker writer's commands reached the core";

  ASSERT_TRUE(strong_->set_ownership_strength(kCommandBaseStrength / 2));
  ASSERT_TRUE(eventually([&] { return run(milliseconds(20), true, take, false)["rsd_controller"] > 0; },
                         milliseconds(10000)));
  const auto back = run(milliseconds(600), true, take, false);
  EXPECT_GT(back.count("rsd_controller") ? back.at("rsd_controller") : 0, 20);
  EXPECT_EQ(back.count("station"), 0u) << "the lowered writer still owns the vehicle";
}

// The recorder's QoS (deckhand_recorder_command_reader, with sim_core's 20 ms deadline)
// records the owner's stream only; when the owner unregisters the vehicle and goes silent
// (the station on release), the base writer's commands are recorded again.
TEST_F(TwoControllers, RecorderReaderFollowsTheOwnerAndTheReleasingOwnerHandsBack) {
  start(86);
  ASSERT_TRUE(strong_->set_ownership_strength(kCommandTakeoverStrength));
  Participant rec(options(86, "recorder"));
  Reader<RsdCommand> reader(rec, kRecorderReaderProfile);
  ASSERT_TRUE(base_->wait_for_readers(1, milliseconds(10000)));
  ASSERT_TRUE(strong_->wait_for_readers(1, milliseconds(10000)));
  auto take = [&](RsdCommand& c) { return reader.take_next(c); };

  ASSERT_TRUE(eventually([&] { return run(milliseconds(20), true, take)["station"] > 0; }, milliseconds(10000)));
  const auto owned = run(milliseconds(400), true, take);
  EXPECT_GT(owned.count("station") ? owned.at("station") : 0, 20);
  EXPECT_EQ(owned.count("rsd_controller"), 0u);

  ASSERT_TRUE(strong_->unregister(command("station", 0.0)));
  ASSERT_TRUE(eventually([&] { return run(milliseconds(20), false, take)["rsd_controller"] > 0; },
                         milliseconds(10000)));
  const auto back = run(milliseconds(300), false, take);
  EXPECT_GT(back.count("rsd_controller") ? back.at("rsd_controller") : 0, 20);
}

}  // namespace
namespace {

// Fast DDS 2.9.1 stores a sample in the reader's history (KEEP_LAST: replacing the oldest when
// full) before it checks ownership: with the depth 1 of the frame topics, a weaker writer's
// sample arriving before the take evicted the owner's unread command, then was dropped
// itself, and the reader got nothing. deckhand_command_reader keeps 8; both writers write
// before each take here, the owner first (as a 100 Hz station and a 1 kHz controller do).
TEST_F(TwoControllers, OwnersUnreadCommandSurvivesAWeakerWritersLaterSample) {
  start(89);
  ASSERT_TRUE(strong_->set_ownership_strength(kCommandTakeoverStrength));
  Participant core(options(89, "sim_core"));
  Reader<RsdCommand> reader(core);
  ASSERT_TRUE(base_->wait_for_readers(1, milliseconds(10000)));
  ASSERT_TRUE(strong_->wait_for_readers(1, milliseconds(10000)));
  auto take = [&](RsdCommand& c) { return reader.take_next(c); };
  ASSERT_TRUE(eventually([&] { return run(milliseconds(20), true, take)["station"] > 0; }, milliseconds(10000)));
  std::map<std::string, int> seen;
  const RsdCommand a = command("rsd_controller", 0.1), b = command("station", -0.1);
  for (int i = 0; i < 150; ++i) {
    strong_->write(b);
    base_->write(a);
    std::this_thread::sleep_for(milliseconds(2));
    RsdCommand got;
    while (reader.take_next(got)) ++seen[std::string(got.source().c_str())];
  }
  EXPECT_GT(seen["station"], 100) << "the owner's commands were lost";
  EXPECT_EQ(seen["rsd_controller"], 0);
}

}  // namespace
