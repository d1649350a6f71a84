// SpscQueue<T, N>: a bounded single-producer single-consumer FIFO for commands that must not
// be lost or merged (SimControl): a DDS reading thread pushes, the frame thread pops. Both
// sides are wait-free and never allocate; T is copied into N preallocated cells. A push into a
// full queue fails and is counted (dropped()); nothing already queued is overwritten.
//
// Preconditions: push() from one thread, pop() from one (other) thread; N a power of two.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace deckhand::realtime {

template <class T, std::size_t N>
class SpscQueue {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "N must be a power of two");

 public:
  // Producer: false (and counted) when the queue is full.
  bool push(const T& value) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= N) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    cells_[head & (N - 1)] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer: the oldest value, false when empty.
  bool pop(T& out) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = cells_[tail & (N - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  static constexpr std::size_t capacity() { return N; }

 private:
  std::array<T, N> cells_{};
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace deckhand::realtime
