// The "add the effect, watch the error fall" step, independent of the simulator: fit one
// candidate (a catalogue effect, "sensor_bias(probe_fy_N)" for a measurement effect on a
// channel, or "deck_mu" / "parameter deck_mu") to the measurements on top of `base`, and
// return the setup with it added at its fitted parameters. The fit is diagnose's (noise-
// weighted bounded Levenberg-Marquardt) on a problem with that one candidate.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "deckhand/workbench/study.hpp"

namespace deckhand::workbench {

struct AddedEffect {
  std::string candidate;                  // as diagnose names it
  std::vector<ParameterSpec> parameters;  // with bounds
  std::vector<double> fitted;
  double error_reduction = 0.0;           // 1 - RSS/RSS0 over all files
  ModelSetup setup;                       // base + the candidate at `fitted`
  double critical_cpu_s = 0.0;            // CPU along the fit's critical path (CandidateResult)
};

// Throws std::invalid_argument naming the known candidates if `candidate` is not one of
// them (e.g. the effect is on already, or a measurement effect without its channel).
AddedEffect fit_and_add(const ModelRunner& runner, const std::vector<Measurement>& measurements,
                        const ModelSetup& base, const std::string& candidate, const DiagnoseOptions& options = {},
                        const ParameterCandidateOptions& params = {});

// Refits each of `added` (in order) on top of `base` plus all the others at their current
// values, starting from its current values: one sweep of coordinate descent. When two
// hidden effects are found one after the other, the first was fitted while the second
// was still missing and absorbed part of it; a sweep moves it back. Returns the updated
// additions (setup = base + all of them).
std::vector<AddedEffect> refine_added(const ModelRunner& runner, const std::vector<Measurement>& measurements,
                                      const ModelSetup& base, std::vector<AddedEffect> added,
                                      const DiagnoseOptions& options = {}, const ParameterCandidateOptions& params = {});

// What `deckhand compare --add` does with one candidate: a fit on top of `base` with
// iteration_factor x fit.max_iterations (one candidate: affordable to fit to convergence),
// then a refinement warm-started from there with as many iterations and the finer
// finite-difference step polish_step_fraction (a sliding deck makes the probe force feel mu
// at the 1e-3 level) and, for one parameter, the 1-D polish. With fit.threads > 1 the
// finite-difference columns run in parallel.
struct AddOptions {
  DiagnoseOptions fit;
  int iteration_factor = 3;
  double polish_step_fraction = 1e-4;
  // With fit.threads > 1, line-search trials also run the first finite-difference column at
  // their point on the second thread (DiagnoseOptions::speculative_first_column): the same fit,
  // one round fewer per Jacobian of an accepted point, more CPU.
  bool speculative_first_column = true;
  std::function<void(const std::string&)> progress;  // one line per stage (may be empty)
};
AddedEffect add_effect(const ModelRunner& runner, const std::vector<Measurement>& measurements, const ModelSetup& base,
                       const std::string& candidate, const AddOptions& options = {});

// The fit options of add_effect's two stages: the first fit (iteration_factor x
// fit.max_iterations iterations, the cost-only line search) and the refinement (the same
// with the step polish_step_fraction and the 1-D polish). A caller that already has a first
// fit (diagnose's screening) refines it with add_refine_options and refine_added, as
// `compare --add` would.
DiagnoseOptions add_fit_options(const AddOptions& options);
DiagnoseOptions add_refine_options(const AddOptions& options);

// base + every addition at its fitted values.
ModelSetup setup_with_all(const ModelSetup& base, const std::vector<AddedEffect>& added);

// Canonical candidate name: "deck_mu" -> "parameter deck_mu"; others unchanged.
std::string candidate_name(const std::string& name);

// Keeps the candidates whose name or effect name (before '(') is in `names` (empty = all).
void restrict_candidates(DiagnoseProblem& problem, const std::vector<std::string>& names);

}  // namespace deckhand::workbench
