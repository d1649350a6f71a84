// Shared fixtures of the DDS transport tests.
//
// Domain ids 100..149 belong to these tests, one per test, so that parallel ctest runs never
// cross-talk. Every test derives from DdsTest, whose TearDown removes the Fast DDS
// shared-memory files nobody holds any more (this test's, also after a failed assertion, and
// those of helper processes it killed).
#pragma once

#include <gtest/gtest.h>

#include <dirent.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/shm_files.hpp"

extern char** environ;

namespace deckhand::dds::testing {

class DdsTest : public ::testing::Test {
 protected:
  void TearDown() override {
    remove_stale_shm_files();
    for (std::uint32_t d : domains_) remove_domain_shm_files(d);
  }

  // Registers `domain` for clean-up (options() does it for the domains it is given).
  // A run killed earlier (no TearDown) may have left orphan ports of this domain, and Fast DDS
  // can crash reusing one (seen: SIGSEGV in ControllerKilledIsSeenThroughLiveliness), so they
  // go before the test's first participant of the domain (ports in use are never touched).
  // A helper child (a test run as a subprocess with DECKHAND_TEST_HELPER_DOMAIN set) skips
  // it: its parent test's participant of the same domain is alive, and
  // remove_domain_shm_files() is only safe when no participant of the domain is (it unlinks
  // ports and their named mutexes without taking Fast DDS's per-port mutex). The parent
  // removes what the killed helper leaves.
  void use_domain(std::uint32_t domain) {
    if (!domains_.insert(domain).second || std::getenv("DECKHAND_TEST_HELPER_DOMAIN") != nullptr) return;
    remove_domain_shm_files(domain);
  }

  ParticipantOptions options(std::uint32_t domain, const std::string& name = "test") {
    use_domain(domain);
    ParticipantOptions o;
    o.domain_id = domain;
    o.name = name;
    return o;
  }

 private:
  std::set<std::uint32_t> domains_;
};

// Polls `condition` until true or `timeout`; returns the final value.
template <class Condition>
bool eventually(Condition condition,
                std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// Sets an environment variable for the scope, restoring the previous value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A helper process, killed (SIGKILL) and reaped when the object goes.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], nullptr, nullptr, args.data(), environ) != 0) pid_ = -1;
  }
  ~ChildProcess() { kill_now(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  void kill_now() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

// Inode numbers of the sockets this process has open.
inline std::set<std::string> own_socket_inodes() {
  std::set<std::string> inodes;
  if (DIR* dir = opendir("/proc/self/fd")) {
    while (const dirent* e = readdir(dir)) {
      char target[128] = {};
      const std::string link = std::string("/proc/self/fd/") + e->d_name;
      const ssize_t n = readlink(link.c_str(), target, sizeof target - 1);
      const std::string t(target, n > 0 ? static_cast<std::size_t>(n) : 0);
      if (t.rfind("socket:[", 0) == 0) inodes.insert(t.substr(8, t.size() - 9));
    }
    closedir(dir);
  }
  return inodes;
}

// Local address ("a.b.c.d:port") of every UDP/IPv4 socket this process has open.
inline std::vector<std::string> own_udp_sockets() {
  const std::set<std::string> inodes = own_socket_inodes();
  std::vector<std::string> sockets;
  std::ifstream udp("/proc/net/udp");
  std::string line;
  std::getline(udp, line);  // header
  while (std::getline(udp, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state, queues, timer, retransmit, uid, timeout, inode;
    fields >> slot >> local >> remote >> state >> queues >> timer >> retransmit >> uid >> timeout >> inode;
    if (inodes.count(inode) == 0) continue;
    // local = "0100007F:1CE8": address little endian hex, port hex
    const unsigned long address = std::stoul(local.substr(0, 8), nullptr, 16);
    const unsigned long port = std::stoul(local.substr(9), nullptr, 16);
    std::ostringstream out;
    out << (address & 0xff) << '.' << ((address >> 8) & 0xff) << '.' << ((address >> 16) & 0xff)
        << '.' << ((address >> 24) & 0xff) << ':' << port;
    sockets.push_back(out.str());
  }
  return sockets;
}

// Number of UDP/IPv6 sockets this process has open (Deckhand profiles use none).
inline std::size_t own_udp6_socket_count() {
  const std::set<std::string> inodes = own_socket_inodes();
  std::size_t count = 0;
  std::ifstream udp("/proc/net/udp6");
  std::string line;
  std::getline(udp, line);
  while (std::getline(udp, line)) {
    std::istringstream fields(line);
    std::string f[10];
    for (auto& x : f) fields >> x;
    if (inodes.count(f[9]) != 0) ++count;
  }
  return count;
}

}  // namespace deckhand::dds::testing
