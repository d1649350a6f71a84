#include "deckhand/tire_fit/mf_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <limits>
#include <memory>
#include <stdexcept>

#include "deckhand/tire_model/curve_analysis.hpp"
#include "deckhand/tire_model/magic_formula.hpp"
#include "fit_rules.hpp"
#include "fit_solver.hpp"
#include "identifiability.hpp"
#include "similarity_stiffness_fit.hpp"

// The Magic Formula fit itself: data content, the residual functor, the staged solve. Its pieces:
// fit_rules (coefficients, bounds), identifiability (covariance, undetermined directions),
// similarity_stiffness_fit (per-load curves, start values), fit_report (the text).
namespace deckhand::tire_fit {

using namespace detail;

namespace {

using tire_model::MagicFormulaCoefficients;
using tire_model::TireData;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Most rig points a fit takes: the central-difference Jacobian costs 2 x (free
// coefficients) model evaluations per point and iteration, about 20 us per point at 30
// coefficients: 2 s an iteration at this limit, hours at two million points.
constexpr std::size_t kMaxRigPoints = 100000;
// Loads within this relative difference are one rig load (load control scatter).
constexpr double kLoadClusterTolerance = 0.01;

// Alternative starts of the aligning-torque stage (trail curvature Et, slope factor on Bt):
// a strongly negative Et (late trail drop) and a neutral one; the best final cost wins.
struct AlignStart {
  double qez1;
  double qbz1_factor;
};
constexpr AlignStart kAlignStarts[] = {{-5.0, 0.5}, {0.0, 1.5}};
// Br = QBZ10 By Cy: a residual torque with Br = 0 has no slip dependence; start from 1 (MF files ~0.5..2).
constexpr double kStartQBZ10 = 1.0;

// ---------------------------------------------------------------- data content

enum Channel { kFx = 0, kFy = 1, kMz = 2, kChannels = 3 };
const char* const kChannelNames[kChannels] = {"fx_N", "fy_N", "mz_Nm"};

bool measured(const RigPoint& p, int ch) { return ch == kFx ? p.has_fx : ch == kFy ? p.has_fy : p.has_mz; }
double value_of(const RigPoint& p, int ch) { return ch == kFx ? p.fx_N : ch == kFy ? p.fy_N : p.mz_Nm; }
double value_of(const tire_model::ForceMoment& f, int ch) {
  return ch == kFx ? f.fx_N : ch == kFy ? f.fy_N : f.mz_Nm;
}

// Distinct rig loads (clusters within kLoadClusterTolerance), ascending, as cluster means.
std::vector<double> load_levels(const std::vector<double>& loads) {
  std::vector<double> sorted = loads;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> levels;
  std::vector<int> counts;
  for (double fz : sorted) {
    if (!levels.empty() && std::abs(fz - levels.back()) <= kLoadClusterTolerance * std::abs(levels.back())) {
      levels.back() = (levels.back() * counts.back() + fz) / (counts.back() + 1);
      ++counts.back();
    } else {
      levels.push_back(fz);
      counts.push_back(1);
    }
  }
  return levels;
}

// Nearest level (levels ascending; ties to the lower one): binary search, so that
// assigning every point stays n log(levels) however many distinct loads there are.
int level_index(const std::vector<double>& levels, double fz) {
  if (levels.empty()) return 0;
  const auto it = std::lower_bound(levels.begin(), levels.end(), fz);
  const auto hi = static_cast<std::size_t>(it - levels.begin());
  if (hi == 0) return 0;
  if (hi == levels.size()) return static_cast<int>(levels.size() - 1);
  return std::abs(levels[hi] - fz) < std::abs(levels[hi - 1] - fz) ? static_cast<int>(hi) : static_cast<int>(hi - 1);
}

struct DataContent {
  int loads[kChannels] = {0, 0, 0};
  bool alpha = false;   // Fy or Mz points with alpha != 0
  bool kappa = false;   // Fx points with kappa != 0
  bool camber = false;  // Fy or Mz points with gamma != 0
  bool phi = false;
};

DataContent content_of(const RigData& data) {
  DataContent c;
  std::vector<double> loads[kChannels];
  for (const RigPoint& p : data.points) {
    for (int ch = 0; ch < kChannels; ++ch) {
      if (measured(p, ch)) loads[ch].push_back(p.fz_N);
    }
    if ((p.has_fy || p.has_mz) && p.alpha_rad != 0.0) c.alpha = true;
    if (p.has_fx && p.kappa != 0.0) c.kappa = true;
    if ((p.has_fy || p.has_mz) && p.gamma_rad != 0.0) c.camber = true;
    if (p.phi_per_m != 0.0) c.phi = true;
  }
  for (int ch = 0; ch < kChannels; ++ch) c.loads[ch] = static_cast<int>(load_levels(loads[ch]).size());
  return c;
}

// ---------------------------------------------------------------- model evaluation

struct Residual {
  int point;
  int channel;
  double weight;   // 1 / sigma
};

// Residuals (measured - model) / sigma of the Magic Formula with the free coefficients set.
class MfResidualFunctor {
 public:
  MfResidualFunctor(const RigData& data, const TireData& base, std::vector<Member> free,
                    std::vector<Residual> residuals, double mu, tire_model::SteadyStateOptions opt)
      : data_(data), base_(base), free_(std::move(free)), residuals_(std::move(residuals)), mu_(mu), opt_(opt) {}

  bool operator()(double const* const* params, double* out) const {
    TireData d = base_;
    for (std::size_t i = 0; i < free_.size(); ++i) d.mf.*free_[i] = params[0][i];
    std::unique_ptr<tire_model::SteadyStateModel> model;
    try {
      model = tire_model::make_magic_formula_model(d);
    } catch (const std::exception&) {
      return false;  // coefficients the model rejects: an invalid step for Ceres
    }
    int last_point = -1;
    tire_model::ForceMoment f;
    for (std::size_t k = 0; k < residuals_.size(); ++k) {
      const Residual& r = residuals_[k];
      const RigPoint& p = data_.points[r.point];
      if (r.point != last_point) {
        f = model->evaluate(inputs(p), opt_);
        last_point = r.point;
      }
      out[k] = (value_of(p, r.channel) - value_of(f, r.channel)) * r.weight;
      if (!std::isfinite(out[k])) return false;
    }
    return true;
  }

  tire_model::SlipInputs inputs(const RigPoint& p) const {
    tire_model::SlipInputs in;
    in.fz_N = p.fz_N;
    in.alpha_rad = p.alpha_rad;
    in.gamma_rad = p.gamma_rad;
    in.phi_per_m = p.phi_per_m;
    in.kappa = p.kappa;
    in.mu = mu_;
    return in;
  }

 private:
  const RigData& data_;
  const TireData& base_;
  std::vector<Member> free_;
  std::vector<Residual> residuals_;
  double mu_;
  tire_model::SteadyStateOptions opt_;
};

struct SolveResult {
  ceres::Solver::Summary summary;
  std::vector<double> covariance;   // row-major p x p (unscaled), empty if not computed
  bool covariance_ok = false;
  std::vector<bool> poorly_determined;   // per parameter (pseudo-inverse left out its direction)
  Eigen::MatrixXd jacobian;         // at the solution (when the covariance was wanted)
  double ssr = 0.0;                 // sum of squared weighted residuals at the solution
};

struct FreeParameter {
  std::string name;
  Member member;
  const FitRule* rule;   // null: unbounded
};

void apply_bounds(ceres::Problem& problem, double* x, const std::vector<FreeParameter>& free) {
  for (std::size_t i = 0; i < free.size(); ++i) {
    const FitRule* r = free[i].rule;
    if (!r || r->bound == Bound::none) continue;
    const int idx = static_cast<int>(i);
    if (r->bound == Bound::range) {
      problem.SetParameterLowerBound(x, idx, r->lo);
      problem.SetParameterUpperBound(x, idx, r->hi);
    } else if (x[i] >= 0.0) {
      problem.SetParameterLowerBound(x, idx, r->lo);
      problem.SetParameterUpperBound(x, idx, r->hi);
    } else {
      problem.SetParameterLowerBound(x, idx, -r->hi);
      problem.SetParameterUpperBound(x, idx, -r->lo);
    }
  }
}

// Moves start values into their bounds (a start outside them would be rejected by Ceres).
void clamp_to_bounds(std::vector<double>& x, const std::vector<FreeParameter>& free) {
  for (std::size_t i = 0; i < free.size(); ++i) {
    const FitRule* r = free[i].rule;
    if (!r || r->bound == Bound::none) continue;
    if (r->bound == Bound::range) {
      x[i] = std::clamp(x[i], r->lo, r->hi);
    } else {
      const double s = x[i] < 0.0 ? -1.0 : 1.0;
      x[i] = s * std::clamp(std::abs(x[i]), r->lo, r->hi);
    }
  }
}



// Jacobian of the residuals at x (free coefficients set into base), Ceres central differences.
Eigen::MatrixXd mf_jacobian(const RigData& data, const TireData& base, const std::vector<FreeParameter>& free,
                            std::vector<double> x, const std::vector<Residual>& residuals, double mu,
                            const tire_model::SteadyStateOptions& opt) {
  std::vector<Member> members;
  for (const FreeParameter& f : free) members.push_back(f.member);
  auto* cost = new ceres::DynamicNumericDiffCostFunction<MfResidualFunctor, ceres::CENTRAL>(
      new MfResidualFunctor(data, base, members, residuals, mu, opt));
  cost->AddParameterBlock(static_cast<int>(x.size()));
  cost->SetNumResiduals(static_cast<int>(residuals.size()));
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, x.data());
  return evaluate_jacobian(problem);
}

SolveResult solve_mf(const RigData& data, const TireData& base, const std::vector<FreeParameter>& free,
                     std::vector<double>& x, const std::vector<Residual>& residuals, double mu,
                     const tire_model::SteadyStateOptions& opt, int max_iterations, bool want_covariance) {
  std::vector<Member> members;
  for (const FreeParameter& f : free) members.push_back(f.member);
  auto* cost = new ceres::DynamicNumericDiffCostFunction<MfResidualFunctor, ceres::CENTRAL>(
      new MfResidualFunctor(data, base, members, residuals, mu, opt));
  cost->AddParameterBlock(static_cast<int>(x.size()));
  cost->SetNumResiduals(static_cast<int>(residuals.size()));
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, x.data());
  apply_bounds(problem, x.data(), free);
  SolveResult res;
  ceres::Solve(solver_options(max_iterations), &problem, &res.summary);
  res.ssr = 2.0 * res.summary.final_cost;
  if (want_covariance) {
    const Eigen::MatrixXd j = evaluate_jacobian(problem);
    res.jacobian = j;
    const Covariance c = pseudo_inverse_covariance(j);
    res.covariance_ok = c.ok;
    res.covariance = c.matrix;
    res.poorly_determined = c.poorly_determined;
  }
  return res;
}

}  // namespace

// ---------------------------------------------------------------- public

std::vector<std::string> fittable_parameter_names() {
  std::vector<std::string> names;
  for (const CoefficientInfo& c : all_coefficients()) {
    if (is_fittable_section(c.section)) names.emplace_back(c.name);
  }
  return names;
}

FitReport fit_magic_formula(const RigData& data, const FitOptions& options) {
  if (data.points.empty()) throw std::invalid_argument(data.source + ": no rig points to fit");
  if (data.points.size() > kMaxRigPoints) {
    throw std::invalid_argument(data.source + ": " + std::to_string(data.points.size()) + " rig points, more than " +
                                std::to_string(kMaxRigPoints) +
                                " (each solver iteration evaluates the Magic Formula about 60 times per point: hours "
                                "for millions); thin the data, e.g. every n-th point of each sweep");
  }
  const MagicFormulaCoefficients& mf0 = options.start.mf;
  if (!(mf0.FNOMIN > 0.0) || !(mf0.UNLOADED_RADIUS > 0.0))
    throw std::invalid_argument("fit start: the Magic Formula needs FNOMIN > 0 and UNLOADED_RADIUS > 0");
  const double mu = options.mu > 0.0 ? options.mu : mf0.reference_mu;
  if (!(mu > 0.0)) throw std::invalid_argument("fit: friction mu must be > 0");
  const double given_sigma[kChannels] = {options.fx_sigma_N, options.fy_sigma_N, options.mz_sigma_Nm};
  for (double s : given_sigma) {
    if (s < 0.0 || !std::isfinite(s)) throw std::invalid_argument("fit: noise sigma must be >= 0");
  }

  FitReport report;
  report.source = data.source;
  report.fitted = options.start;
  const DataContent content = content_of(data);
  tire_model::SteadyStateOptions model_opt;
  model_opt.turn_slip = content.phi;

  // ---- free parameters
  std::vector<FreeParameter> free;
  auto add_free = [&](const std::string& name) {
    const CoefficientInfo* c = find_coefficient(name);
    if (!c) throw std::invalid_argument("fit: unknown Magic Formula coefficient '" + name + "'");
    for (const FreeParameter& f : free) {
      if (f.name == name) return;
    }
    free.push_back({name, c->member, find_rule(name)});
  };
  if (!options.free_parameters.empty()) {
    for (const std::string& n : options.free_parameters) add_free(n);
  } else {
    const bool group_data[3] = {content.alpha && content.loads[kFy] > 0,
                                content.kappa && content.loads[kFx] > 0,
                                content.alpha && content.loads[kMz] > 0};
    const int group_loads[3] = {content.loads[kFy], content.loads[kFx], content.loads[kMz]};
    for (const FitRule& r : fit_rules()) {
      const int g = static_cast<int>(r.group);
      if (!group_data[g]) continue;
      const bool take = r.rule == Auto::always || (r.rule == Auto::loads2 && group_loads[g] >= 2) ||
                        (r.rule == Auto::loads3 && group_loads[g] >= 3) || (r.rule == Auto::camber && content.camber);
      if (take) add_free(r.name);
    }
  }
  if (free.empty()) throw std::invalid_argument(data.source + ": nothing to fit (no slip variation in the measured channels)");

  // Channels fitted: those whose group has free parameters (Mz also depends on the lateral ones).
  bool group_free[3] = {false, false, false};
  for (const FreeParameter& f : free) {
    const Group g = group_of(f.name);
    if (g != Group::other) group_free[static_cast<int>(g)] = true;
  }
  bool channel_fitted[kChannels] = {group_free[1] && content.loads[kFx] > 0, group_free[0] && content.loads[kFy] > 0,
                                    (group_free[2] || group_free[0]) && content.loads[kMz] > 0};
  for (const FreeParameter& f : free) {
    if (group_of(f.name) == Group::other) channel_fitted[kFx] = channel_fitted[kFy] = channel_fitted[kMz] = true;
  }
  for (int ch = 0; ch < kChannels; ++ch) channel_fitted[ch] = channel_fitted[ch] && content.loads[ch] > 0;

  // ---- per-load pure-slip curves (start estimates and the stiffness curve)
  std::vector<double> fy_loads;
  for (const RigPoint& p : data.points) if (p.has_fy) fy_loads.push_back(p.fz_N);
  const std::vector<double> levels = load_levels(fy_loads);
  // Pure-slip points of a channel grouped by load level (one pass per level list).
  auto group_pure = [&](int ch, const std::vector<double>& lv) {
    std::vector<std::pair<std::vector<double>, std::vector<double>>> by_level(lv.size());
    for (const RigPoint& p : data.points) {
      if (!measured(p, ch) || p.gamma_rad != 0.0 || p.phi_per_m != 0.0) continue;
      if (ch == kFx ? p.alpha_rad != 0.0 : p.kappa != 0.0) continue;
      auto& [x, y] = by_level[static_cast<std::size_t>(level_index(lv, p.fz_N))];
      x.push_back(ch == kFx ? p.kappa : p.alpha_rad);
      y.push_back(value_of(p, ch));
    }
    return by_level;
  };
  const auto fy_pure = group_pure(kFy, levels);
  auto pure = [&](int ch, int level, const std::vector<double>& lv) {
    if (ch == kFy && &lv == &levels) return fy_pure[static_cast<std::size_t>(level)];
    return group_pure(ch, lv)[static_cast<std::size_t>(level)];
  };

  TireData start = options.start;
  if (options.initial_estimates_from_data) {
    auto model = tire_model::make_magic_formula_model(start);
    // Lateral: PKY1 and PDY1 from the Fy curve at the load nearest FNOMIN.
    if (!levels.empty() && group_free[0]) {
      const int ref = level_index(levels, mf0.FNOMIN);
      auto [x, y] = pure(kFy, ref, levels);
      const PureSlipFit pf = fit_pure_slip(x, y, given_sigma[kFy], options.max_iterations);
      const tire_model::SlipCharacteristics ch = model->characteristics(levels[ref], mu, model_opt);
      if (pf.ok && ch.cornering_stiffness_N_per_rad != 0.0 && ch.peak_fy_N != 0.0) {
        start.mf.PKY1 *= std::abs(pf.stiffness / ch.cornering_stiffness_N_per_rad);
        start.mf.PDY1 *= std::abs(pf.peak / ch.peak_fy_N);
      }
      // Aligning: QDZ1 from the trail at small slip, t = -(dMz/dalpha) / (dFy/dalpha).
      std::vector<double> xa, ma, fa;
      for (const RigPoint& p : data.points) {
        if (p.has_mz && p.has_fy && p.gamma_rad == 0.0 && p.kappa == 0.0 && p.phi_per_m == 0.0 &&
            level_index(levels, p.fz_N) == ref) {
          xa.push_back(p.alpha_rad); ma.push_back(p.mz_Nm); fa.push_back(p.fy_N);
        }
      }
      if (group_free[2] && xa.size() >= static_cast<std::size_t>(kMinSmallSlipPoints)) {
        const double kf = small_slip_slope(xa, fa);
        const double t_data = kf != 0.0 ? -small_slip_slope(xa, ma) / kf : 0.0;
        auto model2 = tire_model::make_magic_formula_model(start);
        const double t_model = tire_model::pneumatic_trail_at_zero_slip_m(*model2, levels[ref], mu, model_opt);
        if (t_data > 0.0 && t_model > 0.0) start.mf.QDZ1 *= t_data / t_model;
      }
    }
    std::vector<double> fx_loads;
    for (const RigPoint& p : data.points) if (p.has_fx && p.kappa != 0.0) fx_loads.push_back(p.fz_N);
    const std::vector<double> xlevels = load_levels(fx_loads);
    if (!xlevels.empty() && group_free[1]) {
      const int ref = level_index(xlevels, mf0.FNOMIN);
      auto [x, y] = pure(kFx, ref, xlevels);
      const PureSlipFit pf = fit_pure_slip(x, y, given_sigma[kFx], options.max_iterations);
      const tire_model::SlipCharacteristics ch = model->characteristics(xlevels[ref], mu, model_opt);
      if (pf.ok && ch.slip_stiffness_N != 0.0 && ch.peak_fx_N != 0.0) {
        start.mf.PKX1 *= std::abs(pf.stiffness / ch.slip_stiffness_N);
        start.mf.PDX1 *= std::abs(pf.peak / ch.peak_fx_N);
      }
    }
  }

  // ---- residual lists
  double sigma[kChannels];
  for (int ch = 0; ch < kChannels; ++ch) sigma[ch] = given_sigma[ch] > 0.0 ? given_sigma[ch] : 1.0;
  auto residuals_for = [&](const bool use[kChannels]) {
    std::vector<Residual> r;
    for (std::size_t i = 0; i < data.points.size(); ++i) {
      for (int ch = 0; ch < kChannels; ++ch) {
        if (use[ch] && measured(data.points[i], ch)) r.push_back({static_cast<int>(i), ch, 1.0 / sigma[ch]});
      }
    }
    return r;
  };
  auto values_of = [&](const TireData& d, const std::vector<FreeParameter>& fp) {
    std::vector<double> x;
    for (const FreeParameter& f : fp) x.push_back(d.mf.*f.member);
    return x;
  };
  auto set_values = [&](TireData& d, const std::vector<FreeParameter>& fp, const std::vector<double>& x) {
    for (std::size_t i = 0; i < fp.size(); ++i) d.mf.*fp[i].member = x[i];
  };

  // ---- stages: Fy (lateral), Fx (longitudinal), Mz (aligning); each estimates its sigma.
  TireData current = start;
  const Group stage_group[3] = {Group::lateral, Group::longitudinal, Group::aligning};
  const int stage_channel[3] = {kFy, kFx, kMz};
  for (int s = 0; s < 3; ++s) {
    std::vector<FreeParameter> fp;
    for (const FreeParameter& f : free) {
      if (group_of(f.name) == stage_group[s]) fp.push_back(f);
    }
    const int ch = stage_channel[s];
    if (fp.empty() || !channel_fitted[ch]) continue;
    bool use[kChannels] = {false, false, false};
    use[ch] = true;
    const std::vector<Residual> res = residuals_for(use);
    // Starts: the current values, and for the aligning torque (whose trail shape has several
    // local minima) alternatives with another trail curvature and slope.
    std::vector<std::vector<double>> starts{values_of(current, fp)};
    for (std::size_t i = 0; i < fp.size(); ++i) {
      if (fp[i].name == "QBZ10" && starts[0][i] == 0.0) starts[0][i] = kStartQBZ10;
    }
    if (stage_group[s] == Group::aligning) {
      for (const AlignStart& a : kAlignStarts) {
        std::vector<double> alt = starts.front();
        for (std::size_t i = 0; i < fp.size(); ++i) {
          if (fp[i].name == "QEZ1") alt[i] = a.qez1;
          if (fp[i].name == "QBZ1") alt[i] *= a.qbz1_factor;
        }
        starts.push_back(alt);
      }
    }
    SolveResult sr;
    std::vector<double> best;
    for (std::vector<double> x : starts) {
      clamp_to_bounds(x, fp);
      SolveResult trial = solve_mf(data, current, fp, x, res, mu, model_opt, options.max_iterations, false);
      report.iterations += static_cast<int>(trial.summary.iterations.size());
      if (!trial.summary.IsSolutionUsable()) continue;
      if (best.empty() || trial.ssr < sr.ssr) {
        sr = trial;
        best = x;
      }
    }
    if (!best.empty()) set_values(current, fp, best);
    const int dof = static_cast<int>(res.size()) - static_cast<int>(fp.size());
    if (given_sigma[ch] <= 0.0 && dof > 0) {
      const double s_est = sigma[ch] * std::sqrt(sr.ssr / dof);   // sigma[ch] was 1
      if (s_est > 0.0) sigma[ch] = s_est;
    }
  }

  // ---- joint solve
  const std::vector<Residual> all = residuals_for(channel_fitted);
  const int n = static_cast<int>(all.size());
  if (n <= static_cast<int>(free.size())) {
    throw std::invalid_argument(data.source + ": " + std::to_string(n) + " measured values for " +
                                std::to_string(free.size()) + " coefficients: need more data");
  }
  // The automatic free set drops a coefficient the data cannot determine (an undetermined
  // direction of the Jacobian, at the joint start and again at the solution) and refits; a set
  // named in the options is kept, its undetermined coefficients marked.
  const bool may_drop = options.free_parameters.empty();
  auto drop = [&](const Eigen::MatrixXd& j, const char* where) {
    if (!may_drop) return false;
    std::vector<int> members;
    const int d = undetermined_parameter(j, members);
    if (d < 0) return false;
    std::string why;
    if (members.size() <= 1) {
      why = "its column of the Jacobian is zero: it has no effect on these data";
    } else {
      why = "collinear with";
      for (int m : members) {
        if (m != d) why += " " + free[static_cast<std::size_t>(m)].name;
      }
      why += " (one combination is not determined by these data)";
    }
    std::ostringstream kept;
    kept << std::setprecision(7) << start.mf.*free[static_cast<std::size_t>(d)].member;   // as %.7g
    report.notes.push_back(free[static_cast<std::size_t>(d)].name + " dropped from the free set " + where + ": " + why +
                           "; kept at its start value " + kept.str());
    current.mf.*free[static_cast<std::size_t>(d)].member = start.mf.*free[static_cast<std::size_t>(d)].member;
    free.erase(free.begin() + d);
    return true;
  };
  std::vector<double> x, x_start;
  SolveResult sr;
  for (;;) {
    if (free.empty()) throw std::invalid_argument(data.source + ": no coefficient is determined by these data");
    x = values_of(current, free);
    clamp_to_bounds(x, free);
    if (drop(mf_jacobian(data, current, free, x, all, mu, model_opt), "(at the start)")) continue;
    x_start = x;
    sr = solve_mf(data, current, free, x, all, mu, model_opt, options.max_iterations, true);
    report.iterations += static_cast<int>(sr.summary.iterations.size());
    if (sr.covariance_ok && drop(sr.jacobian, "(at the solution)")) continue;
    break;
  }
  const int np = static_cast<int>(free.size());
  report.initial_cost = sr.summary.initial_cost;
  report.final_cost = sr.summary.final_cost;
  report.termination = ceres::TerminationTypeToString(sr.summary.termination_type);
  report.converged = sr.summary.termination_type == ceres::CONVERGENCE;
  if (!report.converged) {
    report.problems.push_back("the joint solve ended with " + report.termination + " after " +
                              std::to_string(sr.summary.iterations.size()) + " iterations: " + sr.summary.message +
                              (sr.summary.termination_type == ceres::NO_CONVERGENCE ? " (raise the iteration limit)" : ""));
  }
  report.residual_count = n;
  report.reduced_chi2 = sr.ssr / (n - np);
  set_values(current, free, x);
  report.fitted = current;

  report.noise_given = true;
  for (int ch = 0; ch < kChannels; ++ch) {
    if (channel_fitted[ch] && given_sigma[ch] <= 0.0) report.noise_given = false;
  }
  const double cov_scale = report.noise_given ? 1.0 : report.reduced_chi2;
  report.covariance_ok = sr.covariance_ok;
  if (!sr.covariance_ok) {
    report.notes.push_back("covariance not computed (Jacobian not evaluable): standard errors unknown");
    report.problems.push_back("the covariance could not be computed (the Jacobian is not evaluable at the solution)");
  }
  if (!std::isfinite(report.reduced_chi2) || !std::isfinite(report.final_cost)) {
    report.problems.push_back("the final cost is not finite");
  }
  for (int i = 0; i < np; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    FittedParameter fpar;
    fpar.name = free[u].name;
    fpar.unit = free[u].rule ? free[u].rule->unit : "-";
    fpar.description = find_coefficient(free[u].name)->description;
    fpar.start = x_start[u];
    fpar.value = x[u];
    fpar.poorly_determined = sr.covariance_ok && sr.poorly_determined[u];
    fpar.std_error = sr.covariance_ok && !fpar.poorly_determined
                         ? std::sqrt(std::max(0.0, sr.covariance[u * static_cast<std::size_t>(np) + u] * cov_scale))
                         : kNaN;
    fpar.at_bound = at_bound(x[u], free[u].rule);
    if (fpar.at_bound) report.notes.push_back(fpar.name + " is at its bound: its standard error is not meaningful");
    if (fpar.poorly_determined) {
      report.notes.push_back(fpar.name + " is poorly determined (in a direction the data do not fix): std error not meaningful");
      report.problems.push_back("ill-conditioned: " + fpar.name +
                                " is not determined by these data (drop it from --free, or measure what moves it)");
    }
    if (!std::isfinite(fpar.value)) report.problems.push_back(fpar.name + " came out non-finite");
    if (sr.covariance_ok && !fpar.poorly_determined && !std::isfinite(fpar.std_error)) {
      report.problems.push_back(fpar.name + " has a non-finite standard error");
    }
    report.parameters.push_back(fpar);
  }

  // ---- channel residuals of the fitted model
  {
    auto model = tire_model::make_magic_formula_model(current);
    MfResidualFunctor probe(data, current, {}, {}, mu, model_opt);
    double ssq[kChannels] = {0, 0, 0};
    int cnt[kChannels] = {0, 0, 0};
    for (const RigPoint& p : data.points) {
      const tire_model::ForceMoment f = model->evaluate(probe.inputs(p), model_opt);
      for (int ch = 0; ch < kChannels; ++ch) {
        if (!measured(p, ch)) continue;
        const double r = value_of(p, ch) - value_of(f, ch);
        ssq[ch] += r * r;
        ++cnt[ch];
      }
    }
    for (int ch = 0; ch < kChannels; ++ch) {
      if (cnt[ch] == 0) continue;
      ChannelResidual c;
      c.channel = kChannelNames[ch];
      c.count = cnt[ch];
      c.rms = std::sqrt(ssq[ch] / cnt[ch]);
      c.sigma = channel_fitted[ch] ? sigma[ch] : 0.0;
      c.sigma_given = given_sigma[ch] > 0.0;
      if (!channel_fitted[ch]) report.notes.push_back(c.channel + std::string(" measured but not fitted (no free coefficient acts on it)"));
      report.channels.push_back(c);
    }
  }

  // ---- similarity stiffness curve
  if (options.fit_stiffness_curve && !levels.empty()) {
    auto model = tire_model::make_magic_formula_model(current);
    for (int l = 0; l < static_cast<int>(levels.size()); ++l) {
      auto [xv, yv] = pure(kFy, l, levels);
      const PureSlipFit pf = fit_pure_slip(xv, yv, given_sigma[kFy], options.max_iterations);
      if (!pf.ok) continue;
      StiffnessAtLoad s;
      s.fz_N = levels[l];
      s.cornering_stiffness_N_per_rad = pf.stiffness;
      s.std_error_N_per_rad = pf.stiffness_se;
      s.peak_fy_N = pf.peak;
      s.count = pf.count;
      s.mf_cornering_stiffness_N_per_rad = model->characteristics(levels[l], mu, model_opt).cornering_stiffness_N_per_rad;
      report.stiffness.loads.push_back(s);
    }
    fit_stiffness_curve(report.stiffness, options.max_iterations);
    if (!report.stiffness.fitted) report.notes.push_back("similarity stiffness curve not fitted (needs pure-slip Fy at >= 2 loads)");
  }
  return report;
}

}  // namespace deckhand::tire_fit
