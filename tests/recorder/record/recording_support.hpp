// Test support for recorder system tests: the recorded messages of a topic, decoded, and the
// multi-process fixture on the recorder's DDS domains (50..79).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "../../sim_core/node/system_fixture.hpp"
#include "deckhand/mcap/reader.hpp"
#include "deckhand/record/cdr_decode.hpp"

namespace deckhand::testing {

class RecorderSystemTest : public SystemTest {
 protected:
  std::uint32_t domain_base() const override { return 50; }
  std::uint32_t domain_count() const override { return 30; }
  // The deckhand tool (build/cli/deckhand) as a child process, log in the test folder.
  pid_t start_cli(const std::string& log_name, std::vector<std::string> args) {
    launch::ProcessSpec s{log_name, DECKHAND_CLI, std::move(args), env(), path(log_name + ".log"), "stdout"};
    return set_.start(s);
  }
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
