#include "deckhand/workbench/study.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace deckhand::workbench {

namespace {
constexpr const char* kDeckMuCandidate = "parameter deck_mu";

// "sensor_bias(probe_fy_N)" -> ("sensor_bias", "probe_fy_N"); "turn_slip" -> ("turn_slip", "").
std::pair<std::string, std::string> split_candidate(const std::string& name) {
  const auto open = name.find('(');
  if (open == std::string::npos || name.back() != ')') return {name, ""};
  return {name.substr(0, open), name.substr(open + 1, name.size() - open - 2)};
}
}  // namespace

ModelSetup setup_with(const ModelSetup& base, const std::string& candidate, const std::vector<ParameterSpec>& spec,
                      const std::vector<double>& p) {
  ModelSetup s = base;
  if (candidate == kDeckMuCandidate) {
    s.deck_mu = p.at(0);
    return s;
  }
  const auto [effect, channel] = split_candidate(candidate);
  s.effects += (s.effects.empty() ? "+" : ",+") + effect;
  for (std::size_t j = 0; j < spec.size(); ++j) s.effect_parameters.emplace_back(effect, spec[j].name, p.at(j));
  if (!channel.empty()) s.effect_channels.emplace_back(effect, channel);
  return s;
}

StudyProblem build_study(const ModelRunner& runner, const std::vector<Measurement>& measurements,
                         const ModelSetup& base, const ParameterCandidateOptions& params,
                         const CompareOptions& compare_options) {
  if (measurements.empty()) throw std::invalid_argument("build_study: no measurement");
  StudyProblem study;
  std::vector<Phase> phases;
  std::vector<double> r0;
  bool noise_known = true;
  std::vector<std::size_t> segment_starts;
  std::map<std::string, std::vector<std::size_t>> entries_of;  // column -> stacked entry indices
  for (const auto& m : measurements) {
    const ModelRun run = runner.run(m, base);
    study.baselines.push_back(compare(m, run, compare_options));
    study.layouts.push_back(residual_layout(m, study.baselines.back()));
    Eigen::VectorXd r;
    if (!weighted_residual(study.layouts.back(), m, run, r)) {
      throw std::runtime_error("build_study: baseline run does not cover " + m.csv_path);
    }
    const std::size_t offset = r0.size();
    const auto& entries = study.layouts.back().entries;
    for (std::size_t e = 0; e < entries.size(); ++e) {
      if (e == 0 || entries[e].channel != entries[e - 1].channel) segment_starts.push_back(offset + e);
      entries_of[study.layouts.back().columns[entries[e].channel]].push_back(offset + e);
    }
    r0.insert(r0.end(), r.data(), r.data() + r.size());
    const auto ph = layout_phases(study.layouts.back(), study.baselines.back());
    phases.insert(phases.end(), ph.begin(), ph.end());
    noise_known = noise_known && study.layouts.back().noise_known;
  }
  study.r0 = Eigen::Map<Eigen::VectorXd>(r0.data(), static_cast<Eigen::Index>(r0.size()));
  study.problem.baseline_residual = study.r0;
  study.problem.phases = phases;
  study.problem.noise_known = noise_known;
  study.problem.segment_starts = segment_starts;
  // Residual function shared by all candidates: run every measurement, stack.
  const auto layouts = study.layouts;
  const auto make_fn = [&runner, &measurements, layouts, base](std::string name, std::vector<ParameterSpec> spec) {
    return [&runner, &measurements, layouts, base, name, spec](const std::vector<double>& p, Eigen::VectorXd& r) {
      const ModelSetup s = setup_with(base, name, spec, p);
      std::vector<double> all;
      for (std::size_t i = 0; i < measurements.size(); ++i) {
        Eigen::VectorXd ri;
        try {
          if (!weighted_residual(layouts[i], measurements[i], runner.run(measurements[i], s), ri)) return false;
        } catch (const std::exception&) {
          return false;  // a failed simulation is a failed evaluation, the fit backs off
        }
        all.insert(all.end(), ri.data(), ri.data() + ri.size());
      }
      r = Eigen::Map<Eigen::VectorXd>(all.data(), static_cast<Eigen::Index>(all.size()));
      return true;
    };
  };
  const std::vector<std::string> on = runner.active_effects(base);
  for (const auto& e : runner.catalogue()) {
    if (std::find(on.begin(), on.end(), e.name) != on.end() || e.parameters.empty()) continue;
    if (e.acts_on_channel) {
      // A measurement effect acts on its channel alone: it must show its signature there.
      for (const auto& col : study.layouts.front().columns) {
        const std::string n = e.name + "(" + col + ")";
        study.problem.candidates.push_back({n, e.description, e.parameters, make_fn(n, e.parameters), entries_of[col]});
      }
    } else {
      study.problem.candidates.push_back({e.name, e.description, e.parameters, make_fn(e.name, e.parameters)});
    }
  }
  if (params.deck_mu) {
    const double mu0 = measurements.front().sidecar.deck_mu.value_or(0.9);
    std::vector<ParameterSpec> spec = {{"deck_mu", "", params.deck_mu_lower, params.deck_mu_upper,
                                        std::clamp(mu0, params.deck_mu_lower, params.deck_mu_upper)}};
    study.problem.candidates.push_back({kDeckMuCandidate, "the deck friction coefficient is off", spec,
                                        make_fn(kDeckMuCandidate, spec)});
  }
  return study;
}

}  // namespace deckhand::workbench
