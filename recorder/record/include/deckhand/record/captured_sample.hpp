// CapturedSample: one DDS sample as the recorder took it: which topic (index into the
// recorder's topic list), the serialized bytes as they travelled (encapsulation header + CDR
// body), and its times in nanoseconds since the Unix epoch.
#pragma once

#include <cstdint>
#include <vector>

namespace deckhand::record {

struct CapturedSample {
  std::uint16_t topic_index = 0;
  std::uint64_t log_time_ns = 0;      // when this process received it (DDS reception timestamp)
  std::uint64_t publish_time_ns = 0;  // the writer's source timestamp
  std::uint32_t sequence = 0;         // the writer's DDS sequence number (low 32 bits)
  std::vector<std::uint8_t> bytes;
};

}  // namespace deckhand::record
