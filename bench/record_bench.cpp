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
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/writer.hpp"
#include "deckhand/launch/process_set.hpp"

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
  app.add_option("--seconds", seconds, "Publishing time per rate");
  app.add_option("--rates", rates, "Message rates to try, msg/s");
  app.add_option("--deckhand", deckhand, "The deckhand tool");
  app.add_option("--domain", domain, "DDS domain");
  app.add_option("--take-poll", take_poll_ms, "The recorder's --take-poll, ms (0: a wake-up per sample)");
  CLI11_PARSE(app, argc, argv);
  const auto dir = std::filesystem::temp_directory_path() / ("record_bench_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::map<std::string, std::string> env = {{"DECKHAND_DOMAIN_ID", std::to_string(domain)}};
  ::setenv("DECKHAND_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  std::string last_file;
  {
    dds::ParticipantOptions po;
    po.name = "record_bench";
    dds::Participant participant(po);
    dds::Writer<msg::VehicleState> writer(participant);  // deckhand_frame_writer, as sim_core's
    std::cout << "profiles: " << participant.profiles_file() << "\n"
              << "rate msg/s | sent | recorded | lost (sequence gaps / DDS rejected / DDS lost / queue dropped) | "
                 "queue high water | recorder CPU | CPU per 1000 msg | load\n";
    for (double rate : rates) {
      launch::ProcessSet set;
      const std::string out = (dir / ("rec_" + std::to_string(static_cast<long>(rate)) + ".mcap")).string();
      const std::string log = out + ".log";
      const pid_t rec = set.start({"record", deckhand, {"record", "--out", out, "--topics", "VehicleState", "--quiet", "--take-poll", take_poll_ms}, env, log, "stdout"});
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
      std::cout << rate << " (achieved " << static_cast<long>(achieved) << ") | " << sent << " | " << received << " | "
                << (ok ? 0 : static_cast<long>(sent) - received) << " (" << gaps << " / " << rejected << " / "
                << dds_lost << " / " << dropped << ") | " << high_water << " | " << cpu << " s | "
                << 1000.0 * cpu / static_cast<double>(sent) * 1e3 << " ms | " << load_average()
                << (ok ? "" : "  LOSS") << std::endl;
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
  std::filesystem::remove_all(dir);
  return 0;
}
