// The sim_core process (README.md, docs/dds_contract.md): the vehicle, deck, castor, RSD
// carriage and claw, frame-coupled to the tires of a tire_service over DDS.
//
// Writes deckhand/VehicleState every frame (the step's start state: pose, rates, per wheel the
//        contact kinematics and the tire state the tire side continues from, claw, probe force,
//        deck), deckhand/RsdState every frame, deckhand/Health every health period.
// Reads  deckhand/TireForces (the answer to the current step), deckhand/RsdCommand (command
//        drive with an outside controller), deckhand/SimControl (start, pause, reset, load
//        scenario, set parameter, inject fault: sim_commands.hpp, run_loader.hpp),
//        deckhand/ShipMotion (optional: deck attitude from outside).
// Every input is checked (translate/message_guards.hpp) before it can touch the state; rejected
// samples are counted per topic and field.
//
// Modes (docs/coupling.md):
//  lockstep  the core waits for the answer to step k (and, with an outside controller, the
//            command answering step k) before it integrates to k + 1: deterministic, the same
//            arithmetic as `deckhand run --coupling frame`.
//  realtime  fixed frame with absolute deadlines (realtime/frame_clock.hpp); the tire answer
//            has a deadline inside the frame; a late or missing answer is never waited for: the
//            in-process tire model (the same VehicleTires, continuing from the last tire state)
//            answers instead, the miss is counted, VehicleState.degraded and Health say so. The
//            outside RSD command must keep coming: after controller_timeout_s without one the
//            carriage is commanded to a safe stop (held). No DDS call on the frame thread: writes
//            go through PublishThread slots, reads through ReaderThread slots.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "deckhand/sim_core/batch/frame_session.hpp"

namespace deckhand::sim_core::node {

enum class TimingMode { kLockstep, kRealtime };

struct CoreNodeOptions {
  std::string scenario;                  // scenario file
  std::string scenario_dir;              // where LOAD_SCENARIO names resolve (default: the scenario's folder)
  FrameSessionOptions session;           // run options (frame_hz, duration, effects, ...), outside RSD command
  TimingMode mode = TimingMode::kRealtime;
  std::uint32_t vehicle_id = 1;
  std::string dds_profile = "deckhand_local";
  double tire_deadline_fraction = 0.6;   // realtime: the answer must be there by this fraction of the frame
  double lockstep_timeout_s = 10.0;      // lockstep: no answer for this long is an error
  double discovery_timeout_s = 10.0;     // wait this long for the tire_service (and controller) at start
  int extra_readers = 0;                 // readers beyond tire side / controller to wait for on every topic the
                                         // core writes (1: a recorder started before the core sees step 0)
  std::string start_gate;                // not empty: before step 0 wait until this file exists (a recorder's
                                         // "my readers have matched your writers"; `deckhand record --ready-file`)
  double controller_timeout_s = 0.25;    // realtime: no RsdCommand for this long -> safe stop
  bool fallback_model = true;            // realtime miss: in-process tire model (false: hold the last answer)
  double health_period_s = 0.25;
  bool realtime_priority = true;         // try SCHED_FIFO and mlockall (falls back with one warning)
  bool start_paused = false;             // wait for SimControl START
  std::string out_csv;                   // the (last loaded) run as a measurement CSV + sidecar at the end
  bool progress = true;                  // a status line per second
};

struct CoreRunSummary {
  bool ok = true;
  std::string diagnostic;
  std::uint64_t frames = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  std::uint64_t tire_answers_on_time = 0;
  std::uint64_t tire_misses = 0;          // frames answered by the fallback (or held)
  std::uint64_t late_tire_answers = 0;    // answers that came after their deadline
  std::uint64_t rejected_samples = 0;
  std::uint64_t deadline_misses = 0;
  std::uint64_t safe_stops = 0;           // frames under a safe stop (controller lost)
  std::string statistics;                 // the end-of-run lines (frame statistics, rejections)
};

class CoreNode {
 public:
  explicit CoreNode(const CoreNodeOptions& options);
  ~CoreNode();
  // Runs the scenario to its end or until `stop`; writes out_csv if given.
  CoreRunSummary run(const std::atomic<bool>& stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deckhand::sim_core::node
