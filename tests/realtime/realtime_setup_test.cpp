#include "deckhand/realtime/realtime_setup.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <memory>
#include <string>

#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

namespace deckhand::realtime {
namespace {

// AddressSanitizer's runtime intercepts mlockall/munlockall as no-ops that return 0
// (compiler-rt: "AddressSanitizer ignores mlock/mlockall/munlock/munlockall"), so in an
// ASan build "locked" cannot be checked: nothing is locked and no limit refuses it.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMlockIsANoOp = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kMlockIsANoOp = true;
#else
constexpr bool kMlockIsANoOp = false;
#endif
#else
constexpr bool kMlockIsANoOp = false;
#endif

// Locked memory of this process from /proc/self/status (kB), -1 if unknown.
long locked_kb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmLck:") {
      long kb = -1;
      in >> kb;
      return kb;
    }
    std::getline(in, key);
  }
  return -1;
}

int thread_policy(int* priority) {
  int policy = -1;
  sched_param sp{};
  pthread_getschedparam(pthread_self(), &policy, &sp);
  *priority = sp.sched_priority;
  return policy;
}

TEST(RealtimeSetup, ReportsWhatTheSystemActuallyGrantedAndUndoesIt) {
  RealtimeRequest req;
  req.fifo_priority = 1;  // the lowest: harmless if granted
  const RealtimeReport r = setup_realtime(req);
  int prio = 0;
  const int policy = thread_policy(&prio);
  EXPECT_EQ(r.fifo, policy == SCHED_FIFO);
  if (r.fifo) {
    EXPECT_EQ(prio, r.fifo_priority);
    EXPECT_EQ(r.fifo_errno, 0);
  } else {
    EXPECT_NE(r.fifo_errno, 0);
  }
  EXPECT_EQ(r.memory_locked, r.memory_lock_errno == 0);
  if (r.memory_locked && !kMlockIsANoOp) {
    EXPECT_GT(locked_kb(), 0);
  }
  EXPECT_GE(r.stack_prefaulted_bytes, req.prefault_stack_bytes / 2);
  EXPECT_GE(r.timer_slack_ns, 0);  // PR_SET_TIMERSLACK needs no privilege (SCHED_FIFO threads report 0)
  EXPECT_LE(r.timer_slack_ns, 1);
  EXPECT_FALSE(r.describe().empty());
  std::cout << "granted here: " << r.describe() << "\n";
  release_realtime(r);
  EXPECT_EQ(thread_policy(&prio), SCHED_OTHER);
  EXPECT_LE(locked_kb(), 0);
}

// In a child process without privileges (root drops to nobody; RLIMIT_RTPRIO 0 and a
// 64 KiB RLIMIT_MEMLOCK either way), everything is refused with ONE warning line.
TEST(RealtimeSetup, UnprivilegedItIsRefusedWithOneWarningAndDoesNotThrow) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    rlimit none{0, 0};
    rlimit small{64 * 1024, 64 * 1024};
    if (setrlimit(RLIMIT_RTPRIO, &none) != 0 || setrlimit(RLIMIT_MEMLOCK, &small) != 0) _exit(10);
    if (getuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(11);
    auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(16);
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", sink));
    RealtimeReport r;
    try {
      r = setup_realtime({});
    } catch (...) {
      _exit(12);
    }
    if (r.fifo || r.fifo_errno != EPERM) _exit(13);
    if (!kMlockIsANoOp && (r.memory_locked || r.memory_lock_errno == 0)) _exit(14);
    const auto lines = sink->last_formatted();
    if (lines.size() != 1) _exit(15);
    if (lines[0].find("warning") == std::string::npos || lines[0].find("no SCHED_FIFO") == std::string::npos ||
        (!kMlockIsANoOp && lines[0].find("memory not locked") == std::string::npos)) {
      _exit(16);
    }
    if (r.stack_prefaulted_bytes == 0) _exit(17);
    if (r.timer_slack_ns != 1) _exit(18);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  // 10 limits, 11 setuid, 12 threw, 13 FIFO granted, 14 memory locked, 15 not one line,
  // 16 line text, 17 no stack pre-fault, 18 timer slack not set.
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

void* prefault_a_lot(void* out) {
  *static_cast<std::size_t*>(out) = prefault_stack(std::size_t{1} << 30);  // 1 GiB asked
  return nullptr;
}

TEST(RealtimeSetup, StackPrefaultStopsShortOfTheThreadsStack) {
  EXPECT_EQ(prefault_stack(64 * 1024), 64u * 1024u);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  constexpr std::size_t kStack = 512 * 1024;
  pthread_attr_setstacksize(&attr, kStack);
  std::size_t touched = 0;
  pthread_t t;
  ASSERT_EQ(pthread_create(&t, &attr, prefault_a_lot, &touched), 0);
  pthread_join(t, nullptr);
  pthread_attr_destroy(&attr);
  EXPECT_GT(touched, kStack / 2);
  EXPECT_LT(touched, kStack);
}

}  // namespace
}  // namespace deckhand::realtime
