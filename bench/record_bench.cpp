// record_bench: the recorder's cost and its highest loss-free rate, and replay timing error.
// Starts `deckhand record` as a child process (its CPU time from /proc/<pid>/stat), publishes
// VehicleState samples (the real 1 kHz payload, about 700 bytes of CDR) from this process at a
// fixed rate for --seconds, and reads the recorder's own report: received, sequence gaps,
// queue drops. Rates are stepped up until a loss or a rate this process cannot publish.
// Then replays the last recording (`deckhand replay`) and prints its timing error.
// Not in ctest (speed is a benchmark): build/bench/record_bench [--seconds 2] [--rates ...]
#include <CLI/CLI.hpp>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <filesystem>
#include <limits>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/writer.hpp"
#include "deckhand/launch/process_set.hpp"
#include "deckhand/mcap/reader.hpp"

namespace {

using namespace deckhand;
using Clock = std::chrono::steady_clock;

double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto p = s.rfind(')');
  std::istringstream f(s.substr(p + 2));
  std::string x;
  long utime = 0, stime = 0;
  for (int i = 3; i <= 15; ++i) {
    f >> x;
    if (i == 14) utime = std::stol(x);
    if (i == 15) stime = std::stol(x);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

long number_after(const std::string& text, const std::string& key) {
  const auto p = text.find(key);
  return p == std::string::npos ? -1 : std::strtol(text.c_str() + p + key.size(), nullptr, 10);
}

// The 1-minute load average (/proc/loadavg), to state the machine's load with each figure.
double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = 0.0;
  in >> l;
  return l;
}

// Where the samples of a recording were between write() and the recorder's reception: the
// recorder's log time is the DDS reception timestamp (taken when the SHM receive thread of the
// recorder processes the message it popped from its port), the publish time the writer's
// source timestamp (taken in write(), which pushes to the port before it returns). So at time t
// the recorded samples with publish <= t < log are exactly those in the recorder's SHM port
// queue (or in the writer's segment on their way to it). Returns the largest such depth, and
// for every gap in the sequence the depth right after the last sample before the gap was
// pushed: a port queue overflow drops new samples when the queue holds port_queue_capacity
// descriptors, so each gap then starts at a depth equal to that capacity.
struct InFlight {
  std::size_t max_depth = 0;
  double max_latency_ms = 0.0;
  std::size_t gaps = 0;
  std::size_t depth_before_gap_min = 0;
  std::size_t depth_before_gap_max = 0;
  std::vector<std::string> first_gaps;  // details of the first few gaps
};

InFlight in_flight(const std::string& path) {
  std::vector<std::uint64_t> pub, rx;
  std::vector<std::uint32_t> seq;
  const auto r = mcap::McapReader::open(path);
  r.for_each_message({}, [&](const mcap::MessageView& m) {
    seq.push_back(m.sequence);
    pub.push_back(m.publish_time_ns);
    rx.push_back(m.log_time_ns);
  });
  // In write order (sequence): publish times are monotone there.
  std::vector<std::size_t> order(seq.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return seq[a] < seq[b]; });
  std::vector<std::uint64_t> pub_s, rx_sorted = rx;
  std::vector<std::uint32_t> seq_s;
  for (std::size_t i : order) {
    pub_s.push_back(pub[i]);
    seq_s.push_back(seq[i]);
  }
  std::sort(rx_sorted.begin(), rx_sorted.end());
  auto depth_at = [&](std::uint64_t t) {
    const auto pushed = std::upper_bound(pub_s.begin(), pub_s.end(), t) - pub_s.begin();
    const auto popped = std::upper_bound(rx_sorted.begin(), rx_sorted.end(), t) - rx_sorted.begin();
    return pushed > popped ? static_cast<std::size_t>(pushed - popped) : std::size_t{0};
  };
  InFlight f;
  f.depth_before_gap_min = std::numeric_limits<std::size_t>::max();
  for (std::size_t k = 0; k < pub_s.size(); ++k) {
    const std::size_t d = depth_at(pub_s[k]);
    f.max_depth = std::max(f.max_depth, d);
    const std::size_t i = order[k];
    if (rx[i] > pub[i]) f.max_latency_ms = std::max(f.max_latency_ms, static_cast<double>(rx[i] - pub[i]) * 1e-6);
    if (k + 1 < pub_s.size() && seq_s[k + 1] > seq_s[k] + 1) {
      ++f.gaps;
      f.depth_before_gap_min = std::min(f.depth_before_gap_min, d);
      f.depth_before_gap_max = std::max(f.depth_before_gap_max, d);
      if (f.first_gaps.size() < 6) {
        const std::size_t j = order[k + 1];
        const double t0 = static_cast<double>(pub_s[0]);
        std::ostringstream os;
        os << "    gap after seq " << seq_s[k] << ": " << (seq_s[k + 1] - seq_s[k] - 1) << " lost; before it pub "
           << (static_cast<double>(pub[i]) - t0) * 1e-6 << " ms rx " << (static_cast<double>(rx[i]) - t0) * 1e-6
           << " ms (depth " << d << "), after it pub " << (static_cast<double>(pub[j]) - t0) * 1e-6 << " ms rx "
           << (static_cast<double>(rx[j]) - t0) * 1e-6 << " ms (depth " << depth_at(pub[j]) << ")";
        f.first_gaps.push_back(os.str());
      }
    }
  }
  if (f.gaps == 0) f.depth_before_gap_min = 0;
  return f;
}

std::string read(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Recorder cost, loss-free rate and replay timing error"};
  double seconds = 2.0;
  std::vector<double> rates = {1000, 5000, 10000, 20000, 30000, 40000};
  std::string deckhand = DECKHAND_CLI;
  int domain = 79;
  std::string take_poll_ms = "1";
  std::string writer_profiles, recorder_profiles;
  bool keep = false;
  bool show_gaps = false;
  std::string compare_profile;
  app.add_option("--seconds", seconds, "Publishing time per rate");
  app.add_option("--rates", rates, "Message rates to try, msg/s");
  app.add_option("--deckhand", deckhand, "The deckhand tool");
  app.add_option("--domain", domain, "DDS domain");
  app.add_option("--take-poll", take_poll_ms, "The recorder's --take-poll, ms (0: a wake-up per sample)");
  app.add_option("--writer-profiles", writer_profiles, "Profiles file of this (writing) process; default as every process");
  app.add_option("--recorder-profiles", recorder_profiles, "Profiles file of the recorder ($DECKHAND_DDS_PROFILES)");
  app.add_option("--compare-profile", compare_profile,
                 "Also run each rate with the recorder on this participant profile (e.g. deckhand_local), right after");
  app.add_flag("--gaps", show_gaps, "Print the first gaps of each run (times from the first sample)");
  app.add_flag("--keep", keep, "Keep the recordings (their directory is printed)");
  CLI11_PARSE(app, argc, argv);
  const auto dir = std::filesystem::temp_directory_path() / ("record_bench_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::map<std::string, std::string> env = {{"DECKHAND_DOMAIN_ID", std::to_string(domain)}};
  if (!recorder_profiles.empty()) env["DECKHAND_DDS_PROFILES"] = recorder_profiles;
  ::setenv("DECKHAND_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  std::string last_file;
  {
    dds::ParticipantOptions po;
    po.name = "record_bench";
    po.profiles_file = writer_profiles;
    dds::Participant participant(po);
    dds::Writer<msg::VehicleState> writer(participant);  // deckhand_frame_writer, as sim_core's
    std::cout << "profiles: " << participant.profiles_file() << "\n"
              << "rate msg/s | sent | recorded | lost (sequence gaps / DDS rejected / DDS lost / queue dropped) | "
                 "queue high water | recorder CPU | CPU per 1000 msg | load | in flight: max depth, "
                 "max latency, depth at each gap (min..max)\n";
    // Each rate with the recorder's default participant profile, then (--compare-profile) with
    // another one right after it: an A/B pair under the same machine load.
    std::vector<std::pair<double, std::string>> runs;
    for (double rate : rates) {
      runs.emplace_back(rate, "");
      if (!compare_profile.empty()) runs.emplace_back(rate, compare_profile);
    }
    for (const auto& [rate, profile] : runs) {
      launch::ProcessSet set;
      const std::string out = (dir / ("rec_" + std::to_string(static_cast<long>(rate)) + (profile.empty() ? "" : "_" + profile) + ".mcap")).string();
      std::vector<std::string> args = {"record", "--out", out, "--topics", "VehicleState", "--quiet", "--take-poll", take_poll_ms};
      if (!profile.empty()) args.insert(args.end(), {"--dds-profile", profile});
      const std::string log = out + ".log";
      const pid_t rec = set.start({"record", deckhand, args, env, log, "stdout"});
      while (!std::filesystem::exists(out + ".part")) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      writer.wait_for_readers(1, std::chrono::seconds(10));
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      const double cpu0 = cpu_seconds(rec);
      msg::VehicleState s;
      s.vehicle_id(1);
      const auto period = std::chrono::duration<double>(1.0 / rate);
      const auto t0 = Clock::now();
      const auto n = static_cast<std::uint64_t>(rate * seconds);
      std::uint64_t sent = 0;
      for (std::uint64_t k = 0; k < n; ++k) {
        const auto due = t0 + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(k));
        if (Clock::now() < due) std::this_thread::sleep_until(due);
        s.stamp().step(k);
        s.stamp().sim_time_s(static_cast<double>(k) * 1e-3);
        s.x_m(0.001 * static_cast<double>(k));
        if (writer.write(s)) ++sent;
      }
      const double achieved = static_cast<double>(sent) / std::chrono::duration<double>(Clock::now() - t0).count();
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      const double cpu = cpu_seconds(rec) - cpu0;
      set.signal(rec, SIGINT);
      set.wait(rec, std::chrono::seconds(20));
      const std::string text = read(log);
      const long received = number_after(text, "VehicleState: received ");
      // Where a sample can be lost, each counted by the recorder: a gap in the writer's
      // sequence numbers (never reached the reader history: SHM port queue or the sender's
      // segment; or overwritten in a KEEP_LAST history), a DDS rejection (KEEP_ALL history
      // full: the take thread fell behind), SAMPLE_LOST, a drop at the queue to the writing thread.
      const long gaps = number_after(text, "missing from the writers' sequence ");
      const long rejected = number_after(text, "rejected ");
      const long dds_lost = number_after(text, "DDS lost ");
      const long high_water = number_after(text, "queue high water ");
      const long dropped = number_after(text, ", dropped ");
      const bool ok = text.find("record: nothing lost") != std::string::npos && received == static_cast<long>(sent);
      std::cout << (profile.empty() ? "" : profile + " ") << rate << " (achieved " << static_cast<long>(achieved) << ") | " << sent << " | " << received << " | "
                << (ok ? 0 : static_cast<long>(sent) - received) << " (" << gaps << " / " << rejected << " / "
                << dds_lost << " / " << dropped << ") | " << high_water << " | " << cpu << " s | "
                << 1000.0 * cpu / static_cast<double>(sent) * 1e3 << " ms | " << load_average()
                << " | ";
      try {
        const InFlight f = in_flight(out);
        std::cout << f.max_depth << ", " << f.max_latency_ms << " ms, " << f.gaps << " gaps";
        if (f.gaps) std::cout << " at " << f.depth_before_gap_min << ".." << f.depth_before_gap_max;
        if (show_gaps) for (const auto& g : f.first_gaps) std::cout << "\n" << g;
      } catch (const std::exception& e) {
        std::cout << "(" << e.what() << ")";
      }
      std::cout << (ok ? "" : "  LOSS") << std::endl;
      last_file = out;
      set.stop_all();
    }
  }
  // Replay timing of the last recording (no reader needed for the timing of the writes).
  launch::ProcessSet set;
  const std::string log = (dir / "replay.log").string();
  const pid_t rp = set.start({"replay", deckhand, {"replay", last_file, "--quiet", "--no-keys"}, env, log, "stdout"});
  set.wait(rp, std::chrono::seconds(120));
  std::cout << read(log);
  set.stop_all();
  if (keep) {
    std::cout << "recordings kept in " << dir.string() << "\n";
  } else {
    std::filesystem::remove_all(dir);
  }
  return 0;
}
