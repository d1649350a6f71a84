// SampleQueue: the hand-over from the DDS reading thread to the recorder's writing thread.
// Multi-producer, one consumer; push() / push_batch() append under a mutex (no file I/O, no waiting on the
// consumer), pop_all() swaps the whole pending batch out. Bounded by `max_samples`: a push to a
// full queue drops the sample and counts it (the recorder reports it as lost), so a stalled
// disk can never make the DDS side block or grow without limit.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "deckhand/record/captured_sample.hpp"

namespace deckhand::record {

class SampleQueue {
 public:
  explicit SampleQueue(std::size_t max_samples = 1u << 20) : max_(max_samples) {}

  // False (sample dropped and counted) when the queue holds max_samples already.
  bool push(CapturedSample&& s);
  // Moves every sample of `batch` in (one lock, one wake-up), as far as the bound allows; the
  // rest are dropped and counted. Clears `batch`. Returns the number dropped.
  std::size_t push_batch(std::vector<CapturedSample>& batch);
  // Waits up to `timeout` for samples, then moves every pending sample to the end of `out`
  // (in push order). Returns the number moved.
  std::size_t pop_all(std::vector<CapturedSample>& out, std::chrono::milliseconds timeout);
  // Wakes a waiting pop_all().
  void notify();

  std::uint64_t dropped() const;
  std::size_t high_water() const;  // largest number of samples pending at once

 private:
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::vector<CapturedSample> pending_;
  std::size_t max_;
  std::uint64_t dropped_ = 0;
  std::size_t high_water_ = 0;
  bool notified_ = false;
};

}  // namespace deckhand::record
