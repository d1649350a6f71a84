// Test support for recorder system tests: the recorded messages of a topic, decoded, the
// multi-process fixture on the recorder's DDS domains (50..79) with a `deckhand record` child,
// and a VehicleState publisher in the test process (the live side, with its own sequence).
#pragma once

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "../../sim_core/node/system_fixture.hpp"
#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/writer.hpp"
#include "deckhand/mcap/reader.hpp"
#include "deckhand/record/cdr_decode.hpp"

namespace deckhand::testing {

inline std::uint64_t wall_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

inline bool wait_for_file(const std::string& p, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!std::filesystem::exists(p)) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

class RecorderSystemTest : public SystemTest {
 protected:
  std::uint32_t domain_base() const override { return 50; }
  std::uint32_t domain_count() const override { return 30; }
  // The deckhand tool (build/cli/deckhand) as a child process, log in the test folder.
  pid_t start_cli(const std::string& log_name, std::vector<std::string> args) {
    launch::ProcessSpec s{log_name, DECKHAND_CLI, std::move(args), env(), path(log_name + ".log"), "stdout"};
    return set_.start(s);
  }
  // `deckhand record --out <out> --quiet <extra>`, returned once its first file exists.
  pid_t start_recorder(const std::string& log_name, const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"record", "--out", out, "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const pid_t rec = start_cli(log_name, args);
    // The first file: <out>.part, or <stem>_0000.mcap.part when rotating.
    const std::string rotated = out.substr(0, out.size() - 5) + "_0000.mcap.part";
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!std::filesystem::exists(out + ".part") && !std::filesystem::exists(rotated) &&
           std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(std::filesystem::exists(out + ".part") || std::filesystem::exists(rotated))
        << read_file(path(log_name + ".log"));
    return rec;
  }
  // SIGINT after `settle` (the last samples reach the recorder), then its end-of-run report.
  std::string stop_recorder(pid_t rec, const std::string& log_name,
                            std::chrono::milliseconds settle = std::chrono::milliseconds(300)) {
    std::this_thread::sleep_for(settle);
    set_.signal(rec, SIGINT);
    EXPECT_TRUE(finish(rec, std::chrono::seconds(20)).ok()) << read_file(path(log_name + ".log"));
    return read_file(path(log_name + ".log"));
  }
};

// VehicleState samples published from the test process with sim_core's frame writer QoS
// (best effort, KEEP_LAST 1): step k is the k-th sample, DDS sequence number first + k.
class StatePublisher {
 public:
  explicit StatePublisher(std::uint32_t domain) : participant_(options(domain)), writer_(participant_) {}
  bool wait_for_readers(std::int32_t n) { return writer_.wait_for_readers(n, std::chrono::seconds(20)); }
  // Publishes `n` samples at `rate_hz` (absolute schedule: a late sample does not delay the
  // others); `before(k)` runs before sample k. Returns the number written.
  std::uint64_t publish(std::uint64_t n, double rate_hz, const std::function<void(std::uint64_t)>& before = {}) {
    msg::VehicleState s;
    s.vehicle_id(1);
    const auto t0 = std::chrono::steady_clock::now();
    std::uint64_t written = 0;
    for (std::uint64_t k = 0; k < n; ++k) {
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>(static_cast<double>(k) / rate_hz)));
      if (before) before(k);
      s.stamp().step(k);
      s.stamp().sim_time_s(static_cast<double>(k) / rate_hz);
      if (writer_.write(s)) ++written;
    }
    return written;
  }
  dds::Participant& participant() { return participant_; }

 private:
  static dds::ParticipantOptions options(std::uint32_t domain) {
    dds::ParticipantOptions o;
    o.name = "test_publisher";
    o.domain_id = domain;
    return o;
  }
  dds::Participant participant_;
  dds::Writer<msg::VehicleState> writer_;
};

struct Recorded {
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::uint32_t sequence = 0;
  std::vector<std::uint8_t> bytes;
};

inline std::vector<Recorded> recorded(const mcap::McapReader& r, const std::string& topic) {
  std::vector<Recorded> out;
  r.for_each_message({{topic}, {}, {}}, [&](const mcap::MessageView& m) {
    out.push_back({m.log_time_ns, m.publish_time_ns, m.sequence, std::vector<std::uint8_t>(m.data, m.data + m.size)});
  });
  return out;
}

// The stamp.step of every recorded sample of T's topic, in log-time order.
template <class T>
std::vector<std::uint64_t> recorded_steps(const mcap::McapReader& r) {
  std::vector<std::uint64_t> steps;
  for (const auto& m : recorded(r, dds::TopicTraits<T>::topic)) {
    T s;
    EXPECT_TRUE(record::decode_cdr(m.bytes.data(), m.bytes.size(), s));
    steps.push_back(s.stamp().step());
  }
  return steps;
}

// The sorted DDS sequence numbers of `msgs`.
inline std::vector<std::uint32_t> sorted_sequences(const std::vector<Recorded>& msgs) {
  std::vector<std::uint32_t> seq;
  for (const auto& m : msgs) seq.push_back(m.sequence);
  std::sort(seq.begin(), seq.end());
  return seq;
}

// Number of gaps in DDS sequence numbers (one writer per topic), after sorting.
inline std::uint64_t sequence_gaps(std::vector<Recorded> msgs) {
  std::vector<std::uint32_t> seq;
  for (const auto& m : msgs) seq.push_back(m.sequence);
  std::sort(seq.begin(), seq.end());
  std::uint64_t gaps = 0;
  for (std::size_t i = 1; i < seq.size(); ++i) gaps += seq[i] - seq[i - 1] - 1;
  return gaps;
}

}  // namespace deckhand::testing
