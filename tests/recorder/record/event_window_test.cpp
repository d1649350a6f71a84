#include <gtest/gtest.h>

#include "deckhand/record/event_window.hpp"
#include "deckhand/record/idl_text.hpp"
#include "deckhand/record/sample_queue.hpp"

namespace deckhand::record {
namespace {

CapturedSample at(double t_s, std::size_t bytes = 10) {
  CapturedSample s;
  s.log_time_ns = static_cast<std::uint64_t>(t_s * 1e9);
  s.bytes.assign(bytes, 0);
  return s;
}

TEST(EventWindow, KeepsOnlyTheLastWindowOfSamplesOldestFirst) {
  EventWindow w(2.0);
  for (int i = 0; i <= 100; ++i) w.push(at(0.1 * i));  // 0 .. 10 s
  const auto kept = w.take_all();
  ASSERT_FALSE(kept.empty());
  EXPECT_GE(kept.front().log_time_ns, static_cast<std::uint64_t>(7.9e9));
  EXPECT_EQ(kept.back().log_time_ns, static_cast<std::uint64_t>(10.0e9));
  EXPECT_EQ(kept.size(), 21u);  // 8.0 .. 10.0 s in 0.1 s steps
  EXPECT_EQ(w.size(), 0u);
  EXPECT_EQ(w.bytes(), 0u);
}

TEST(EventWindow, DropsOldestSamplesBeyondItsByteLimit) {
  EventWindow w(100.0, 100);
  for (int i = 0; i < 20; ++i) w.push(at(i, 10));
  EXPECT_EQ(w.size(), 10u);
  EXPECT_EQ(w.dropped_for_size(), 10u);
  EXPECT_EQ(w.take_all().front().log_time_ns, static_cast<std::uint64_t>(10e9));
}

TEST(SampleQueue, DropsAndCountsSamplesBeyondItsBoundAndHandsOverInPushOrder) {
  SampleQueue q(3);
  for (int i = 0; i < 5; ++i) q.push(at(i));
  EXPECT_EQ(q.dropped(), 2u);
  std::vector<CapturedSample> out;
  EXPECT_EQ(q.pop_all(out, std::chrono::milliseconds(0)), 3u);
  EXPECT_EQ(out[2].log_time_ns, static_cast<std::uint64_t>(2e9));
  EXPECT_EQ(q.pop_all(out, std::chrono::milliseconds(1)), 0u);
}

TEST(IdlText, IsTheContractFileWithEveryTopicType) {
  const std::string& idl = idl_text();
  for (const char* t : {"struct VehicleState", "struct TireForces", "struct RsdCommand", "struct Health", "module msg"}) {
    EXPECT_NE(idl.find(t), std::string::npos) << t;
  }
}

}  // namespace
}  // namespace deckhand::record
