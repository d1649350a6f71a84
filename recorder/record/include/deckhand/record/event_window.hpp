// EventWindow: the last `window_s` seconds of samples (by log time) kept in memory, for
// event-triggered recording (rosbag2's snapshot mode, eProsima's event mode): nothing goes
// to the file until an event is marked; then the window is written and emptied.
// Bounded also by `max_bytes` (oldest samples dropped first, counted).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "deckhand/record/captured_sample.hpp"

namespace deckhand::record {

class EventWindow {
 public:
  EventWindow(double window_s, std::size_t max_bytes = std::size_t{1} << 30);

  // Appends (log times need not be ordered exactly; the newest seen sets the window's end)
  // and drops samples older than the window.
  void push(CapturedSample&& s);
  // Moves every kept sample out, oldest first, and empties the window.
  std::vector<CapturedSample> take_all();

  std::size_t size() const { return samples_.size(); }
  std::size_t bytes() const { return bytes_; }
  std::uint64_t dropped_for_size() const { return dropped_for_size_; }

 private:
  void drop_front();
  std::uint64_t window_ns_;
  std::size_t max_bytes_;
  std::deque<CapturedSample> samples_;
  std::size_t bytes_ = 0;
  std::uint64_t newest_ns_ = 0;
  std::uint64_t dropped_for_size_ = 0;
};

}  // namespace deckhand::record
