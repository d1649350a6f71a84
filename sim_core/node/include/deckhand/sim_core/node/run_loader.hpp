// LoadedRun and RunLoader: a scenario prepared for the sim_core frame loop, and the thread
// that prepares one for SimControl LOAD_SCENARIO off the frame thread.
//
// The frame thread queues a scenario name with request() (copied into a fixed cell: no
// allocation), later take()s each prepared run at a frame boundary and retire()s the one it
// replaced; loading, its error messages and the old run's destruction happen on the loader's
// own thread. Names resolve inside the directory given (sim_core/io resolve_scenario_in).
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "deckhand/realtime/spsc_queue.hpp"
#include "deckhand/sim_core/batch/frame_session.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/tire_model/vehicle_tires.hpp"

namespace deckhand::sim_core::node {

struct LoadedRun {
  Scenario scenario;
  std::unique_ptr<FrameSession> session;
  std::unique_ptr<tire_model::VehicleTires> fallback;  // the in-process tire side
  long out_every = 1;                                   // frames per output row
  OutputTable table;                                    // the run's output rows (preallocated)
  std::vector<double> row;
};

// Loads `scenario_path` and prepares it; throws with the file's error on bad input.
std::unique_ptr<LoadedRun> load_run(const std::string& scenario_path, const FrameSessionOptions& options);

class RunLoader {
 public:
  RunLoader(std::string scenario_dir, FrameSessionOptions options);
  ~RunLoader();
  RunLoader(const RunLoader&) = delete;
  RunLoader& operator=(const RunLoader&) = delete;

  // Frame thread: queue a load (loads happen one after the other, in order). false: the
  // queue is full or the name is longer than the SimControl argument.
  bool request(std::string_view name);
  // Frame thread: the next prepared run when one is ready (else null).
  std::unique_ptr<LoadedRun> take();
  // Frame thread: a run no longer used, destroyed on the loader thread.
  void retire(std::unique_ptr<LoadedRun> old);
  // Requests not yet resolved (queued, loading, or loaded and not yet taken).
  bool busy() const { return pending_.load(std::memory_order_acquire) > 0; }
  // Loads refused so far (bad name or bad file; the loader logged why).
  std::uint64_t failures() const { return failures_.load(std::memory_order_relaxed); }

 private:
  struct Name {
    std::array<char, 257> text{};
  };
  void loop();
  std::string dir_;
  FrameSessionOptions options_;
  realtime::SpscQueue<Name, 8> requests_;
  std::atomic<int> pending_{0};
  std::atomic<LoadedRun*> ready_{nullptr};
  std::atomic<LoadedRun*> retired_{nullptr};
  std::atomic<std::uint64_t> failures_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace deckhand::sim_core::node
