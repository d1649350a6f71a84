// `deckhand replay rec.mcap`: republishes a recording on DDS with the original timing
// (recorder/replay). Keys in a terminal: space pause/resume, n next message (while paused),
// + / - rate x2 / /2, ] / [ seek +-5 s, 0 back to the start, q quit. Ctrl-C stops. SimControl
// does the same over DDS (START, PAUSE, RESET, replay_rate, replay_seek_s, replay_step:
// replay_commands.hpp, docs/dds_contract.md; --no-sim-control turns it off).
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "deckhand/dds/topic_traits.hpp"
#include "deckhand/replay/replay_commands.hpp"
#include "deckhand/replay/replayer.hpp"
#include "deckhand/rsd_terminal/raw_terminal.hpp"

namespace deckhand::cli {
namespace {

std::atomic<bool> g_stop{false};
void on_stop(int) { g_stop.store(true); }

struct ReplayArgs {
  std::string file;
  double rate = 1.0;
  double start_s = 0.0;
  double end_s = 0.0;
  bool loop = false, paused = false, no_clock = false, quiet = false, no_keys = false;
  bool no_sim_control = false;
  std::string topics, exclude;
  int domain = -1;
  std::string dds_profile = "deckhand_local";
  std::string qos = "replay";
  int wait_readers = 0;
  std::string await_topic;
};

void handle_key(char c, replay::Replayer& r) {
  switch (c) {
    case ' ': r.toggle_pause(); break;
    case 'n': r.step(); break;
    case '+': r.set_rate(r.rate() * 2.0); break;
    case '-': r.set_rate(r.rate() / 2.0); break;
    case ']': r.seek(r.position_s() + 5.0); break;
    case '[': r.seek(std::max(0.0, r.position_s() - 5.0)); break;
    case '0': r.seek(0.0); break;
    case 'q': r.request_stop(); break;
    default: break;
  }
}

int run_replay(const ReplayArgs& a) {
  replay::ReplayOptions o;
  o.path = a.file;
  o.participant.profile = a.dds_profile;
  if (a.domain >= 0) o.participant.domain_id = static_cast<std::uint32_t>(a.domain);
  o.filter.include = record::split_patterns(a.topics);
  o.filter.exclude = record::split_patterns(a.exclude);
  o.writer_profile = a.qos == "lockstep" ? dds::kLockstepWriterProfile : dds::kReplayWriterProfile;
  o.rate = a.rate;
  o.start_s = a.start_s;
  if (a.end_s > 0.0) o.end_s = a.end_s;
  o.loop = a.loop;
  o.start_paused = a.paused;
  o.publish_clock = !a.no_clock;
  o.wait_readers = a.wait_readers;
  if (!a.await_topic.empty()) {
    o.await_topic = a.await_topic.find('/') == std::string::npos ? "deckhand/" + a.await_topic : a.await_topic;
  }
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  replay::Replayer r(o);
  // SimControl steers the replay as the keys do (replay_commands.hpp, docs/dds_contract.md).
  std::unique_ptr<replay::SimControlSteering> steering;
  if (!a.no_sim_control) {
    dds::ParticipantOptions po = o.participant;
    po.name += "_control";
    steering = std::make_unique<replay::SimControlSteering>(r, po);
  }
  std::cout << "replay: " << a.file << ", " << r.topics().size() << " topics, " << r.duration_s() << " s at rate "
            << a.rate << (a.loop ? ", looped" : "") << std::endl;
  std::unique_ptr<rsd_terminal::RawTerminal> raw;
  std::atomic<bool> keys_stop{false};
  std::thread keys;
  if (!a.no_keys && ::isatty(STDIN_FILENO)) {
    raw = std::make_unique<rsd_terminal::RawTerminal>(STDIN_FILENO);
    std::cerr << "replay: keys: space pause/resume, n next message, +/- rate, ]/[ seek 5 s, 0 start, q quit\r\n";
    keys = std::thread([&] {
      while (!keys_stop.load()) {
        pollfd p{STDIN_FILENO, POLLIN, 0};
        if (::poll(&p, 1, 50) <= 0) continue;
        char buf[16];
        const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
        for (ssize_t i = 0; i < n; ++i) handle_key(buf[i], r);
      }
    });
  }
  std::thread status;
  std::atomic<bool> status_stop{false};
  if (!a.quiet) {
    status = std::thread([&] {
      while (!status_stop.load()) {
        for (int i = 0; i < 20 && !status_stop.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        std::cerr << "\rreplay: t " << r.position_s() << " / " << r.duration_s() << " s, rate " << r.rate()
                  << (r.paused() ? " PAUSED " : "        ") << std::flush;
      }
    });
  }
  const replay::ReplayReport rep = r.run(g_stop);
  status_stop.store(true);
  keys_stop.store(true);
  if (status.joinable()) status.join();
  if (keys.joinable()) keys.join();
  raw.reset();
  if (!a.quiet) std::cerr << "\n";
  std::cout << rep.describe();
  if (steering) {
    std::cout << "replay: SimControl commands applied " << steering->applied() << ", refused " << steering->refused()
              << "\n";
  }
  return 0;
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand("replay", "Republish a recording on DDS with its original timing (keys: space, n, +, -, ], [, 0, q)");
  cmd->add_option("file", a->file, "MCAP recording")->required()->check(CLI::ExistingFile);
  cmd->add_option("--rate", a->rate, "Speed factor (2: twice as fast)")->check(CLI::Range(0.001, 1000.0));
  cmd->add_option("--start", a->start_s, "Start this long after the first message, s")
      ->check(plausible(config::Quantity::kTime_s));
  cmd->add_option("--end", a->end_s, "Stop at this position, s")->check(plausible_positive(config::Quantity::kTime_s));
  cmd->add_flag("--loop", a->loop, "Start again at the end");
  cmd->add_flag("--no-sim-control", a->no_sim_control,
                "Ignore SimControl (START, PAUSE, RESET, replay_rate, replay_seek_s, replay_step)");
  cmd->add_flag("--paused", a->paused, "Start paused (space resumes, n steps)");
  cmd->add_option("--topics", a->topics, "Topics to replay: comma-separated globs (default all)");
  cmd->add_option("--exclude", a->exclude, "Topics not to replay (globs)");
  cmd->add_option("--domain", a->domain, "DDS domain id (default $DECKHAND_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--dds-profile", a->dds_profile, "Participant profile");
  cmd->add_option("--qos", a->qos, "replay: best effort, as live frame topics; lockstep: reliable, for --lockstep readers")
      ->check(CLI::IsMember({"replay", "lockstep"}));
  cmd->add_flag("--no-clock", a->no_clock, "Do not publish SimClock (replay the recorded one, if any)");
  cmd->add_option("--wait-readers", a->wait_readers, "Before starting, wait (10 s at most) for this many readers per topic")
      ->check(CLI::Range(0, 64));
  cmd->add_option("--await", a->await_topic,
                  "Lockstep replay: after each VehicleState/RsdState wait for its answer on this topic (RsdCommand, "
                  "TireForces)");
  cmd->add_flag("--no-keys", a->no_keys, "No keyboard control");
  cmd->add_flag("--quiet", a->quiet, "No status line");
  cmd->callback([a] {
    const int rc = run_replay(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace deckhand::cli
