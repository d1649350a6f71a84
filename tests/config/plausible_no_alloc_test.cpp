// check() is meant for per-sample input guards (DDS): it must not allocate when a value
// passes, nor when it is refused (only describe() makes text). Counted by replacing the
// global operator new in this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "deckhand/config/plausible.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// new and delete are replaced together (malloc/free): g++ cannot see that when it inlines
// gtest's `new TestClass` and warns about a mismatch (with sanitizers on).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace deckhand::config {
namespace {

TEST(PlausibleNoAlloc, CheckDoesNotAllocate) {
  const long before = g_allocations.load();
  int refused = 0;
  for (int i = 0; i < static_cast<int>(Quantity::kCount_); ++i) {
    const auto q = static_cast<Quantity>(i);
    refused += check(q, 1.0e-3).has_value() ? 1 : 0;
    refused += check(q, 1e308).has_value() ? 1 : 0;
  }
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_GE(refused, static_cast<int>(Quantity::kCount_));  // every 1e308 refused
}

}  // namespace
}  // namespace deckhand::config
