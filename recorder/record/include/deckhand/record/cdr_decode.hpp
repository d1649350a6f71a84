// decode_cdr<T>(): a recorded message's bytes (encapsulation header + CDR body, as an MCAP
// `cdr` message of a Deckhand recording holds them) into the generated IDL type T, with T's own
// type support (the same code a DDS reader runs). For export, replay checks and tests.
#pragma once

#include <cstddef>
#include <cstdint>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "deckhand/dds/topic_traits.hpp"

namespace deckhand::record {

// False when the bytes do not deserialize as T (too short, wrong encapsulation).
template <class T>
bool decode_cdr(const std::uint8_t* data, std::size_t size, T& out) {
  if (data == nullptr || size < 4) return false;
  typename dds::TopicTraits<T>::PubSubType support;
  eprosima::fastrtps::rtps::SerializedPayload_t view;
  view.data = const_cast<std::uint8_t*>(data);  // read only: deserialize does not write
  view.length = static_cast<std::uint32_t>(size);
  view.max_size = view.length;
  bool ok = false;
  try {
    ok = support.deserialize(&view, &out);
  } catch (...) {
    ok = false;  // Fast CDR throws NotEnoughMemoryException on short input
  }
  view.data = nullptr;  // not owned
  return ok;
}

}  // namespace deckhand::record
