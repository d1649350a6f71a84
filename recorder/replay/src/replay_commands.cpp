#include "deckhand/replay/replay_commands.hpp"

#include <cmath>

#include "deckhand/record/sim_control_listener.hpp"

namespace deckhand::replay {
namespace {

constexpr double kRateMax = 1000.0;
constexpr double kStepMax = 10000.0;

ReplayCommand refused(std::string why) {
  ReplayCommand c;
  c.refusal = std::move(why);
  return c;
}

ReplayCommand command(ReplayCommand::Kind kind, double value = 0.0) {
  ReplayCommand c;
  c.kind = kind;
  c.value = value;
  return c;
}

}  // namespace

ReplayCommand replay_command(const msg::SimControl& c) {
  using Kind = ReplayCommand::Kind;
  switch (c.command()) {
    case msg::SimCommand::START: return command(Kind::kPlay);
    case msg::SimCommand::PAUSE: return command(Kind::kPause);
    case msg::SimCommand::RESET: return command(Kind::kRestart);
    case msg::SimCommand::SET_PARAMETER: break;
    default: return refused("SimControl: a live core's command, not a replay's");
  }
  const std::string name(c.argument().c_str(), c.argument().size());
  const double v = c.value();
  if (!std::isfinite(v)) return refused("SET_PARAMETER " + name + ": value is not finite");
  if (name == kReplayRateParameter) {
    if (!(v > 0.0) || v > kRateMax) return refused("SET_PARAMETER replay_rate: value outside (0, 1000]");
    return command(Kind::kRate, v);
  }
  if (name == kReplaySeekParameter) {
    if (v < 0.0) return refused("SET_PARAMETER replay_seek_s: value below 0");
    return command(Kind::kSeek, v);
  }
  if (name == kReplayStepParameter) {
    const double n = v == 0.0 ? 1.0 : v;
    if (n < 1.0 || n > kStepMax || n != std::floor(n)) {
      return refused("SET_PARAMETER replay_step: value not a whole number in [1, 10000]");
    }
    return command(Kind::kStep, n);
  }
  return refused("SET_PARAMETER: not a replay parameter (replay_rate, replay_seek_s, replay_step)");
}

void apply(const ReplayCommand& c, Replayer& r) {
  using Kind = ReplayCommand::Kind;
  switch (c.kind) {
    case Kind::kPlay: r.resume(); break;
    case Kind::kPause: r.pause(); break;
    case Kind::kRestart: r.seek(0.0); break;
    case Kind::kRate: r.set_rate(c.value); break;
    case Kind::kSeek: r.seek(c.value); break;
    case Kind::kStep:
      for (int i = 0; i < static_cast<int>(c.value); ++i) r.step();
      break;
    case Kind::kRefused: break;
  }
}

SimControlSteering::SimControlSteering(Replayer& replayer, const dds::ParticipantOptions& participant) {
  listener_ = std::make_unique<record::SimControlListener>(participant, [this, &replayer](const msg::SimControl& c) {
    const ReplayCommand rc = replay_command(c);
    if (rc.kind == ReplayCommand::Kind::kRefused) {
      refused_.fetch_add(1);
      return;
    }
    apply(rc, replayer);
    applied_.fetch_add(1);
  });
}

SimControlSteering::~SimControlSteering() { listener_.reset(); }

std::int32_t SimControlSteering::matched_writers() const { return listener_->matched_writers(); }

}  // namespace deckhand::replay
