// `deckhand launch <scenario>`: the distributed system on this host (launch/launch.hpp).
#include <atomic>
#include <csignal>
#include <memory>

#include "cli/commands.hpp"
#include "deckhand/tire_model/model_registry.hpp"
#include "deckhand/launch/launch.hpp"

namespace deckhand::cli {
namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

void add_launch_command(CLI::App& app) {
  auto o = std::make_shared<launch::LaunchOptions>();
  auto duration = std::make_shared<double>(0.0);
  auto frame_hz = std::make_shared<double>(0.0);
  auto domain = std::make_shared<int>(-1);
  auto* cmd = app.add_subcommand(
      "launch", "Run sim_core, tire_service (and an RSD controller) over DDS on this host; Ctrl-C stops all cleanly");
  cmd->add_option("scenario", o->scenario, "Scenario file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--mode", o->mode, "realtime (fixed frame, deadlines) | lockstep (deterministic)")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  cmd->add_option("--duration", *duration, "Simulated time, s (default: the scenario's)")->check(CLI::PositiveNumber);
  cmd->add_option("--frame-hz", *frame_hz, "Frame rate, Hz (default 1000)")->check(CLI::Range(1.0, 20000.0));
  cmd->add_option("--out", o->out_csv, "Write the run as a measurement CSV (+ YAML sidecar)");
  cmd->add_option("--controller", o->controller,
                  "none: the scenario drives the claw; scripted: rsd_controller closes the loop on the scenario's "
                  "manoeuvre; operator: rsd_controller takes keyboard commands")
      ->check(CLI::IsMember({"none", "scripted", "operator"}));
  cmd->add_option("--domain", *domain, "DDS domain id (default 100 + pid % 100)")->check(CLI::Range(0, 232));
  cmd->add_option("--tire-model", o->tire_model, "Tire model on every wheel (the registry's names)")
      ->check(CLI::IsMember(tire_model::steady_state_model_names()));
  cmd->add_option("--effects", o->effects, "Effects relative to the default model");
  cmd->add_option("--record", o->record_path, "Also record the topics to this MCAP file (recorder joins before sim_core)");
  cmd->add_option("--record-topics", o->record_topics, "Topics to record: comma-separated globs (default all)");
  cmd->add_option("--log-dir", o->log_dir, "Write each process's output to DIR/<process>.log");
  cmd->add_flag("--no-progress", [o](std::int64_t) { o->progress = false; }, "No status line per second");
  cmd->add_flag("--station", o->station,
                "Also start the operator-training web station (127.0.0.1:8080; the RSD controller unless --controller)");
  cmd->callback([o, duration, frame_hz, domain]() {
    if (*duration > 0.0) o->duration_s = *duration;
    if (*frame_hz > 0.0) o->frame_hz = *frame_hz;
    if (*domain >= 0) o->domain_id = static_cast<std::uint32_t>(*domain);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const int rc = launch::run_launch(*o, g_stop);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

// `deckhand station [--port P] <scenario>`: the simulation (sim_core with the station as its RSD
// controller, tire_service) and the web station in front of it; prints the URL.
void add_station_command(CLI::App& app) {
  auto o = std::make_shared<launch::LaunchOptions>();
  auto port = std::make_shared<int>(8080);
  auto address = std::make_shared<std::string>("127.0.0.1");
  auto duration = std::make_shared<double>(1800.0);
  auto domain = std::make_shared<int>(-1);
  auto* cmd = app.add_subcommand("station", "The operator-training web station with the simulation behind it");
  cmd->add_option("scenario", o->scenario, "Scenario file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--port", *port, "HTTP port of the station")->check(CLI::Range(0, 65535));
  cmd->add_option("--address", *address, "Bind address (not loopback: commands need the token it prints)");
  cmd->add_option("--duration", *duration, "Simulated time before the core ends, s (RESET starts again at 0)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--domain", *domain, "DDS domain id (default 100 + pid % 100)")->check(CLI::Range(0, 232));
  cmd->add_option("--log-dir", o->log_dir, "Write each process's output to DIR/<process>.log");
  cmd->callback([o, port, address, duration, domain]() {
    o->station = true;
    o->station_args = {"--port", std::to_string(*port), "--address", *address};
    o->duration_s = *duration;
    o->progress = false;
    if (*domain >= 0) o->domain_id = static_cast<std::uint32_t>(*domain);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const int rc = launch::run_launch(*o, g_stop);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace deckhand::cli
