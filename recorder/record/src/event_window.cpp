#include "deckhand/record/event_window.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace deckhand::record {

EventWindow::EventWindow(double window_s, std::size_t max_bytes) : max_bytes_(max_bytes) {
  if (!(window_s > 0.0) || !std::isfinite(window_s)) throw std::invalid_argument("event window: length must be > 0 s");
  window_ns_ = static_cast<std::uint64_t>(std::llround(window_s * 1e9));
}

void EventWindow::drop_front() {
  bytes_ -= samples_.front().bytes.size();
  samples_.pop_front();
}

void EventWindow::push(CapturedSample&& s) {
  newest_ns_ = std::max(newest_ns_, s.log_time_ns);
  bytes_ += s.bytes.size();
  samples_.push_back(std::move(s));
  while (!samples_.empty() && samples_.front().log_time_ns + window_ns_ < newest_ns_) drop_front();
  while (bytes_ > max_bytes_ && samples_.size() > 1) {
    drop_front();
    ++dropped_for_size_;
  }
}

std::vector<CapturedSample> EventWindow::take_all() {
  std::vector<CapturedSample> out(std::make_move_iterator(samples_.begin()), std::make_move_iterator(samples_.end()));
  samples_.clear();
  bytes_ = 0;
  std::stable_sort(out.begin(), out.end(),
                   [](const CapturedSample& a, const CapturedSample& b) { return a.log_time_ns < b.log_time_ns; });
  return out;
}

}  // namespace deckhand::record
