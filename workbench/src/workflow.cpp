#include "deckhand/workbench/workflow.hpp"

#include <algorithm>
#include <stdexcept>

namespace deckhand::workbench {

std::string candidate_name(const std::string& name) {
  return name == "deck_mu" ? std::string("parameter deck_mu") : name;
}

void restrict_candidates(DiagnoseProblem& problem, const std::vector<std::string>& names) {
  if (names.empty()) return;
  std::vector<Candidate> keep;
  for (auto& c : problem.candidates) {
    const std::string effect = c.name.substr(0, c.name.find('('));
    for (const auto& n : names) {
      const std::string want = candidate_name(n);
      if (want == c.name || want == effect) {
        keep.push_back(std::move(c));
        break;
      }
    }
  }
  problem.candidates = std::move(keep);
}

DiagnoseOptions add_fit_options(const AddOptions& options) {
  DiagnoseOptions fit = options.fit;
  fit.max_iterations = options.iteration_factor * options.fit.max_iterations;
  fit.cost_only_line_search = true;
  fit.speculative_first_column = options.speculative_first_column;
  return fit;
}

DiagnoseOptions add_refine_options(const AddOptions& options) {
  DiagnoseOptions fit = add_fit_options(options);
  fit.step_fraction = options.polish_step_fraction;
  fit.polish_1d = true;
  return fit;
}

AddedEffect add_effect(const ModelRunner& runner, const std::vector<Measurement>& measurements, const ModelSetup& base,
                       const std::string& candidate, const AddOptions& options) {
  const auto say = [&](const std::string& msg) {
    if (options.progress) options.progress(msg);
  };
  const DiagnoseOptions fit = add_fit_options(options);
  say("adding " + candidate + ": fitting its parameters to the measurement (" + std::to_string(fit.max_iterations) +
      " iterations)");
  const AddedEffect a = fit_and_add(runner, measurements, base, candidate, fit);
  std::string values;
  for (std::size_t j = 0; j < a.parameters.size(); ++j) {
    values += (j ? ", " : "") + a.parameters[j].name + " = " + std::to_string(a.fitted[j]);
  }
  const DiagnoseOptions refine = add_refine_options(options);
  say("  " + a.candidate + " (" + values + ") after the first fit; refining from there with a finer step (" +
      std::to_string(refine.max_iterations) + " iterations)");
  AddedEffect out = refine_added(runner, measurements, base, {a}, refine).front();
  out.critical_cpu_s += a.critical_cpu_s;
  return out;
}

namespace {

AddedEffect fit_one(const ModelRunner& runner, const std::vector<Measurement>& measurements, const ModelSetup& base,
                    const std::string& candidate, const std::vector<double>* start, const DiagnoseOptions& options,
                    const ParameterCandidateOptions& params);

}  // namespace

ModelSetup setup_with_all(const ModelSetup& base, const std::vector<AddedEffect>& added) {
  ModelSetup s = base;
  for (const auto& a : added) s = setup_with(s, a.candidate, a.parameters, a.fitted);
  return s;
}

std::vector<AddedEffect> refine_added(const ModelRunner& runner, const std::vector<Measurement>& measurements,
                                      const ModelSetup& base, std::vector<AddedEffect> added,
                                      const DiagnoseOptions& options, const ParameterCandidateOptions& params) {
  for (std::size_t i = 0; i < added.size(); ++i) {
    std::vector<AddedEffect> others;
    for (std::size_t j = 0; j < added.size(); ++j) {
      if (j != i) others.push_back(added[j]);
    }
    const ModelSetup b = setup_with_all(base, others);
    added[i] = fit_one(runner, measurements, b, added[i].candidate, &added[i].fitted, options, params);
  }
  const ModelSetup all = setup_with_all(base, added);
  for (auto& a : added) a.setup = all;
  return added;
}

AddedEffect fit_and_add(const ModelRunner& runner, const std::vector<Measurement>& measurements,
                        const ModelSetup& base, const std::string& candidate, const DiagnoseOptions& options,
                        const ParameterCandidateOptions& params) {
  return fit_one(runner, measurements, base, candidate, nullptr, options, params);
}

namespace {

AddedEffect fit_one(const ModelRunner& runner, const std::vector<Measurement>& measurements, const ModelSetup& base,
                    const std::string& candidate, const std::vector<double>* start, const DiagnoseOptions& options,
                    const ParameterCandidateOptions& params) {
  const std::string want = candidate_name(candidate);
  StudyProblem study = build_study(runner, measurements, base, params);
  const auto it = std::find_if(study.problem.candidates.begin(), study.problem.candidates.end(),
                               [&](const Candidate& c) { return c.name == want; });
  if (it == study.problem.candidates.end()) {
    std::string known;
    for (const auto& c : study.problem.candidates) known += (known.empty() ? "" : ", ") + c.name;
    throw std::invalid_argument("cannot add '" + candidate + "': not a candidate for this model (on already, or " +
                                "a measurement effect needs its channel, e.g. sensor_bias(probe_fy_N)); candidates: " +
                                known);
  }
  DiagnoseProblem one = study.problem;
  one.candidates = {*it};
  if (start != nullptr) {
    auto& spec = one.candidates.front().parameters;
    for (std::size_t j = 0; j < spec.size() && j < start->size(); ++j) {
      spec[j].start = std::clamp((*start)[j], spec[j].lower, spec[j].upper);
    }
  }
  const DiagnoseResult d = diagnose(one, options);
  const CandidateResult& c = d.candidates.at(0);
  AddedEffect a;
  a.candidate = want;
  a.parameters = c.parameters;
  a.fitted = c.fitted;
  a.error_reduction = c.error_reduction;
  a.critical_cpu_s = c.critical_cpu_s;
  a.setup = setup_with(base, want, c.parameters, c.fitted);
  return a;
}

}  // namespace

}  // namespace deckhand::workbench
