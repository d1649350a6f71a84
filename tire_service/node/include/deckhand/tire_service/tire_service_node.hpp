// The tire_service process (README.md, "The distributed system"): the tire library behind DDS.
//
// Reads  deckhand/VehicleState (frame reader profile, or the lockstep profile): per vehicle
//        (keyed by vehicle_id) the wheels' contact kinematics and tire states at step k and
//        the frame dt.
// Writes deckhand/TireForces: the answer for step k (stamp = the VehicleState's stamp): per
//        wheel the force at the end of the frame, its sensitivity to the kinematics, the
//        deflections, transient slips and the tire state after the step; compute time.
// Stateless per frame: the tire state travels with the kinematics (the core keeps it), so a
// service that is restarted, or a second one that takes over, answers correctly from the first
// sample it sees, and one service serves any number of vehicles. A vehicle's tires (models,
// effects) come from the scenario its id is mapped to (--vehicle ID=scenario.yaml, or the
// default scenario). Samples that fail validation (non-finite, out of range, wrong wheel data)
// are rejected, counted per field and never answered.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "deckhand/sim_core/batch/batch_run.hpp"

namespace deckhand::tire_service {

struct TireServiceOptions {
  std::string default_scenario;                       // tires for vehicle ids not mapped below
  std::map<std::uint32_t, std::string> vehicles;      // vehicle id -> scenario file
  sim_core::RunOptions run;                           // tire model / effects overrides
  std::string dds_profile = "deckhand_local";         // participant profile
  bool lockstep = false;                              // lockstep QoS (reliable, every sample)
  bool with_sensitivity = true;                       // answer the force sensitivity
  double max_frame_gap_s = 0.1;                       // longest interval one answer advances over
  // Before the first answer: wait until the TireForces writer has matched this many readers (at
  // most readers_timeout_s). A recorder started beside the core (launch --record) is one more
  // reader; until the writer has matched it, the recorder misses the answers (step 0).
  int wait_readers = 0;
  double readers_timeout_s = 10.0;
};

struct TireServiceCounters {
  std::uint64_t answered = 0;
  std::uint64_t rejected = 0;     // failed validation
  std::uint64_t stale = 0;        // step not newer than the last answered one of that vehicle
  std::uint64_t unknown_vehicle = 0;
  double compute_time_max_s = 0.0;
};

class TireServiceNode {
 public:
  explicit TireServiceNode(const TireServiceOptions& options);
  ~TireServiceNode();
  // Serves until `stop` becomes true; prints a line per second if verbose.
  void run(const std::atomic<bool>& stop, bool verbose);
  TireServiceCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deckhand::tire_service
