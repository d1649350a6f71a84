// export_window(): the part of a recording between two log times to the measurement CSV +
// sidecar (docs/measurement_format.md) that `deckhand compare` reads. The messages of the
// window are copied unchanged (bytes, times, channel metadata with the scenario) into a
// temporary MCAP beside the output (plus the RsdCommands and TireForces of the second before
// it, so that the command in force at the first row is known), then
// record_export::export_measurement -- the code of `deckhand mcap export` -- writes the pair;
// the measurement's time starts at 0 at the window's first state whose tire answer was
// recorded (the export drops rows without one, and a measurement must start at 0).
#pragma once

#include <cstdint>
#include <string>

#include "deckhand/record_export/measurement_export.hpp"

namespace deckhand::station_node {

// Throws std::runtime_error (or mcap::McapError) naming the file on failure; nothing is left
// behind but the CSV and its sidecar.
record_export::ExportSummary export_window(const std::string& recording, std::uint64_t from_log_ns,
                                           std::uint64_t to_log_ns, const std::string& csv_path,
                                           std::uint32_t vehicle_id);

}  // namespace deckhand::station_node
