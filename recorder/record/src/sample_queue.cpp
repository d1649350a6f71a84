#include "deckhand/record/sample_queue.hpp"

#include <algorithm>
#include <iterator>

namespace deckhand::record {

bool SampleQueue::push(CapturedSample&& s) {
  {
    std::lock_guard<std::mutex> lk(m_);
    if (pending_.size() >= max_) {
      ++dropped_;
      return false;
    }
    pending_.push_back(std::move(s));
    high_water_ = std::max(high_water_, pending_.size());
  }
  cv_.notify_one();
  return true;
}

std::size_t SampleQueue::push_batch(std::vector<CapturedSample>& batch) {
  std::size_t dropped = 0;
  {
    std::lock_guard<std::mutex> lk(m_);
    const std::size_t room = max_ > pending_.size() ? max_ - pending_.size() : 0;
    const std::size_t n = std::min(room, batch.size());
    pending_.insert(pending_.end(), std::make_move_iterator(batch.begin()),
                    std::make_move_iterator(batch.begin() + static_cast<std::ptrdiff_t>(n)));
    dropped = batch.size() - n;
    dropped_ += dropped;
    high_water_ = std::max(high_water_, pending_.size());
  }
  batch.clear();
  cv_.notify_one();
  return dropped;
}

std::size_t SampleQueue::pop_all(std::vector<CapturedSample>& out, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lk(m_);
  if (pending_.empty() && !notified_) cv_.wait_for(lk, timeout, [this] { return !pending_.empty() || notified_; });
  notified_ = false;
  const std::size_t n = pending_.size();
  if (out.empty()) {
    out.swap(pending_);  // keeps the consumer's capacity cycling between the two vectors
  } else {
    out.insert(out.end(), std::make_move_iterator(pending_.begin()), std::make_move_iterator(pending_.end()));
    pending_.clear();
  }
  return n;
}

void SampleQueue::notify() {
  {
    std::lock_guard<std::mutex> lk(m_);
    notified_ = true;
  }
  cv_.notify_one();
}

std::uint64_t SampleQueue::dropped() const {
  std::lock_guard<std::mutex> lk(m_);
  return dropped_;
}

std::size_t SampleQueue::high_water() const {
  std::lock_guard<std::mutex> lk(m_);
  return high_water_;
}

}  // namespace deckhand::record
