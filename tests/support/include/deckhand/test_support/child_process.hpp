// ChildProcess: one program started by a test into the test's launch::ProcessSet, its stdout
// and stderr in a file, stopped (SIGTERM, then SIGKILL after a grace period) and reaped when the
// object goes, also when an assertion fails. The set's stop_all() (TearDown) then removes the
// Fast DDS shared-memory files of the children's domains that no live process holds.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "deckhand/launch/process_set.hpp"

namespace deckhand::test_support {

struct ChildOptions {
  std::vector<std::string> argv;                            // argv[0]: the executable path
  std::map<std::string, std::optional<std::string>> env;   // set (value) or unset (nullopt) in the inherited environment
  std::string stdout_path;                                  // empty: /dev/null
  std::string stderr_path;                                  // empty: with stdout
};

class ChildProcess {
 public:
  // Throws std::runtime_error naming the program when it cannot be started.
  ChildProcess(launch::ProcessSet& set, const ChildOptions& options);
  ~ChildProcess();  // stop()
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Exit status (128 + signal when killed by one) once it has exited within `timeout`,
  // else nullopt (it keeps running).
  std::optional<int> wait_for(std::chrono::milliseconds timeout);
  // SIGTERM, wait up to `grace`, then SIGKILL; returns the exit status as wait_for.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  bool running();
  pid_t pid() const { return pid_; }
  const std::string& name() const { return name_; }
  // What it wrote so far to stdout (and stderr, when that goes with it).
  std::string output() const;

 private:
  launch::ProcessSet& set_;
  pid_t pid_ = -1;
  std::string name_;
  std::string stdout_path_;
  std::optional<int> status_;
};

}  // namespace deckhand::test_support
