// SpscQueue: commands come out in the order they went in, none is lost without being counted,
// and a full queue refuses instead of overwriting.
#include "deckhand/realtime/spsc_queue.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace deckhand::realtime {
namespace {

TEST(SpscQueue, ValuesComeOutInTheOrderTheyWentIn) {
  SpscQueue<int, 8> q;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(q.push(i));
  int v = -1;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(q.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(q.pop(v));
}

TEST(SpscQueue, FullQueueRefusesAndCountsWithoutOverwriting) {
  SpscQueue<int, 4> q;
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(q.push(i));
  EXPECT_FALSE(q.push(99));
  EXPECT_EQ(q.dropped(), 1u);
  int v = -1;
  ASSERT_TRUE(q.pop(v));
  EXPECT_EQ(v, 0);  // the oldest survives; 99 was refused
  ASSERT_TRUE(q.push(4));
  for (int want = 1; want <= 4; ++want) {
    ASSERT_TRUE(q.pop(v));
    EXPECT_EQ(v, want);
  }
}

// A producer and a consumer thread: every value pushed successfully arrives exactly once, in
// order, and pushed + dropped = offered (the indices wrap many times over 8 cells).
TEST(SpscQueue, ConcurrentProducerAndConsumerLoseNothingUncounted) {
  constexpr std::uint64_t kOffered = 200000;
  SpscQueue<std::uint64_t, 8> q;
  std::uint64_t accepted = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kOffered; ++i) {
      if (q.push(i)) ++accepted;
    }
  });
  std::uint64_t received = 0, last = 0;
  bool ordered = true, first = true;
  std::uint64_t v = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  for (;;) {
    if (q.pop(v)) {
      if (!first && v <= last) ordered = false;
      first = false;
      last = v;
      ++received;
    } else if (received + q.dropped() == kOffered || std::chrono::steady_clock::now() > until) {
      break;
    }
  }
  producer.join();
  while (q.pop(v)) ++received;
  EXPECT_TRUE(ordered);
  EXPECT_EQ(received, accepted);
  EXPECT_EQ(accepted + q.dropped(), kOffered);
}

}  // namespace
}  // namespace deckhand::realtime
