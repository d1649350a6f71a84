#include "deckhand/tire_fit/rig_generator.hpp"
#include "deckhand/numeric/constants.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace deckhand::tire_fit {

namespace {

using numeric::kPi;
constexpr double kDegToRad = numeric::kRadPerDeg;
constexpr double kTwoPow53 = 9007199254740992.0;   // 2^53: doubles in [0, 1) from the top 53 bits
constexpr int kUnusedLowBits = 11;                  // 64 - 53
// Sweep end points are included when within this fraction of a step (round-off of from + i step).
constexpr double kSweepEndTolerance = 1e-9;

// -max .. +max as integer multiples of step (so 0 is exactly 0).
std::vector<double> symmetric_sweep(double max, double step) {
  std::vector<double> v;
  const int n = static_cast<int>(std::floor(max / step + kSweepEndTolerance));
  for (int i = -n; i <= n; ++i) v.push_back(i * step);
  return v;
}

}  // namespace

GaussianNoise::GaussianNoise(std::uint64_t seed) : engine_(seed) {}

double GaussianNoise::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1] (log needs > 0), u2 in [0, 1).
  const double u1 = (static_cast<double>(engine_() >> kUnusedLowBits) + 1.0) / kTwoPow53;
  const double u2 = static_cast<double>(engine_() >> kUnusedLowBits) / kTwoPow53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * kPi * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * kPi * u2);
}

RigSweepPlan airtrac_rig_plan(double mu) {
  RigSweepPlan plan;
  plan.loads_N = {1561.0, 2264.0, 2629.0};   // docs/reference_vehicle_datasheet.yaml test_tire.test_loads_N
  plan.camber_deg = {0.0, 2.0, 4.0};          // "several camber angles" (thesis); assumed values
  plan.mu = mu;
  return plan;
}

RigData generate_rig_data(const tire_model::SteadyStateModel& model, const RigSweepPlan& plan,
                          const RigNoise& noise, const std::string& label) {
  if (plan.loads_N.empty()) throw std::invalid_argument("rig plan: no test loads");
  for (double fz : plan.loads_N) {
    if (!(fz > 0.0)) throw std::invalid_argument("rig plan: test loads must be > 0 N");
  }
  if (plan.camber_deg.empty()) throw std::invalid_argument("rig plan: no camber angle (use {0})");
  if (!(plan.alpha_step_deg > 0.0) || !(plan.alpha_max_deg >= 0.0) || plan.alpha_max_deg > 90.0)
    throw std::invalid_argument("rig plan: need alpha_step_deg > 0 and 0 <= alpha_max_deg <= 90");
  if (plan.kappa_sweep && (!(plan.kappa_step > 0.0) || !(plan.kappa_max >= 0.0) || plan.kappa_max > 1.0))
    throw std::invalid_argument("rig plan: need kappa_step > 0 and 0 <= kappa_max <= 1");
  if (!(plan.mu > 0.0)) throw std::invalid_argument("rig plan: mu must be > 0");
  if (!(noise.force_sigma_N >= 0.0) || !(noise.moment_sigma_Nm >= 0.0))
    throw std::invalid_argument("rig noise: sigma must be >= 0");

  RigData data;
  data.source = label;
  {
    std::ostringstream c;
    c << " synthetic rig data: " << label << " (model '" << model.name() << "')";
    data.comments.push_back(c.str());
    c.str(std::string());
    c << " mu = " << plan.mu << ", noise sigma: force " << noise.force_sigma_N << " N, moment "
      << noise.moment_sigma_Nm << " Nm, seed " << noise.seed << " (mt19937_64, Box-Muller)";
    data.comments.push_back(c.str());
  }
  GaussianNoise gauss(noise.seed);
  tire_model::SteadyStateOptions opt;  // load sensitivity on, turn slip off (phi = 0 anyway)
  auto add = [&](double fz, double alpha_rad, double gamma_rad, double kappa) {
    tire_model::SlipInputs in;
    in.fz_N = fz;
    in.alpha_rad = alpha_rad;
    in.gamma_rad = gamma_rad;
    in.kappa = kappa;
    in.mu = plan.mu;
    const tire_model::ForceMoment f = model.evaluate(in, opt);
    RigPoint p;
    p.fz_N = fz;
    p.alpha_rad = alpha_rad;
    p.gamma_rad = gamma_rad;
    p.kappa = kappa;
    // Fixed draw order fx, fy, mz per point: the sequence depends on the seed only.
    p.fx_N = f.fx_N + noise.force_sigma_N * gauss.next();
    p.fy_N = f.fy_N + noise.force_sigma_N * gauss.next();
    p.mz_Nm = f.mz_Nm + noise.moment_sigma_Nm * gauss.next();
    p.has_fx = p.has_fy = p.has_mz = true;
    data.points.push_back(p);
  };
  for (double fz : plan.loads_N) {
    for (double gamma_deg : plan.camber_deg) {
      for (double a : symmetric_sweep(plan.alpha_max_deg, plan.alpha_step_deg))
        add(fz, a * kDegToRad, gamma_deg * kDegToRad, 0.0);
    }
    if (plan.kappa_sweep) {
      for (double k : symmetric_sweep(plan.kappa_max, plan.kappa_step)) add(fz, 0.0, 0.0, k);
    }
  }
  return data;
}

}  // namespace deckhand::tire_fit
