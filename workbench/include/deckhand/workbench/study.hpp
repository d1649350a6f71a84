// A validation study on top of a model runner: the seam between the workbench and the
// simulator. sim_core's batch run implements ModelRunner (run the model on a measurement's
// inputs with effect switches and parameter values); the workbench then builds the
// diagnose candidates from the runner's effects catalogue and stacks several measurement
// files into one residual. Tests use formula runners.
#pragma once

#include <string>
#include <tuple>
#include <vector>

#include "deckhand/workbench/compare.hpp"
#include "deckhand/workbench/diagnose.hpp"

namespace deckhand::workbench {

// One catalogue effect as the workbench sees it (from sim_core/effects/effect.hpp).
struct EffectInfo {
  std::string name;
  std::string description;
  std::string signature;
  bool default_on = false;
  bool acts_on_channel = false;           // measurement effects: one candidate per output channel
  std::vector<ParameterSpec> parameters;  // bounds and defaults (start)
};

// How to run the model for one evaluation.
struct ModelSetup {
  std::string effects;                    // docs/physics.md section 6 switches, "+a,-b"
  std::vector<std::tuple<std::string, std::string, double>> effect_parameters;  // (effect, parameter, value)
  std::vector<std::pair<std::string, std::string>> effect_channels;             // (effect, channel)
  std::optional<double> deck_mu;          // overrides the sidecar's deck friction
};

class ModelRunner {
 public:
  virtual ~ModelRunner() = default;
  // Runs the model on `m`'s inputs and initial state. Must be thread-safe if diagnose
  // runs with threads > 1. Throws on failure.
  virtual ModelRun run(const Measurement& m, const ModelSetup& setup) const = 0;
  virtual std::vector<EffectInfo> catalogue() const = 0;
  // Names of the effects on for `setup` (default model plus switches).
  virtual std::vector<std::string> active_effects(const ModelSetup& setup) const = 0;
};

// Bounds of the deck-friction parameter candidate.
struct ParameterCandidateOptions {
  bool deck_mu = true;
  double deck_mu_lower = 0.2;             // wet painted steel is about 0.3, non-skid about 0.9
  double deck_mu_upper = 1.3;
};

struct StudyProblem {
  DiagnoseProblem problem;                  // r0, phases, candidates (functions call the runner)
  std::vector<ResidualLayout> layouts;      // per measurement
  std::vector<CompareResult> baselines;     // per measurement
  Eigen::VectorXd r0;
};

// Runs the baseline on each measurement, fixes the residual layouts and builds one
// candidate per effect that is off in `base` (per output channel for measurement
// effects) and per parameter candidate. The runner and the measurements must outlive
// the returned problem (the candidate functions refer to them).
StudyProblem build_study(const ModelRunner& runner, const std::vector<Measurement>& measurements,
                         const ModelSetup& base, const ParameterCandidateOptions& params = {},
                         const CompareOptions& compare_options = {});

// The setup of `base` with candidate `c` (as built by build_study) at parameters `p`.
ModelSetup setup_with(const ModelSetup& base, const std::string& candidate, const std::vector<ParameterSpec>& spec,
                      const std::vector<double>& p);

}  // namespace deckhand::workbench
