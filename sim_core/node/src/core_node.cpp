#include "deckhand/sim_core/node/core_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include "deckhand/dds/callback_reader_thread.hpp"
#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/publish_thread.hpp"
#include "deckhand/dds/reader.hpp"
#include "deckhand/dds/reader_thread.hpp"
#include "deckhand/dds/writer.hpp"
#include "deckhand/realtime/frame_clock.hpp"
#include "deckhand/realtime/frame_statistics.hpp"
#include "deckhand/realtime/input_guard.hpp"
#include "deckhand/realtime/log_histogram.hpp"
#include "deckhand/realtime/monotonic_clock.hpp"
#include "deckhand/realtime/realtime_setup.hpp"
#include "deckhand/realtime/spsc_queue.hpp"
#include "deckhand/sim_core/io/result_writer.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/sim_core/node/run_loader.hpp"
#include "deckhand/sim_core/node/sim_commands.hpp"
#include "deckhand/sim_core/node/state_translate.hpp"
#include "deckhand/translate/message_guards.hpp"
#include "deckhand/translate/wheel_translate.hpp"

namespace deckhand::sim_core::node {
namespace {

using Clock = std::chrono::steady_clock;

// Waits (polling every 10 ms, before the first frame) until `path` exists.
bool wait_for_file(const std::string& path, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  std::error_code ec;
  while (!std::filesystem::exists(path, ec)) {
    if (Clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What the status thread and Health read of the frame thread's progress (relaxed atomics).
struct Progress {
  std::atomic<std::uint64_t> step{0};
  std::atomic<double> sim_time_s{0.0};
  std::atomic<std::uint64_t> tire_misses{0};
  std::atomic<std::uint64_t> rejected{0};
  std::atomic<std::uint32_t> degraded_flags{0};
  std::atomic<bool> paused{false};
  std::atomic<std::uint64_t> commands_refused{0};
  std::atomic<const char*> last_refusal{nullptr};  // a static text (sim_commands.hpp)
};

}  // namespace

struct CoreNode::Impl {
  CoreNodeOptions o;
  std::unique_ptr<LoadedRun> run;      // the scenario being run (LOAD_SCENARIO swaps it)
  std::unique_ptr<RunLoader> loader;   // LOAD_SCENARIO off the frame thread
  RunConditions conditions;            // what SET_PARAMETER / INJECT_FAULT have set
  bool start_after_load = false;       // a START came while a LOAD_SCENARIO was loading

  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Writer<msg::VehicleState>> vs_writer;
  std::unique_ptr<dds::Writer<msg::RsdState>> rs_writer;
  std::unique_ptr<dds::Writer<msg::Health>> health_writer;
  std::unique_ptr<dds::Reader<msg::TireForces>> tf_reader;
  std::unique_ptr<dds::Reader<msg::RsdCommand>> cmd_reader;
  std::unique_ptr<dds::Reader<msg::SimControl>> ctl_reader;
  std::unique_ptr<dds::Reader<msg::ShipMotion>> ship_reader;
  std::unique_ptr<dds::PublishThread<msg::VehicleState>> vs_pub;
  std::unique_ptr<dds::PublishThread<msg::RsdState>> rs_pub;
  std::unique_ptr<dds::PublishThread<msg::Health>> health_pub;
  std::unique_ptr<dds::ReaderThread<msg::TireForces>> tf_in;
  std::unique_ptr<dds::ReaderThread<msg::RsdCommand>> cmd_in;
  // SimControl commands are queued, never merged: every START, SET_PARAMETER, ... counts.
  realtime::SpscQueue<msg::SimControl, 64> ctl_queue;
  std::unique_ptr<dds::CallbackReaderThread<msg::SimControl>> ctl_in;
  std::unique_ptr<dds::ReaderThread<msg::ShipMotion>> ship_in;

  realtime::InputGuard guard;
  realtime::InputGuard::TopicId g_tire = 0, g_cmd = 0, g_ctl = 0, g_ship = 0;
  Progress progress;

  // Frame-thread state (preallocated).
  msg::VehicleState vs;
  msg::RsdState rs;
  msg::Health health;
  msg::SimControl ctl;
  tire_model::VehicleTires::States tire_states{};
  WheelAnswers answers{};

  // SimControl SET_PARAMETER / INJECT_FAULT / LOAD_SCENARIO (frame thread).
  void sim_command(const msg::SimControl& c, bool& paused);
  void refuse(const char* why) {
    progress.commands_refused.fetch_add(1, std::memory_order_relaxed);
    progress.last_refusal.store(why, std::memory_order_relaxed);
  }
};

void CoreNode::Impl::sim_command(const msg::SimControl& c, bool& paused) {
  FrameSession& session = *run->session;
  const std::string_view arg(c.argument().c_str(), c.argument().size());
  const char* why = nullptr;
  switch (c.command()) {
    // Commands act in the order sent: a START or PAUSE after a LOAD_SCENARIO that is still
    // loading applies to the loaded run.
    case msg::SimCommand::START:
      if (loader->busy()) {
        start_after_load = true;
      } else {
        paused = false;
      }
      break;
    case msg::SimCommand::PAUSE:
      paused = true;
      start_after_load = false;
      break;
    case msg::SimCommand::RESET:
      session.reset();
      conditions.model.castor_pinned = false;  // a new castor angle: the pin drops in again near centre
      session.set_conditions(conditions.model);
      tire_states = {};
      guard.reset_stamps();
      break;
    case msg::SimCommand::SET_PARAMETER:
      why = apply_parameter(arg, c.value(), conditions);
      if (why == nullptr) session.set_conditions(conditions.model);
      break;
    case msg::SimCommand::INJECT_FAULT:
      why = apply_fault(arg, c.value(), session.state()[kCastor], conditions);
      if (why == nullptr) session.set_conditions(conditions.model);
      break;
    case msg::SimCommand::LOAD_SCENARIO:
      if (!loader->request(arg)) why = "LOAD_SCENARIO: 8 loads queued already, or the name is too long";
      break;
    default: why = "SimControl: unknown command"; break;
  }
  if (why != nullptr) refuse(why);
}

CoreNode::CoreNode(const CoreNodeOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.o = options;
  im.run = load_run(options.scenario, options.session);
  const std::string dir = options.scenario_dir.empty()
                              ? std::filesystem::absolute(options.scenario).parent_path().string()
                              : options.scenario_dir;
  im.loader = std::make_unique<RunLoader>(dir, options.session);

  im.g_tire = translate::add_tire_forces_topic(im.guard);
  im.g_cmd = translate::add_rsd_command_topic(im.guard);
  im.g_ctl = translate::add_sim_control_topic(im.guard);
  im.g_ship = translate::add_ship_motion_topic(im.guard);

  dds::ParticipantOptions po;
  po.name = "sim_core";
  po.profile = options.dds_profile;
  im.participant = std::make_unique<dds::Participant>(po);
  const bool lock = options.mode == TimingMode::kLockstep;
  using dds::kLockstepReaderProfile;
  using dds::kLockstepWriterProfile;
  im.vs_writer = lock ? std::make_unique<dds::Writer<msg::VehicleState>>(*im.participant, kLockstepWriterProfile)
                      : std::make_unique<dds::Writer<msg::VehicleState>>(*im.participant);
  im.tf_reader = lock ? std::make_unique<dds::Reader<msg::TireForces>>(*im.participant, kLockstepReaderProfile)
                      : std::make_unique<dds::Reader<msg::TireForces>>(*im.participant);
  im.rs_writer = lock ? std::make_unique<dds::Writer<msg::RsdState>>(*im.participant, kLockstepWriterProfile)
                      : std::make_unique<dds::Writer<msg::RsdState>>(*im.participant);
  im.cmd_reader = lock ? std::make_unique<dds::Reader<msg::RsdCommand>>(*im.participant, kLockstepReaderProfile)
                       : std::make_unique<dds::Reader<msg::RsdCommand>>(*im.participant);
  im.health_writer = std::make_unique<dds::Writer<msg::Health>>(*im.participant);
  im.ctl_reader = std::make_unique<dds::Reader<msg::SimControl>>(*im.participant);
  im.ship_reader = std::make_unique<dds::Reader<msg::ShipMotion>>(*im.participant);

  const std::vector<std::uint32_t> ids = {options.vehicle_id};
  im.vs_pub = std::make_unique<dds::PublishThread<msg::VehicleState>>(*im.vs_writer, ids, dds::ThreadOptions{"core-pub-vs", 0});
  im.rs_pub = std::make_unique<dds::PublishThread<msg::RsdState>>(*im.rs_writer, ids, dds::ThreadOptions{"core-pub-rs", 0});
  im.health_pub = std::make_unique<dds::PublishThread<msg::Health>>(*im.health_writer, std::vector<std::uint32_t>{},
                                                                    dds::ThreadOptions{"core-pub-h", 0});
  im.tf_in = std::make_unique<dds::ReaderThread<msg::TireForces>>(*im.tf_reader, ids, dds::ThreadOptions{"core-in-tf", 0});
  im.cmd_in = std::make_unique<dds::ReaderThread<msg::RsdCommand>>(*im.cmd_reader, ids, dds::ThreadOptions{"core-in-cmd", 0});
  im.ctl_in = std::make_unique<dds::CallbackReaderThread<msg::SimControl>>(
      *im.ctl_reader,
      [&im, vid = options.vehicle_id](const msg::SimControl& c, const eprosima::fastdds::dds::SampleInfo&) {
        if (c.vehicle_id() == vid) im.ctl_queue.push(c);
      },
      dds::ThreadOptions{"core-in-ctl", 0});
  im.ship_in = std::make_unique<dds::ReaderThread<msg::ShipMotion>>(*im.ship_reader, std::vector<std::uint32_t>{0},
                                                                    dds::ThreadOptions{"core-in-ship", 0});
  im.health.process("sim_core");
}

CoreNode::~CoreNode() {
  Impl& im = *impl_;
  // Readers' threads first, then the publishers (they flush), then the endpoints.
  im.tf_in.reset();
  im.cmd_in.reset();
  im.ctl_in.reset();
  im.ship_in.reset();
  im.vs_pub.reset();
  im.rs_pub.reset();
  im.health_pub.reset();
}

CoreRunSummary CoreNode::run(const std::atomic<bool>& stop) {
  Impl& im = *impl_;
  const CoreNodeOptions& o = im.o;
  CoreRunSummary sum;
  const bool lockstep = o.mode == TimingMode::kLockstep;
  const bool external = o.session.external_rsd_command;
  const std::uint32_t vid = o.vehicle_id;
  const auto wall0 = Clock::now();

  // Discovery: the tire side (and the controller) before the first frame.
  {
    const auto timeout = std::chrono::milliseconds(static_cast<long>(o.discovery_timeout_s * 1000.0));
    // A VehicleState reader alone may be a controller or a recorder: the tire side is there
    // when its TireForces writer is matched too.
    const auto tires_until = Clock::now() + timeout;
    // --extra-readers: a recorder started before the core is one more reader of every topic the
    // core writes; waiting for it means its recording starts at step 0.
    const int extra = std::max(0, o.extra_readers);
    bool tires = im.vs_writer->wait_for_readers(1 + extra, timeout);
    while (tires && im.tf_in->status().matched_writers < 1) {
      if (Clock::now() >= tires_until) {
        tires = false;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!tires) {
      if (lockstep) {
        sum.ok = false;
        sum.diagnostic = "no tire_service subscribed to VehicleState within " + std::to_string(o.discovery_timeout_s) +
                         " s (lockstep needs one)";
        return sum;
      }
      spdlog::warn("sim_core: no tire_service yet; starting with the in-process tire model");
    }
    if (extra > 0) {
      const bool rs = im.rs_writer->wait_for_readers((external ? 1 : 0) + extra, timeout);
      const bool h = im.health_writer->wait_for_readers(extra, timeout);
      if (!rs || !h) spdlog::warn("sim_core: not every expected reader (--extra-readers {}) found; starting anyway", extra);
    }
    // The writer sees a match before the reader has taken this writer in; until it has, the
    // reader drops what arrives. Only the reader's side can say when it is ready: the gate file.
    if (!o.start_gate.empty() && !wait_for_file(o.start_gate, timeout)) {
      if (lockstep) {
        sum.ok = false;
        sum.diagnostic = "--start-gate " + o.start_gate + " did not appear within " +
                         std::to_string(o.discovery_timeout_s) + " s";
        return sum;
      }
      spdlog::warn("sim_core: --start-gate {} did not appear; starting anyway", o.start_gate);
    }
    if (external) {
      const auto until = Clock::now() + timeout;
      while (im.cmd_in->status().matched_writers < 1 && Clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (im.cmd_in->status().matched_writers < 1) {
        if (lockstep) {
          sum.ok = false;
          sum.diagnostic = "no RSD controller publishing RsdCommand within " + std::to_string(o.discovery_timeout_s) + " s";
          return sum;
        }
        spdlog::warn("sim_core: no RSD controller yet; the carriage is held until one commands it");
      }
    }
  }

  // SCHED_FIFO / mlockall are taken by the process's main() before any thread starts (the DDS
  // threads inherit the policy): see sim_core/node/src/main.cpp.
  realtime::MonotonicClock clock;
  realtime::FrameClock frames(clock, realtime::FrameClock::period_from_hz(o.session.run.frame_hz));
  realtime::FrameStatistics stats(frames.period_ns());
  // VehicleState offered -> its TireForces taken: the round trip through the publishing
  // thread, DDS, the tire service and the reading thread (answers on time only).
  realtime::LogHistogram round_trip;

  // Status line from another thread (the frame thread never formats text).
  std::atomic<bool> status_stop{false};
  std::thread status;
  if (o.progress) {
    status = std::thread([&] {
      auto next = Clock::now() + std::chrono::seconds(1);
      while (!status_stop.load()) {
        std::this_thread::sleep_until(std::min(next, Clock::now() + std::chrono::milliseconds(100)));
        if (Clock::now() < next) continue;
        next += std::chrono::seconds(1);
        const auto flags = im.progress.degraded_flags.load();
        spdlog::info("sim_core: t = {:.1f} s, step {}, tire misses {}, rejected {}{}{}", im.progress.sim_time_s.load(),
                     im.progress.step.load(), im.progress.tire_misses.load(), im.progress.rejected.load(),
                     flags ? fmt::format(", DEGRADED (flags {})", flags) : std::string(),
                     im.progress.paused.load() ? ", paused" : "");
        if (const char* why = im.progress.last_refusal.exchange(nullptr)) {
          spdlog::warn("sim_core: SimControl refused ({} so far): {}", im.progress.commands_refused.load(), why);
        }
      }
    });
  }

  bool paused = o.start_paused;
  bool have_cmd = false;
  std::int64_t last_cmd_ns = 0;
  RsdOverride cmd;
  cmd.active = external;
  cmd.hold = true;  // held until a controller commands
  std::uint32_t flags = 0;         // this frame's degradation
  std::uint32_t health_flags = 0;  // OR over the Health period (a miss between two Health samples shows)
  const std::uint64_t health_every =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(o.health_period_s * o.session.run.frame_hz)));
  const auto controller_timeout_ns = static_cast<std::int64_t>(o.controller_timeout_s * 1e9);
  const auto lockstep_timeout = std::chrono::nanoseconds(static_cast<std::int64_t>(o.lockstep_timeout_s * 1e9));
  std::uint64_t frame_count = 0;
  bool fail = false;

  frames.start();
  while (!stop.load(std::memory_order_relaxed)) {
    // --- a scenario loaded by LOAD_SCENARIO replaces the run at this frame boundary, paused
    //     at its step 0 unless a START followed the LOAD (conditions set by SimControl stay).
    if (std::unique_ptr<LoadedRun> next = im.loader->take()) {
      im.run.swap(next);
      im.loader->retire(std::move(next));
      im.conditions.model.castor_pinned = false;  // the new run's castor: the pin drops in again near centre
      im.run->session->set_conditions(im.conditions.model);
      im.tire_states = {};
      im.guard.reset_stamps();
      if (im.loader->busy()) {
        paused = true;  // more loads queued: a START waits for the last
      } else {
        paused = !im.start_after_load;
        im.start_after_load = false;
      }
    } else if (im.start_after_load && !im.loader->busy()) {
      paused = false;  // the load failed: the START applies to the run there is
      im.start_after_load = false;
    }
    FrameSession& session = *im.run->session;
    const std::uint64_t k = session.step();
    // --- SimControl: every command of this vehicle queued since the last frame, in order.
    while (im.ctl_queue.pop(im.ctl)) {
      if (translate::check_sim_control(im.guard, im.g_ctl, im.ctl).accepted()) im.sim_command(im.ctl, paused);
    }
    // --- the tail-wheel lock pin drops in when the castor is near centre (or is pulled out).
    if (update_tail_wheel_lock(session.state()[kCastor], im.conditions)) session.set_conditions(im.conditions.model);
    // --- ShipMotion (optional outside deck motion: newest accepted sample).
    if (const msg::ShipMotion* sm = im.ship_in->poll(0)) {
      if (translate::check_ship_motion(im.guard, im.g_ship, *sm).accepted()) {
        DeckOverride d;
        d.active = true;
        d.roll_rad = sm->roll_rad();
        d.pitch_rad = sm->pitch_rad();
        d.accel_z_mps2 = sm->heave_accel_mps2();
        session.set_deck_motion(d);
      }
    }
    // --- offer the step's state.
    const ModelOutputs before = session.outputs();  // tire-independent fields (probe, claw) are exact at x_k
    fill_vehicle_state(session, before, im.tire_states, vid, flags != 0, im.vs);
    fill_rsd_state(session, before, vid, im.rs);
    apply_sensor_faults(im.conditions.sensors, im.vs, im.rs);
    const std::int64_t offered_ns = frames.now();
    im.vs_pub->offer(im.vs);
    im.rs_pub->offer(im.rs);

    // --- the tire answer for step k.
    bool got = false;
    const std::int64_t tire_deadline = frames.deadline_in_frame(o.tire_deadline_fraction);
    const auto lock_until = Clock::now() + lockstep_timeout;
    // INJECT_FAULT tire_service_failure: no answer is taken (the in-process model answers,
    // also in lockstep).
    const bool tires_failed = im.conditions.tire_service_failed;
    while (!tires_failed) {
      if (const msg::TireForces* tf = im.tf_in->poll(vid)) {
        // Every sample is checked (and a bad one counted) before its stamp is looked at.
        if (!translate::check_tire_forces(im.guard, im.g_tire, *tf, k).accepted()) {
          // rejected: never used
        } else if (tf->stamp().step() == k) {
          for (std::size_t w = 0; w < im.answers.size(); ++w) im.answers[w] = translate::from_msg(tf->wheels()[w]);
          got = true;
          round_trip.add(frames.now() - offered_ns);
          break;
        } else if (tf->stamp().step() < k) {
          ++sum.late_tire_answers;  // an answer to an earlier step, after its deadline
        }
      }
      if (lockstep) {
        if (Clock::now() >= lock_until) break;
        im.tf_in->wait_for_sample(std::chrono::milliseconds(100));
      } else {
        const std::int64_t left = tire_deadline - frames.now();
        if (left <= 0) break;
        im.tf_in->wait_for_sample(std::chrono::nanoseconds(left));
      }
    }
    if (!got) {
      if (lockstep && !tires_failed) {
        sum.ok = false;
        sum.diagnostic = "lockstep: no valid tire answer for step " + std::to_string(k) + " within " +
                         std::to_string(o.lockstep_timeout_s) + " s";
        fail = true;
        break;
      }
      ++sum.tire_misses;
      if (o.fallback_model) {
        im.run->fallback->set_states(im.tire_states);
        im.run->fallback->step(session.request(), session.dt_s(), im.answers);
        flags |= msg::DEGRADED_TIRE_LATE | msg::DEGRADED_FALLBACK_MODEL;
      } else {
        flags |= msg::DEGRADED_TIRE_LATE;  // the last answer is held
      }
      if (im.tf_in->status().matched_writers < 1 || im.conditions.tire_service_failed) {
        flags |= msg::DEGRADED_TIRE_SERVICE_LOST;
      }
    } else {
      ++sum.tire_answers_on_time;
      flags &= ~(msg::DEGRADED_TIRE_LATE | msg::DEGRADED_FALLBACK_MODEL | msg::DEGRADED_TIRE_SERVICE_LOST);
    }
    if (!lockstep) stats.record_tire_answer(!got);
    session.set_tire_answers(im.answers);
    // The tire state moves on with the vehicle: a paused run keeps it as it is.
    if (!paused) {
      for (std::size_t w = 0; w < im.answers.size(); ++w) im.tire_states[w] = im.answers[w].state;
    }

    // --- the outside RSD command.
    if (external) {
      bool fresh = false;
      const auto lock_cmd_until = Clock::now() + lockstep_timeout;
      for (;;) {
        if (const msg::RsdCommand* c = im.cmd_in->poll(vid)) {
          if (translate::check_rsd_command(im.guard, im.g_cmd, *c, k).accepted() && (!lockstep || c->stamp().step() == k)) {
            cmd = rsd_override_from(*c);
            have_cmd = true;
            fresh = true;
            last_cmd_ns = frames.now();
          }
        }
        if (!lockstep || fresh) break;
        if (Clock::now() >= lock_cmd_until) break;
        im.cmd_in->wait_for_sample(std::chrono::milliseconds(100));
      }
      if (lockstep && !fresh) {
        sum.ok = false;
        sum.diagnostic = "lockstep: no RsdCommand for step " + std::to_string(k) + " within " +
                         std::to_string(o.lockstep_timeout_s) + " s";
        fail = true;
        break;
      }
      const bool lost = !lockstep && (!have_cmd || frames.now() - last_cmd_ns > controller_timeout_ns);
      if (lost) {
        // Safe stop: the carriage is held by its loop until a controller commands again.
        RsdOverride hold = cmd;
        hold.active = true;
        hold.hold = true;
        session.set_rsd_command(hold);
        if (have_cmd) flags |= msg::DEGRADED_CONTROLLER_LOST;
        ++sum.safe_stops;
      } else {
        session.set_rsd_command(cmd);
        flags &= ~msg::DEGRADED_CONTROLLER_LOST;
      }
    }
    const std::uint64_t rejected = im.guard.rejected_total();
    if (rejected > sum.rejected_samples) flags |= msg::DEGRADED_REJECTED_INPUT;
    sum.rejected_samples = rejected;
    health_flags |= flags;

    // --- outputs, then the step.
    LoadedRun& run = *im.run;
    if (!paused && k % static_cast<std::uint64_t>(run.out_every) == 0 &&
        (run.table.rows() == 0 || run.table.column(0).back() < session.t_s())) {
      session.output_row(run.row);
      run.table.append_row(run.row);
    }
    if (session.finished()) break;
    if (!paused) {
      if (!session.advance()) {
        sum.ok = false;
        sum.diagnostic = session.diagnostic();
        fail = true;
        break;
      }
    }
    ++frame_count;
    im.progress.step.store(session.step(), std::memory_order_relaxed);
    im.progress.sim_time_s.store(session.t_s(), std::memory_order_relaxed);
    im.progress.tire_misses.store(sum.tire_misses, std::memory_order_relaxed);
    im.progress.rejected.store(sum.rejected_samples, std::memory_order_relaxed);
    im.progress.degraded_flags.store(flags, std::memory_order_relaxed);
    im.progress.paused.store(paused, std::memory_order_relaxed);

    // --- Health, then sleep to the next absolute frame start.
    if (frame_count % health_every == 0) {
      const realtime::FrameSummary fs = stats.summary();
      im.health.stamp().step(session.step());
      im.health.stamp().sim_time_s(session.t_s());
      im.health.frame_period_s(session.dt_s());
      im.health.last_frame_time_s(static_cast<double>(fs.last_work_ns) * 1e-9);
      im.health.max_frame_time_s(static_cast<double>(fs.work_max_ns) * 1e-9);
      im.health.frames(frame_count);
      im.health.lateness_p50_s(static_cast<double>(fs.lateness_p50_ns) * 1e-9);
      im.health.lateness_p99_s(static_cast<double>(fs.lateness_p99_ns) * 1e-9);
      im.health.lateness_max_s(static_cast<double>(fs.lateness_max_ns) * 1e-9);
      im.health.deadline_misses(fs.deadline_misses);
      im.health.late_tire_answers(sum.late_tire_answers);
      im.health.tire_misses(sum.tire_misses);
      im.health.rejected_samples(sum.rejected_samples);
      im.health.degraded_flags(health_flags);
      im.health.degraded(health_flags != 0);
      im.health_pub->offer(im.health);
      health_flags = 0;
    }
    if (!lockstep) stats.record(frames.wait_next());
  }
  status_stop.store(true);
  if (status.joinable()) status.join();

  const FrameSession& session = *im.run->session;
  sum.frames = frame_count;
  sum.sim_time_s = session.t_s();
  sum.wall_time_s = seconds_since(wall0);
  const realtime::FrameSummary fs = stats.summary();
  sum.deadline_misses = fs.deadline_misses;
  std::ostringstream os;
  if (!lockstep) {
    os << stats.format() << "\n";
    os << "tire answers: " << sum.tire_answers_on_time << " on time, " << sum.tire_misses
       << " answered by the in-process model, " << sum.late_tire_answers << " late\n";
    os << "tire round trip (VehicleState offered -> TireForces taken): p50 "
       << static_cast<double>(round_trip.percentile(0.5)) * 1e-3 << " us, p99 "
       << static_cast<double>(round_trip.percentile(0.99)) * 1e-3 << " us, max "
       << static_cast<double>(round_trip.max()) * 1e-3 << " us\n";
    if (external) os << "safe-stop frames (controller lost): " << sum.safe_stops << "\n";
  } else {
    os << "lockstep: " << frame_count << " frames, " << sum.tire_answers_on_time << " tire answers\n";
  }
  const std::string rej = im.guard.report();
  if (!rej.empty()) os << rej << "\n";
  const std::uint64_t refused = im.progress.commands_refused.load() + im.loader->failures();
  if (refused > 0) os << "SimControl commands refused: " << refused << "\n";
  if (im.ctl_queue.dropped() > 0) os << "SimControl commands dropped (queue full): " << im.ctl_queue.dropped() << "\n";
  sum.statistics = os.str();

  OutputTable& table = im.run->table;
  if (!o.out_csv.empty() && table.rows() > 0) {
    RunInfo info = session.run_info();
    info.wall_time_s = sum.wall_time_s;
    info.notes += std::string(info.notes.empty() ? "" : "; ") + "distributed run (" + (lockstep ? "lockstep" : "real-time") +
                  "), " + std::to_string(sum.tire_misses) + " tire misses";
    session.prepared().effects->transform_outputs(table);
    write_run(o.out_csv, table, info);
  }
  (void)fail;
  return sum;
}

}  // namespace deckhand::sim_core::node
