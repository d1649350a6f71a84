// Real-time discipline: after start, the frame thread's DDS-facing calls -- offer() to a
// PublishThread and poll()/take() on a ReaderThread -- never allocate, even while the
// helper threads write and read real DDS samples. Counted by deckhand::allocation_counter,
// which replaces every form of the global operator new / delete of this binary (an own
// replacement of only the plain and array forms let Fast DDS's nothrow new reach the
// sanitizer's allocator and our delete free() it: alloc-dealloc-mismatch under ASan).
#include <gtest/gtest.h>

#include <new>

#include "dds_test_support.hpp"
#include "deckhand/dds/publish_thread.hpp"
#include "deckhand/dds/reader_thread.hpp"
#include "deckhand/test_support/allocation_counter.hpp"

namespace {

using namespace deckhand::dds;
using deckhand::dds::testing::DdsTest;
using deckhand::dds::testing::eventually;
using deckhand::test_support::AllocationScope;
using std::chrono::milliseconds;

class NoAllocation : public DdsTest {};

TEST_F(NoAllocation, CountingWorks) {  // the instrument itself can fail
  AllocationScope scope;
  void* p = ::operator new(16);  // direct calls: not subject to new-expression elision
  void* q = ::operator new(16, std::nothrow);  // the form of Fast DDS's payload pool
  const auto counted = scope.count();
  ::operator delete(q);
  ::operator delete(p);
  EXPECT_EQ(counted, 2u);
}

TEST_F(NoAllocation, FrameThreadOfferAndPollDoNotAllocate) {
  Participant core(options(105, "core"));
  Participant service(options(105, "tire_service"));
  Writer<deckhand::msg::VehicleState> state_writer(core);
  PublishThread<deckhand::msg::VehicleState> publish(state_writer);
  Reader<deckhand::msg::VehicleState> state_reader(service);
  ReaderThread<deckhand::msg::VehicleState> inbox(state_reader, {1});
  Writer<deckhand::msg::Health> health_writer(core);
  PublishThread<deckhand::msg::Health> health(health_writer);
  ASSERT_TRUE(state_writer.wait_for_readers(1, milliseconds(5000)));

  deckhand::msg::VehicleState s;
  s.vehicle_id(1);
  deckhand::msg::Health h;
  h.process("sim_core_with_a_process_name_longer_than_any_small_string_buf");
  deckhand::msg::VehicleState received;
  std::size_t polled = 0;
  std::uint64_t allocations = 0;
  for (std::uint64_t step = 1; step <= 2000; ++step) {  // a simulated 1 kHz frame, 2 s
    s.stamp().step(step);
    h.frames(step);
    {
      AllocationScope scope;
      publish.offer(s);
      health.offer(h);
      if (inbox.take(1, received)) ++polled;
      allocations += scope.count();
    }
    std::this_thread::sleep_for(std::chrono::microseconds(1000));
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(polled, 0u);  // samples did flow through DDS meanwhile
}

}  // namespace
