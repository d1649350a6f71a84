#include "deckhand/launch/process_set.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "deckhand/dds/shm_files.hpp"

extern char** environ;

namespace deckhand::launch {
namespace {

// Poll interval while waiting for children.
constexpr auto kPollInterval = std::chrono::milliseconds(10);

ProcessExit decode(int status) {
  ProcessExit e;
  e.exited = true;
  if (WIFEXITED(status)) e.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
  return e;
}

}  // namespace

ProcessSet::~ProcessSet() { stop_all(); }

pid_t ProcessSet::start(const ProcessSpec& spec) {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv(*e);
    const auto eq = kv.find('=');
    if (eq != std::string::npos) env[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const auto& k : spec.unset_env) env.erase(k);
  for (const auto& [k, v] : spec.env) env[k] = v;
  if (auto d = env.find("DECKHAND_DOMAIN_ID"); d != env.end()) {
    char* end = nullptr;
    const unsigned long id = std::strtoul(d->second.c_str(), &end, 10);
    if (end != d->second.c_str() && *end == '\0') domains_.insert(static_cast<std::uint32_t>(id));
  }
  std::vector<std::string> env_strings;
  for (const auto& [k, v] : env) env_strings.push_back(k + "=" + v);
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_strings;
  argv_strings.push_back(spec.executable);
  for (const auto& a : spec.args) argv_strings.push_back(a);
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!spec.stdout_file.empty()) {
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, spec.stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (spec.stderr_file == "stdout") {
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  } else if (!spec.stderr_file.empty()) {
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, spec.stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, spec.executable.c_str(), &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + spec.name + " (" + spec.executable + "): " + std::strerror(rc));
  }
  children_[pid] = Child{spec.name, {}};
  return pid;
}

ProcessExit ProcessSet::poll(pid_t pid) {
  auto it = children_.find(pid);
  if (it == children_.end()) return {};
  if (!it->second.exit.exited) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) it->second.exit = decode(status);
  }
  return it->second.exit;
}

std::optional<ProcessExit> ProcessSet::wait(pid_t pid, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const ProcessExit e = poll(pid);
    if (e.exited) return e;
    if (std::chrono::steady_clock::now() >= until) return std::nullopt;
    std::this_thread::sleep_for(kPollInterval);
  }
}

void ProcessSet::signal(pid_t pid, int sig) {
  if (running(pid)) ::kill(pid, sig);
}

bool ProcessSet::running(pid_t pid) {
  auto it = children_.find(pid);
  return it != children_.end() && !poll(pid).exited;
}

const std::string& ProcessSet::name_of(pid_t pid) const {
  static const std::string unknown = "?";
  auto it = children_.find(pid);
  return it == children_.end() ? unknown : it->second.name;
}

void ProcessSet::stop_all(std::chrono::milliseconds grace) {
  bool any = false;
  for (auto& [pid, c] : children_) {
    if (!poll(pid).exited) {
      ::kill(pid, SIGTERM);
      any = true;
    }
  }
  if (any) {
    const auto until = std::chrono::steady_clock::now() + grace;
    for (auto& [pid, c] : children_) {
      while (!poll(pid).exited && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(kPollInterval);
      if (!poll(pid).exited) {
        ::kill(pid, SIGKILL);
        int status = 0;
        if (waitpid(pid, &status, 0) == pid) c.exit = decode(status);
      }
    }
  }
  if (children_.empty()) return;
  // Every child of these domains is gone: their port files are orphans now (Fast DDS keeps a
  // port file after a clean shutdown for reuse, and a later run of the domain would match it).
  if (domains_.empty()) dds::remove_stale_shm_files();
  for (std::uint32_t d : domains_) dds::remove_domain_shm_files(d);
}

std::string process_bin_dir() {
  if (const char* d = std::getenv("DECKHAND_BIN_DIR"); d != nullptr && *d != '\0') return d;
  std::error_code ec;
  const auto exe = std::filesystem::canonical("/proc/self/exe", ec);
  if (ec) return "bin";
  return (exe.parent_path().parent_path() / "bin").string();
}

}  // namespace deckhand::launch
