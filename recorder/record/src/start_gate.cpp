#include "deckhand/record/start_gate.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "deckhand/dds/topic_traits.hpp"
#include "deckhand/record/recorder.hpp"

namespace deckhand::record {

std::vector<std::string> recorded_core_topics(const Recorder& recorder) {
  static const char* const kCoreWrites[] = {dds::TopicTraits<msg::VehicleState>::topic,
                                            dds::TopicTraits<msg::RsdState>::topic,
                                            dds::TopicTraits<msg::Health>::topic};
  std::vector<std::string> out;
  for (const auto* t : recorder.topics()) {
    for (const char* core : kCoreWrites) {
      if (t->topic == core) out.push_back(t->topic);
    }
  }
  return out;
}

void open_start_gate(const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << "ready\n";
    if (!f) throw std::runtime_error("cannot write the start gate " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot create the start gate " + path);
}

bool open_start_gate_when_matched(const Recorder& recorder, const std::string& path, double timeout_s) {
  if (!recorder.wait_for_writers(recorded_core_topics(recorder), timeout_s)) return false;
  open_start_gate(path);
  return true;
}

}  // namespace deckhand::record
