#include "deckhand/sim_core/batch/frame_session.hpp"

#include <cmath>
#include <stdexcept>

namespace deckhand::sim_core {
namespace {

Scenario with_drive(Scenario sc, bool external_rsd_command) {
  if (external_rsd_command) {
    // The carriage starts where the scenario's claw starts and takes the outside commands; the
    // claw path stays in the scenario as the controller's reference (rsd_controller reads it).
    sc.inputs.drive = DriveMode::kCommand;
    sc.inputs.cmd_vx_mps = TimeSeries();
    sc.inputs.cmd_vy_mps = TimeSeries();
  }
  return sc;
}

}  // namespace

FrameSession::FrameSession(const Scenario& scenario, const FrameSessionOptions& options)
    : scenario_(with_drive(scenario, options.external_rsd_command)), options_(options) {
  owned_prepared_ = std::make_unique<PreparedRun>(prepare_run(scenario_, options_.run));
  prepared_ = owned_prepared_.get();
  owned_tires_ = build_tire_models(*prepared_);
  init(owned_tires_.set);
}

FrameSession::FrameSession(const Scenario& scenario, const FrameSessionOptions& options, const PreparedRun& prepared,
                           const TireSet& tires)
    : scenario_(with_drive(scenario, options.external_rsd_command)), options_(options), prepared_(&prepared) {
  init(tires);
}

void FrameSession::init(const TireSet& tires) {
  const RunOptions& o = options_.run;
  if (!(o.frame_hz > 0.0) || !std::isfinite(o.frame_hz)) {
    throw std::invalid_argument("frame coupling: the frame rate must be positive, got " + std::to_string(o.frame_hz));
  }
  model_ = std::make_unique<HelicopterModel>(prepared_->vehicle, prepared_->config, tires, scenario_.inputs,
                                             scenario_.castor_locked, prepared_->effects.get());
  integrator_ = std::make_unique<FrameIntegrator>(*model_, o.integrator);
  dt_s_ = 1.0 / o.frame_hz;
  const double duration = o.duration_s.value_or(scenario_.duration_s);
  final_step_ = static_cast<std::uint64_t>(std::llround(std::floor(duration * o.frame_hz * (1.0 + 1e-12))));
  frame_.use_sensitivity = o.frame_sensitivity;
  reset();
}

void FrameSession::reset() {
  step_ = 0;
  x_ = model_->initial_state(scenario_.initial);
  frame_.tires = WheelAnswers{};
  frame_.rsd = RsdOverride{};
  frame_.deck = DeckOverride{};
  frame_.linearised_at = model_->wheel_kinematics(t_s(), x_.data(), &frame_);
}

void FrameSession::output_row(std::vector<double>& row) const {
  fill_output_row(t_s(), x_.data(), outputs(), drive(), row);
}

bool FrameSession::advance() {
  const double t0 = t_s();
  const double t1 = static_cast<double>(step_ + 1) * dt_s_;
  if (!integrator_->step(t0, t1, frame_, x_.data())) return false;
  ++step_;
  frame_.linearised_at = model_->wheel_kinematics(t_s(), x_.data(), &frame_);
  return true;
}

void FrameSession::set_deck_motion(const DeckOverride& deck) {
  frame_.deck = deck;
  frame_.linearised_at = model_->wheel_kinematics(t_s(), x_.data(), &frame_);
}

void FrameSession::set_conditions(const ConditionOverride& conditions) {
  // The tail-wheel lock pin stops the castor relative to the body when it engages.
  if (conditions.castor_pinned && !frame_.conditions.castor_pinned) x_[kCastorRate] = 0.0;
  frame_.conditions = conditions;
  frame_.linearised_at = model_->wheel_kinematics(t_s(), x_.data(), &frame_);
}

tire_model::VehicleTires FrameSession::make_tire_side(bool with_sensitivity) const {
  return tire_model::VehicleTires({model_->wheel_tire(kLeft), model_->wheel_tire(kRight), model_->wheel_tire(kTail)},
                                  model_->config().tire, with_sensitivity);  // = make_tire_side(prepared, tires)
}

RunInfo FrameSession::run_info() const {
  RunOptions o = options_.run;
  o.coupling = Coupling::kFrame;
  RunInfo info = make_run_info(scenario_, *prepared_, o);
  info.stats = integrator_->stats();
  return info;
}

}  // namespace deckhand::sim_core
