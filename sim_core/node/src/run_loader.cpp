#include "deckhand/sim_core/node/run_loader.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace deckhand::sim_core::node {
namespace {

// How often the loader thread looks for a request or a retired run.
constexpr auto kPollPeriod = std::chrono::milliseconds(20);

}  // namespace

std::unique_ptr<LoadedRun> load_run(const std::string& scenario_path, const FrameSessionOptions& options) {
  auto r = std::make_unique<LoadedRun>();
  r->scenario = load_scenario_file(scenario_path);
  r->session = std::make_unique<FrameSession>(r->scenario, options);
  r->fallback = std::make_unique<tire_model::VehicleTires>(r->session->make_tire_side());
  const double rate = options.run.output_rate_hz.value_or(r->scenario.output_rate_hz);
  r->out_every = frames_per_output(options.run.frame_hz, rate);
  r->table = OutputTable(r->session->channel_names());
  r->table.reserve(static_cast<std::size_t>(r->session->final_step() / static_cast<std::uint64_t>(r->out_every)) + 2);
  r->row.reserve(r->session->channel_names().size());
  return r;
}

RunLoader::RunLoader(std::string scenario_dir, FrameSessionOptions options)
    : dir_(std::move(scenario_dir)), options_(std::move(options)), thread_([this] { loop(); }) {}

RunLoader::~RunLoader() {
  stop_.store(true);
  thread_.join();
  delete ready_.exchange(nullptr);
  delete retired_.exchange(nullptr);
}

bool RunLoader::request(std::string_view name) {
  Name n;
  if (name.size() >= n.text.size()) return false;
  std::memcpy(n.text.data(), name.data(), name.size());
  pending_.fetch_add(1, std::memory_order_acq_rel);
  if (!requests_.push(n)) {
    pending_.fetch_sub(1, std::memory_order_acq_rel);
    return false;
  }
  return true;
}

std::unique_ptr<LoadedRun> RunLoader::take() {
  std::unique_ptr<LoadedRun> r(ready_.exchange(nullptr, std::memory_order_acq_rel));
  if (r) pending_.fetch_sub(1, std::memory_order_acq_rel);
  return r;
}

void RunLoader::retire(std::unique_ptr<LoadedRun> old) {
  // A run retired before the loader destroyed the previous one is destroyed here (rare).
  delete retired_.exchange(old.release());
}

void RunLoader::loop() {
  Name n;
  while (!stop_.load()) {
    std::this_thread::sleep_for(kPollPeriod);
    delete retired_.exchange(nullptr);
    if (ready_.load(std::memory_order_acquire) != nullptr) continue;  // the last one not yet taken
    if (!requests_.pop(n)) continue;
    const std::string name(n.text.data());
    try {
      const std::string path = resolve_scenario_in(dir_, name);
      std::unique_ptr<LoadedRun> r = load_run(path, options_);
      spdlog::info("sim_core: scenario {} loaded ({})", r->scenario.name, path);
      ready_.store(r.release(), std::memory_order_release);
    } catch (const std::exception& e) {
      failures_.fetch_add(1, std::memory_order_relaxed);
      pending_.fetch_sub(1, std::memory_order_acq_rel);
      spdlog::error("sim_core: LOAD_SCENARIO '{}' refused: {}", name, e.what());
    }
  }
}

}  // namespace deckhand::sim_core::node
