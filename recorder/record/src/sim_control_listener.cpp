#include "deckhand/record/sim_control_listener.hpp"

#include "deckhand/dds/callback_reader_thread.hpp"
#include "deckhand/dds/reader.hpp"

namespace deckhand::record {

struct SimControlListener::Impl {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Reader<msg::SimControl>> reader;
  std::unique_ptr<dds::CallbackReaderThread<msg::SimControl>> thread;
};

SimControlListener::SimControlListener(const dds::ParticipantOptions& participant, Callback on_command)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = std::make_unique<dds::Participant>(participant);
  impl_->reader = std::make_unique<dds::Reader<msg::SimControl>>(*impl_->participant);
  impl_->thread = std::make_unique<dds::CallbackReaderThread<msg::SimControl>>(
      *impl_->reader,
      [cb = std::move(on_command)](const msg::SimControl& c, const eprosima::fastdds::dds::SampleInfo&) { cb(c); },
      dds::ThreadOptions{"sim-control-in", 0});
}

SimControlListener::~SimControlListener() {
  impl_->thread.reset();
  impl_->reader.reset();
}

std::uint64_t SimControlListener::received() const { return impl_->thread->received(); }
std::int32_t SimControlListener::matched_writers() const { return impl_->reader->status().matched_writers; }

}  // namespace deckhand::record
