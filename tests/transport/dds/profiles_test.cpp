// The QoS profiles file: where it comes from, errors that name it, and the shipped profiles
// themselves (every role present, the timing choices in force, each writer/reader pair
// compatible -- an incompatible pair would silently never match).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "dds_test_support.hpp"
#include "deckhand/dds/dds_error.hpp"
#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/profiles.hpp"
#include "deckhand/dds/reader.hpp"
#include "deckhand/dds/writer.hpp"

namespace {

using namespace deckhand::dds;
using deckhand::dds::testing::DdsTest;
using deckhand::dds::testing::ScopedEnv;
namespace fdds = eprosima::fastdds::dds;

class Profiles : public DdsTest {};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const DdsError& e) {
    return e.what();
  }
  return "";
}

TEST_F(Profiles, MissingFileIsAnErrorNamingTheFile) {
  ParticipantOptions o = options(110);
  o.profiles_file = "/nonexistent/deckhand_qos.xml";
  const std::string message = error_of([&] { Participant p(o); });
  EXPECT_NE(message.find("/nonexistent/deckhand_qos.xml"), std::string::npos) << message;
}

TEST_F(Profiles, EnvironmentVariableIsUsedAndNamedInTheError) {
  ScopedEnv env(kProfilesEnv, "/nonexistent/from_env.xml");
  EXPECT_EQ(resolve_profiles_file(""), "/nonexistent/from_env.xml");
  EXPECT_EQ(resolve_profiles_file("/explicit.xml"), "/explicit.xml");  // argument wins
  const std::string message = error_of([&] { Participant p(options(110)); });
  EXPECT_NE(message.find("/nonexistent/from_env.xml"), std::string::npos) << message;
  EXPECT_NE(message.find("$DECKHAND_DDS_PROFILES"), std::string::npos) << message;
}

TEST_F(Profiles, BuiltInDefaultIsTheShippedFile) {
  unsetenv(kProfilesEnv);
  EXPECT_EQ(resolve_profiles_file(""), std::string(DECKHAND_DDS_PROFILES_FILE));
}

TEST_F(Profiles, MalformedFileIsRejectedWithItsName) {
  char path[] = "/tmp/deckhand_bad_profiles_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  close(fd);
  std::ofstream(path) << "<dds><profiles><participant profile_name=\"x\"><rtps>"
                         "<useBuiltinTransports>maybe</useBuiltinTransports>"
                         "</rtps></participant></profiles>";  // unclosed <dds>
  ParticipantOptions o = options(110);
  o.profiles_file = path;
  const std::string message = error_of([&] { Participant p(o); });
  std::remove(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("rejected"), std::string::npos) << message;
}

TEST_F(Profiles, UnknownProfilesAreNamed) {
  ParticipantOptions o = options(110);
  o.profile = "no_such_participant";
  std::string message = error_of([&] { Participant p(o); });
  EXPECT_NE(message.find("no_such_participant"), std::string::npos) << message;
  EXPECT_NE(message.find(DECKHAND_DDS_PROFILES_FILE), std::string::npos) << message;

  Participant p(options(110));
  message = error_of([&] { Writer<deckhand::msg::VehicleState> w(p, "no_such_writer"); });
  EXPECT_NE(message.find("no_such_writer"), std::string::npos) << message;
  message = error_of([&] { Reader<deckhand::msg::VehicleState> r(p, "no_such_reader"); });
  EXPECT_NE(message.find("no_such_reader"), std::string::npos) << message;
}

TEST_F(Profiles, DomainIdFromArgumentThenEnvironmentThenZero) {
  {
    use_domain(111);
    ScopedEnv env(kDomainEnv, "111");
    EXPECT_EQ(resolve_domain_id(std::nullopt), 111u);
    EXPECT_EQ(resolve_domain_id(7u), 7u);
    ParticipantOptions o;
    Participant p(o);
    EXPECT_EQ(p.domain_id(), 111u);
  }
  unsetenv(kDomainEnv);
  EXPECT_EQ(resolve_domain_id(std::nullopt), 0u);
}

TEST_F(Profiles, BadDomainIdIsRejected) {
  {
    ScopedEnv env(kDomainEnv, "12abc");
    const std::string message = error_of([] { resolve_domain_id(std::nullopt); });
    EXPECT_NE(message.find("12abc"), std::string::npos) << message;
  }
  EXPECT_THROW(resolve_domain_id(233u), DdsError);
}

// ---- the shipped file ----

// Profiles are read through a participant's publisher/subscriber (Fast DDS 2.9 has no
// factory-level data writer/reader profile query).
fdds::DataWriterQos writer_qos(Participant& p, const std::string& profile) {
  fdds::DataWriterQos qos;
  EXPECT_EQ(p.publisher()->get_datawriter_qos_from_profile(profile, qos),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      << profile;
  return qos;
}

fdds::DataReaderQos reader_qos(Participant& p, const std::string& profile) {
  fdds::DataReaderQos qos;
  EXPECT_EQ(p.subscriber()->get_datareader_qos_from_profile(profile, qos),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      << profile;
  return qos;
}

// The DDS request/offer rules for the policies the profiles set.
void expect_compatible(Participant& p, const std::string& w, const std::string& r) {
  const fdds::DataWriterQos wq = writer_qos(p, w);
  const fdds::DataReaderQos rq = reader_qos(p, r);
  SCOPED_TRACE(w + " -> " + r);
  EXPECT_GE(wq.reliability().kind, rq.reliability().kind);  // BEST_EFFORT < RELIABLE
  EXPECT_GE(wq.durability().kind, rq.durability().kind);
  EXPECT_LE(wq.deadline().period, rq.deadline().period);
  EXPECT_GE(wq.liveliness().kind, rq.liveliness().kind);
  EXPECT_LE(wq.liveliness().lease_duration, rq.liveliness().lease_duration);
  EXPECT_EQ(wq.ownership().kind, rq.ownership().kind);  // EXCLUSIVE matches only EXCLUSIVE
}

TEST_F(Profiles, EveryWriterReaderPairOfTheContractIsCompatible) {
  Participant p(options(112));
  expect_compatible(p, TopicTraits<deckhand::msg::VehicleState>::writer_profile,
                    TopicTraits<deckhand::msg::VehicleState>::reader_profile);
  expect_compatible(p, TopicTraits<deckhand::msg::RsdCommand>::writer_profile,
                    TopicTraits<deckhand::msg::RsdCommand>::reader_profile);
  expect_compatible(p, TopicTraits<deckhand::msg::SimControl>::writer_profile,
                    TopicTraits<deckhand::msg::SimControl>::reader_profile);
  expect_compatible(p, TopicTraits<deckhand::msg::Health>::writer_profile,
                    TopicTraits<deckhand::msg::Health>::reader_profile);
  expect_compatible(p, kLockstepWriterProfile, kLockstepReaderProfile);
  // The recorder hears every writer; replay feeds every best-effort reader.
  for (const char* w : {"deckhand_frame_writer", "deckhand_control_writer", "deckhand_stream_writer",
                        "deckhand_lockstep_writer"}) {
    expect_compatible(p, w, kRecorderReaderProfile);
  }
  for (const char* r : {"deckhand_frame_reader", "deckhand_stream_reader"}) {
    expect_compatible(p, kReplayWriterProfile, r);
  }
  // RsdCommand (EXCLUSIVE ownership): every role through endpoint_profile().
  const std::string cmd = TopicTraits<deckhand::msg::RsdCommand>::topic;
  expect_compatible(p, endpoint_profile(cmd, kLockstepWriterProfile), endpoint_profile(cmd, kLockstepReaderProfile));
  for (const char* w : {TopicTraits<deckhand::msg::RsdCommand>::writer_profile, kLockstepWriterProfile,
                        kReplayWriterProfile}) {
    expect_compatible(p, endpoint_profile(cmd, w), endpoint_profile(cmd, kRecorderReaderProfile));
    EXPECT_EQ(writer_qos(p, endpoint_profile(cmd, w)).ownership().kind, fdds::EXCLUSIVE_OWNERSHIP_QOS) << w;
    EXPECT_EQ(writer_qos(p, endpoint_profile(cmd, w)).ownership_strength().value, kCommandBaseStrength) << w;
  }
  expect_compatible(p, endpoint_profile(cmd, kReplayWriterProfile), TopicTraits<deckhand::msg::RsdCommand>::reader_profile);
}

// Fast DDS checks some QoS only when an endpoint is created (e.g. max_samples >=
// max_instances * max_samples_per_instance): create one endpoint per shipped profile.
TEST_F(Profiles, EveryShippedEndpointProfileCreatesAnEndpoint) {
  Participant p(options(114));
  for (const char* w : {"deckhand_frame_writer", "deckhand_command_writer", "deckhand_control_writer",
                        "deckhand_stream_writer", "deckhand_lockstep_writer", "deckhand_replay_writer",
                        "deckhand_lockstep_command_writer", "deckhand_replay_command_writer"}) {
    EXPECT_NO_THROW(Writer<deckhand::msg::SimControl>(p, w)) << w;
  }
  for (const char* r : {"deckhand_frame_reader", "deckhand_command_reader", "deckhand_control_reader",
                        "deckhand_stream_reader", "deckhand_lockstep_reader", "deckhand_recorder_reader",
                        "deckhand_lockstep_command_reader", "deckhand_recorder_command_reader"}) {
    EXPECT_NO_THROW(Reader<deckhand::msg::SimControl>(p, r)) << r;
  }
}

TEST_F(Profiles, FrameTopicsAreBestEffortNewestOnlyPreallocatedWithDeadlineAndLiveliness) {
  Participant participant(options(113));
  for (const char* p : {"deckhand_frame_writer", "deckhand_command_writer"}) {
    const fdds::DataWriterQos q = writer_qos(participant, p);
    SCOPED_TRACE(p);
    EXPECT_EQ(q.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
    EXPECT_EQ(q.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(q.history().depth, 1);
    EXPECT_EQ(q.endpoint().history_memory_policy, eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE);
    EXPECT_LE(q.resource_limits().max_instances, 64);
    EXPECT_EQ(q.liveliness().kind, fdds::AUTOMATIC_LIVELINESS_QOS);
    EXPECT_EQ(q.liveliness().lease_duration, eprosima::fastrtps::Duration_t(0, 300000000));
    EXPECT_FALSE(q.deadline().period == eprosima::fastrtps::c_TimeInfinite);
  }
  EXPECT_EQ(writer_qos(participant, "deckhand_frame_writer").deadline().period, eprosima::fastrtps::Duration_t(0, 5000000));
  const fdds::DataReaderQos control = reader_qos(participant, "deckhand_control_reader");
  EXPECT_EQ(control.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(control.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
}

TEST_F(Profiles, LocalProfileUsesLoopbackUdpAndSharedMemoryOnly) {
  load_profiles_file(DECKHAND_DDS_PROFILES_FILE);
  fdds::DomainParticipantQos q;
  ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(kLocalProfile, q),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(q.transport().use_builtin_transports);
  ASSERT_EQ(q.transport().user_transports.size(), 2u);
  int udp = 0;
  for (const auto& t : q.transport().user_transports) {
    if (auto u = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      ++udp;
      EXPECT_EQ(u->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
    }
  }
  EXPECT_EQ(udp, 1);
  EXPECT_TRUE(q.wire_protocol().builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_FALSE(q.wire_protocol().builtin.initialPeersList.empty());
}

}  // namespace
