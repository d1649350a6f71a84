#include "deckhand/test_support/child_process.hpp"

#include <signal.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace deckhand::test_support {

ChildProcess::ChildProcess(launch::ProcessSet& set, const ChildOptions& o) : set_(set) {
  if (o.argv.empty()) throw std::runtime_error("ChildProcess: empty argv");
  name_ = o.argv.front();
  stdout_path_ = o.stdout_path.empty() ? "/dev/null" : o.stdout_path;
  launch::ProcessSpec spec;
  spec.name = name_;
  spec.executable = o.argv.front();
  spec.args.assign(o.argv.begin() + 1, o.argv.end());
  for (const auto& [key, value] : o.env) {
    if (value) spec.env[key] = *value;
    else spec.unset_env.push_back(key);
  }
  spec.stdout_file = stdout_path_;
  spec.stderr_file = o.stderr_path.empty() ? "stdout" : o.stderr_path;
  pid_ = set_.start(spec);
}

ChildProcess::~ChildProcess() { stop(); }

std::optional<int> ChildProcess::wait_for(std::chrono::milliseconds timeout) {
  if (status_) return status_;
  if (const auto e = set_.wait(pid_, timeout)) status_ = e->status();
  return status_;
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
  if (status_) return *status_;
  set_.signal(pid_, SIGTERM);
  if (const auto s = wait_for(grace)) return *s;
  set_.signal(pid_, SIGKILL);
  return wait_for(std::chrono::milliseconds(5000)).value_or(-1);
}

bool ChildProcess::running() {
  if (status_) return false;
  const launch::ProcessExit e = set_.poll(pid_);
  if (e.exited) status_ = e.status();
  return !status_.has_value();
}

std::string ChildProcess::output() const {
  std::ifstream in(stdout_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace deckhand::test_support
