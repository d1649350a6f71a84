// RunScorer: scores a training run as an instructor would, from every VehicleState/RsdState
// sample (1 kHz, not the display rate, so no peak is missed).
//   time to straighten  from the run's start to the first time |heading| stays within
//                       heading_tolerance_deg for settle_s (heading 0 = aligned with the deck
//                       centreline, docs/conventions.md); absent if never
//   peak probe force    largest |claw force on the helicopter| (deck plane), N, and when
//   limits exceeded     per limit (probe force, |castor rate|, carriage speed |v|): how many
//                       times it was crossed upwards, for how long in total, and the worst value
// Marks (instructor events) are kept with their sim time. Sim time in seconds. Pure.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace deckhand::station {

struct ScoringParams {
  std::string source;                   // file it came from
  double heading_tolerance_deg = 1.0;
  double settle_s = 1.0;
  double probe_force_limit_N = 30000.0;
  double castor_rate_limit_degps = 60.0;
  double carriage_speed_limit_mps = 0.35;
};

// Reads a scoring file (data/station/scoring.yaml); config::ConfigError naming file, line, key.
ScoringParams load_scoring_params(const std::string& path);

struct ScoreSample {
  double t_s = 0.0;
  double heading_rad = 0.0;
  double castor_rate_radps = 0.0;
  double probe_force_N = 0.0;        // magnitude, deck plane
  double carriage_speed_mps = 0.0;   // magnitude, deck plane
};

struct LimitRecord {
  std::string name;
  std::string unit;
  double limit = 0.0;
  int exceedances = 0;       // upward crossings
  double time_over_s = 0.0;
  double worst = 0.0;        // largest value seen (over the limit or not)
};

struct RunScore {
  std::string scenario;
  double start_s = 0.0;
  double end_s = 0.0;
  std::optional<double> time_to_straighten_s;
  double peak_probe_force_N = 0.0;
  double peak_probe_force_at_s = 0.0;
  std::vector<LimitRecord> limits;   // probe_force, castor_rate, carriage_speed
  struct MarkRecord {
    double t_s;
    std::string label;
  };
  std::vector<MarkRecord> marks;
  bool straight_at_end = false;
};

nlohmann::json to_json(const RunScore& s);

class RunScorer {
 public:
  explicit RunScorer(ScoringParams p);
  // Starts a run at sim time t_s (clears everything).
  void begin(double t_s, const std::string& scenario);
  void observe(const ScoreSample& s);
  void mark(double t_s, const std::string& label);
  const RunScore& score() const { return score_; }
  const ScoringParams& params() const { return p_; }
  bool started() const { return started_; }

 private:
  ScoringParams p_;
  RunScore score_;
  bool started_ = false;
  bool have_prev_ = false;
  double prev_t_ = 0.0;
  std::optional<double> within_since_;   // |heading| inside the tolerance since
  bool over_[3] = {false, false, false};
};

}  // namespace deckhand::station
