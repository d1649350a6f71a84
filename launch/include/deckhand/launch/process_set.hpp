// ProcessSet: the child processes of a local Deckhand system (sim_core, tire_service,
// rsd_controller, ...), started with posix_spawn into one DDS domain and stopped together.
// Stop = SIGTERM to every child still running, SIGKILL after a grace period, then removal of
// the Fast DDS shared-memory files no live process holds and of the orphan port files of the
// children's DDS domains (DECKHAND_DOMAIN_ID of their environment; dds::remove_domain_shm_files),
// so a run -- also a failed test -- leaves nothing behind. The destructor stops what still runs.
// Used by `deckhand launch` and by the multi-process tests.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace deckhand::launch {

struct ProcessSpec {
  std::string name;                          // for messages ("sim_core")
  std::string executable;                    // path
  std::vector<std::string> args;
  std::map<std::string, std::string> env;    // added to (or replacing in) the parent's environment
  std::string stdout_file;                   // empty: inherit the parent's stdout
  std::string stderr_file;                   // empty: inherit; "stdout": same as stdout
  std::vector<std::string> unset_env{};      // removed from the parent's environment (before `env`)
};

struct ProcessExit {
  bool exited = false;       // false: still running (or never started)
  int exit_code = -1;        // when it exited normally
  int signal = 0;            // the signal that ended it, if one did
  bool ok() const { return exited && signal == 0 && exit_code == 0; }
  int status() const { return signal ? 128 + signal : exit_code; }  // as a shell reports it
};

class ProcessSet {
 public:
  ProcessSet() = default;
  ~ProcessSet();
  ProcessSet(const ProcessSet&) = delete;
  ProcessSet& operator=(const ProcessSet&) = delete;

  // Starts a child; throws std::runtime_error naming the executable if it cannot be spawned.
  pid_t start(const ProcessSpec& spec);
  // Non-blocking: reaps children that ended; returns the state of `pid`.
  ProcessExit poll(pid_t pid);
  // Waits for `pid` to end, at most `timeout` (nullopt: still running then).
  std::optional<ProcessExit> wait(pid_t pid, std::chrono::milliseconds timeout);
  // Sends `sig` to one child (if it still runs).
  void signal(pid_t pid, int sig);
  // SIGTERM to all running children, SIGKILL after `grace`, reap all, remove stale SHM files.
  void stop_all(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  bool running(pid_t pid);
  const std::string& name_of(pid_t pid) const;

 private:
  struct Child {
    std::string name;
    ProcessExit exit;
  };
  std::map<pid_t, Child> children_;
  std::set<std::uint32_t> domains_;   // DDS domains the children joined
};

// Directory of the Deckhand process executables (sim_core, tire_service, rsd_controller):
// $DECKHAND_BIN_DIR if set, else <directory of the running executable>/../bin.
std::string process_bin_dir();

}  // namespace deckhand::launch
