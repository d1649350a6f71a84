// FrameSession: the vehicle side of a frame-coupled run (docs/coupling.md), one step at a time.
// A scenario and run options are prepared exactly as for a batch run (prepare_run, the same
// tire models), then every frame k:
//   request()            the wheel kinematics at x_k (what VehicleState carries to the tire side)
//   set_tire_answers()   the tire side's answers for step k (from tire_service, or in process)
//   outputs()            the model outputs at step k with those answers held
//   advance()            x_k -> x_{k+1} by the frame integrator
// The batch-frame run (`deckhand run --coupling frame`), the sim_core process (lockstep and
// real-time) and the tests all drive this one class, so lockstep over DDS and batch-frame run
// the same arithmetic in the same order. No I/O, no DDS; request()/advance()/outputs() do not
// allocate after construction.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "deckhand/sim_core/batch/batch_run.hpp"
#include "deckhand/sim_core/integration/frame_integrator.hpp"
#include "deckhand/tire_model/vehicle_tires.hpp"

namespace deckhand::sim_core {

struct FrameSessionOptions {
  RunOptions run;                     // tire model, effects, integrator, frame_hz, duration
  // true: the RSD carriage takes velocity commands from outside (rsd_controller, a station);
  // the scenario's claw path becomes the controller's reference and the model runs in command
  // drive from the initial claw position. false: the scenario's drive as written.
  bool external_rsd_command = false;
};

class FrameSession {
 public:
  // Prepares the run and builds the tire models itself (tire models by name from the registry).
  FrameSession(const Scenario& scenario, const FrameSessionOptions& options);
  // With a prepared run and tire models given (not owned; they must outlive the session).
  FrameSession(const Scenario& scenario, const FrameSessionOptions& options, const PreparedRun& prepared,
               const TireSet& tires);
  FrameSession(const FrameSession&) = delete;
  FrameSession& operator=(const FrameSession&) = delete;

  std::uint64_t step() const { return step_; }
  double t_s() const { return static_cast<double>(step_) * dt_s_; }
  double dt_s() const { return dt_s_; }
  std::uint64_t final_step() const { return final_step_; }   // duration / dt
  bool finished() const { return step_ >= final_step_; }

  // Kinematics of the wheels at the current step (a function of the state alone).
  const WheelKinematics& request() const { return frame_.linearised_at; }
  // The answers for the current step; linearised at request().
  void set_tire_answers(const WheelAnswers& answers) { frame_.tires = answers; }
  const WheelAnswers& tire_answers() const { return frame_.tires; }
  void set_rsd_command(const RsdOverride& cmd) { frame_.rsd = cmd; }
  const RsdOverride& rsd_command() const { return frame_.rsd; }
  // Deck motion from outside (ShipMotion); takes effect from the current step's kinematics on.
  void set_deck_motion(const DeckOverride& deck);
  // Conditions from outside (deck friction, ship motion level, stuck carriage axis); take effect
  // from the current step's kinematics on. Kept by reset().
  void set_conditions(const ConditionOverride& conditions);
  const ConditionOverride& conditions() const { return frame_.conditions; }

  // Outputs at the current step with the current answers held.
  ModelOutputs outputs() const { return model_->outputs(t_s(), x_.data(), frame_); }
  // The output row of the current step (batch_run.hpp fill_output_row layout).
  void output_row(std::vector<double>& row) const;
  std::vector<std::string> channel_names() const { return output_channel_names(drive()); }

  // Integrates to the next step; false (state unchanged) with diagnostic() on failure.
  bool advance();
  // Back to step 0 and the scenario's initial state (tire answers and command cleared).
  void reset();

  // A tire side for this session's tires (the in-process answer for batch-frame runs and the
  // real-time core's fallback).
  tire_model::VehicleTires make_tire_side(bool with_sensitivity = true) const;

  const std::vector<double>& state() const { return x_; }
  const HelicopterModel& model() const { return *model_; }
  const PreparedRun& prepared() const { return *prepared_; }
  const Scenario& scenario() const { return scenario_; }
  DriveMode drive() const { return scenario_.inputs.drive; }
  const std::string& diagnostic() const { return integrator_->diagnostic(); }
  const IntegratorStats& stats() const { return integrator_->stats(); }
  // Run description for the sidecar (what produced the run), as for a batch run.
  RunInfo run_info() const;

 private:
  Scenario scenario_;
  FrameSessionOptions options_;
  void init(const TireSet& tires);
  std::unique_ptr<PreparedRun> owned_prepared_;
  const PreparedRun* prepared_ = nullptr;
  TireModels owned_tires_;
  std::unique_ptr<HelicopterModel> model_;
  std::unique_ptr<FrameIntegrator> integrator_;
  double dt_s_ = 1e-3;
  std::uint64_t step_ = 0;
  std::uint64_t final_step_ = 0;
  std::vector<double> x_;
  FrameInputs frame_;
};

}  // namespace deckhand::sim_core
