#include "deckhand/station/run_score.hpp"

#include <cmath>

#include "deckhand/config/yaml_reader.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::station {

namespace {
using numeric::kPi;
}

ScoringParams load_scoring_params(const std::string& path) {
  using config::Range;
  config::YamlMap top = config::YamlMap::load_file(path);
  ScoringParams p;
  p.source = path;
  top.string("name");
  p.heading_tolerance_deg = top.number("heading_tolerance_deg", Range{0.0, 45.0, true});
  p.settle_s = top.number("settle_s", Range::between(0.0, 60.0));
  p.probe_force_limit_N = top.number("probe_force_limit_N", Range{0.0, 1e6, true});
  p.castor_rate_limit_degps = top.number("castor_rate_limit_degps", Range{0.0, 1e4, true});
  p.carriage_speed_limit_mps = top.number("carriage_speed_limit_mps", Range{0.0, 10.0, true});
  top.finish();
  return p;
}

RunScorer::RunScorer(ScoringParams p) : p_(std::move(p)) { begin(0.0, ""); started_ = false; }

void RunScorer::begin(double t_s, const std::string& scenario) {
  score_ = RunScore{};
  score_.scenario = scenario;
  score_.start_s = t_s;
  score_.end_s = t_s;
  score_.limits = {{"probe_force", "N", p_.probe_force_limit_N, 0, 0.0, 0.0},
                   {"castor_rate", "deg/s", p_.castor_rate_limit_degps, 0, 0.0, 0.0},
                   {"carriage_speed", "m/s", p_.carriage_speed_limit_mps, 0, 0.0, 0.0}};
  within_since_.reset();
  have_prev_ = false;
  for (bool& o : over_) o = false;
  started_ = true;
}

void RunScorer::observe(const ScoreSample& s) {
  if (!started_ || s.t_s < score_.start_s) return;
  const double dt = have_prev_ ? std::max(0.0, s.t_s - prev_t_) : 0.0;
  prev_t_ = s.t_s;
  have_prev_ = true;
  score_.end_s = s.t_s;

  const bool within = std::fabs(s.heading_rad) * 180.0 / kPi <= p_.heading_tolerance_deg;
  if (within) {
    if (!within_since_) within_since_ = s.t_s;
    if (!score_.time_to_straighten_s && s.t_s - *within_since_ >= p_.settle_s) {
      score_.time_to_straighten_s = *within_since_ - score_.start_s;
    }
  } else {
    within_since_.reset();
  }
  score_.straight_at_end = within;

  if (s.probe_force_N > score_.peak_probe_force_N) {
    score_.peak_probe_force_N = s.probe_force_N;
    score_.peak_probe_force_at_s = s.t_s;
  }
  const double values[3] = {s.probe_force_N, std::fabs(s.castor_rate_radps) * 180.0 / kPi, s.carriage_speed_mps};
  for (std::size_t i = 0; i < 3; ++i) {
    LimitRecord& l = score_.limits[i];
    l.worst = std::max(l.worst, values[i]);
    const bool over = values[i] > l.limit;
    if (over && !over_[i]) ++l.exceedances;
    if (over && over_[i]) l.time_over_s += dt;
    over_[i] = over;
  }
}

void RunScorer::mark(double t_s, const std::string& label) { score_.marks.push_back({t_s, label}); }

nlohmann::json to_json(const RunScore& s) {
  nlohmann::json j;
  j["scenario"] = s.scenario;
  j["start_s"] = s.start_s;
  j["end_s"] = s.end_s;
  j["duration_s"] = s.end_s - s.start_s;
  j["time_to_straighten_s"] = s.time_to_straighten_s ? nlohmann::json(*s.time_to_straighten_s) : nlohmann::json();
  j["straight_at_end"] = s.straight_at_end;
  j["peak_probe_force_N"] = s.peak_probe_force_N;
  j["peak_probe_force_at_s"] = s.peak_probe_force_at_s;
  nlohmann::json lim = nlohmann::json::array();
  int total = 0;
  for (const auto& l : s.limits) {
    lim.push_back({{"name", l.name},
                   {"unit", l.unit},
                   {"limit", l.limit},
                   {"exceedances", l.exceedances},
                   {"time_over_s", l.time_over_s},
                   {"worst", l.worst}});
    total += l.exceedances;
  }
  j["limits"] = lim;
  j["limits_exceeded"] = total;
  nlohmann::json marks = nlohmann::json::array();
  for (const auto& m : s.marks) marks.push_back({{"t_s", m.t_s}, {"label", m.label}});
  j["marks"] = marks;
  return j;
}

}  // namespace deckhand::station
