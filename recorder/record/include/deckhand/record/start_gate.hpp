// The start gate between a recorder and sim_core, so that a recording starts at step 0.
// A DDS writer sees a match before the reader has taken that writer in, and until it has, the
// reader drops what arrives; only the reader's side can tell when it is ready. So:
// sim_core --start-gate PATH waits before step 0 until PATH exists (after its own side of the
// match, --extra-readers), and the recorder opens the gate once its readers have matched a
// writer on every topic sim_core writes that it records (VehicleState, RsdState, Health).
#pragma once

#include <string>
#include <vector>

namespace deckhand::record {

class Recorder;

// The topics sim_core writes, among those `recorder` records (empty: nothing to wait for).
std::vector<std::string> recorded_core_topics(const Recorder& recorder);

// Creates `path` (written whole under a temporary name, then renamed). Throws
// std::runtime_error naming the path when it cannot.
void open_start_gate(const std::string& path);

// Waits (at most `timeout_s`) until the recorder's readers have matched sim_core's writers, then
// opens the gate; false (gate left closed) on timeout.
bool open_start_gate_when_matched(const Recorder& recorder, const std::string& path, double timeout_s);

}  // namespace deckhand::record
