#include "deckhand/station_node/window_export.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "deckhand/mcap/reader.hpp"
#include "deckhand/mcap/writer.hpp"
#include "deckhand/record/cdr_decode.hpp"

namespace deckhand::station_node {

namespace {
constexpr std::uint64_t kLead_ns = 1'000'000'000;  // RsdCommands and TireForces kept before the window
}

record_export::ExportSummary export_window(const std::string& recording, std::uint64_t from_log_ns,
                                           std::uint64_t to_log_ns, const std::string& csv_path,
                                           std::uint32_t vehicle_id) {
  if (to_log_ns <= from_log_ns) throw std::runtime_error("export: the window is empty");
  const std::string tmp = csv_path + ".window.mcap";
  struct Cleanup {
    std::string path;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
      std::filesystem::remove(path + ".part", ec);
    }
  } cleanup{tmp};
  {
    const auto r = mcap::McapReader::open(recording);
    mcap::WriterOptions wo;
    wo.fsync_on_close = false;  // a scratch file, removed below
    mcap::McapWriter w(tmp, wo);
    std::map<std::uint16_t, std::uint16_t> schema_ids, channel_ids;
    for (const auto& [id, sc] : r.schemas()) {
      mcap::Schema copy = sc;
      copy.id = 0;
      schema_ids[id] = w.add_schema(copy);
    }
    for (const auto& [id, ch] : r.channels()) {
      mcap::Channel copy = ch;
      copy.id = 0;
      copy.schema_id = ch.schema_id == 0 ? 0 : schema_ids.at(ch.schema_id);
      channel_ids[id] = w.add_channel(copy);
    }
    const std::uint64_t lead_from = from_log_ns > kLead_ns ? from_log_ns - kLead_ns : 0;
    // The measurement starts at its first row (t = 0, the sidecar's initial state): the first
    // state of the window whose tire answer was recorded (export drops a row without one; a
    // recording on a loaded machine may have lost a sample).
    std::set<std::uint64_t> answered;
    r.for_each_message({{"deckhand/TireForces"}, lead_from, to_log_ns + 1}, [&](const mcap::MessageView& m) {
      msg::TireForces f;
      if (record::decode_cdr(m.data, m.size, f) && f.vehicle_id() == vehicle_id) answered.insert(f.stamp().step());
    });
    std::uint64_t start_ns = 0;
    bool found = false;
    r.for_each_message({{"deckhand/VehicleState"}, from_log_ns, to_log_ns + 1}, [&](const mcap::MessageView& m) {
      msg::VehicleState s;
      if (found || !record::decode_cdr(m.data, m.size, s) || s.vehicle_id() != vehicle_id) return;
      if (answered.count(s.stamp().step()) != 0) {
        start_ns = m.log_time_ns;
        found = true;
      }
    });
    if (!found) throw std::runtime_error("export: no state of the window has its tire answer in " + recording);
    r.for_each_message({{}, lead_from, to_log_ns + 1}, [&](const mcap::MessageView& m) {
      const std::string& topic = m.channel->topic;
      if (m.log_time_ns < start_ns && topic != "deckhand/RsdCommand" && topic != "deckhand/TireForces") return;
      w.write(channel_ids.at(m.channel->id), m.sequence, m.log_time_ns, m.publish_time_ns, m.data, m.size);
    });
    w.close();
  }
  record_export::ExportOptions eo;
  eo.vehicle_id = vehicle_id;
  return record_export::export_measurement(tmp, csv_path, eo);
}

}  // namespace deckhand::station_node
