#include "deckhand/tire_fit/mf_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "deckhand/tire_model/curve_analysis.hpp"
#include "deckhand/tire_model/magic_formula.hpp"

namespace deckhand::tire_fit {

namespace {

using tire_model::MagicFormulaCoefficients;
using tire_model::TireData;
using Member = double MagicFormulaCoefficients::*;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Most rig points a fit takes: the central-difference Jacobian costs 2 x (free
// coefficients) model evaluations per point and iteration, about 20 us per point at 30
// coefficients: 2 s an iteration at this limit, hours at two million points.
constexpr std::size_t kMaxRigPoints = 100000;
// Loads within this relative difference are one rig load (load control scatter).
constexpr double kLoadClusterTolerance = 0.01;
// A parameter within this fraction of its bound range (or absolute, for a zero range) counts as at the bound.
constexpr double kAtBoundTolerance = 1e-6;
// Small-slip window for the linear start estimates: the innermost fifth of the sweep.
constexpr double kSmallSlipFraction = 0.2;
constexpr int kMinSmallSlipPoints = 3;
// Starting shape of the per-load pure-slip curve (a typical tire: Pacejka 2012, table 4.2).
constexpr double kStartShapeC = 1.3;
// Ceres tolerances: tight, the problems are small.
constexpr double kFunctionTolerance = 1e-12;
constexpr double kParameterTolerance = 1e-12;
constexpr double kGradientTolerance = 1e-14;
// Identifiability, on the Jacobian with unit-norm columns (each column the residual change per
// unit of its parameter, normalised): a direction with a singular value below this changes the
// residuals 1e5 times less than any single parameter does, i.e. its variance is inflated 1e10
// times; such a combination is not determined by the data (well above the central-difference
// Jacobian's relative error, ~1e-9, and below the strongest genuine MF correlations, PCY1-PEY1
// ~1e-2).
constexpr double kUndeterminedSingular = 1e-5;
// A parameter with more than this fraction of its squared weight in undetermined directions is
// "poorly determined": its standard error is not meaningful.
constexpr double kPoorlyDeterminedWeight = 0.01;
// Among the parameters of an undetermined direction, those with a component within this factor of
// the largest are its members; the last of them in the free list (the higher-order term) is dropped.
constexpr double kNullMemberFraction = 0.5;

// ---------------------------------------------------------------- coefficient table

struct CoefficientInfo {
  const char* name;
  const char* section;
  const char* description;
  Member member;
};

#define DECKHAND_FIT_COEFF_ENTRY(section, name, default_value, description) \
  CoefficientInfo{#name, #section, description, &MagicFormulaCoefficients::name},
const CoefficientInfo kAllCoefficients[] = {DECKHAND_MF_NUMERIC_COEFFICIENTS(DECKHAND_FIT_COEFF_ENTRY)};
#undef DECKHAND_FIT_COEFF_ENTRY

bool is_fittable_section(const std::string& s) { return s.find("COEFFICIENTS") != std::string::npos; }

const CoefficientInfo* find_coefficient(const std::string& name) {
  for (const CoefficientInfo& c : kAllCoefficients) {
    if (name == c.name && is_fittable_section(c.section)) return &c;
  }
  return nullptr;
}

enum class Group { lateral, longitudinal, aligning, other };
enum class Bound { none, keep_sign, range };
enum class Auto { always, loads2, loads3, camber, never };

struct FitRule {
  const char* name;
  Group group;
  const char* unit;
  Bound bound;
  double lo, hi;   // range, or |value| range for keep_sign
  Auto rule;
};

constexpr double kInf = std::numeric_limits<double>::infinity();
// Shape factors C in (0.5, 2): C > 2 would turn the force over past the peak (sin beyond pi).
// Curvatures E <= 1 (the MF is not monotone before the peak for E > 1). Peak and stiffness keep
// the sign of the start (the .tir convention fixes it). Bounds are wide: physical, not priors.
const FitRule kRules[] = {
    {"PCY1", Group::lateral, "-", Bound::range, 0.5, 2.0, Auto::always},
    {"PDY1", Group::lateral, "-", Bound::keep_sign, 0.05, 5.0, Auto::always},
    {"PDY2", Group::lateral, "-", Bound::none, 0, 0, Auto::loads2},
    {"PEY1", Group::lateral, "-", Bound::range, -20.0, 1.0, Auto::always},
    {"PEY2", Group::lateral, "-", Bound::none, 0, 0, Auto::loads2},
    {"PKY1", Group::lateral, "-", Bound::keep_sign, 0.5, 500.0, Auto::always},
    {"PKY2", Group::lateral, "-", Bound::range, 0.05, 100.0, Auto::loads2},
    {"PKY4", Group::lateral, "-", Bound::range, 1.0, 3.0, Auto::never},
    {"PHY1", Group::lateral, "-", Bound::none, 0, 0, Auto::always},
    {"PVY1", Group::lateral, "-", Bound::none, 0, 0, Auto::always},
    {"PKY6", Group::lateral, "1/rad", Bound::none, 0, 0, Auto::camber},
    {"PKY7", Group::lateral, "1/rad", Bound::none, 0, 0, Auto::never},
    {"PVY3", Group::lateral, "1/rad", Bound::none, 0, 0, Auto::camber},
    {"PCX1", Group::longitudinal, "-", Bound::range, 0.5, 2.0, Auto::always},
    {"PDX1", Group::longitudinal, "-", Bound::keep_sign, 0.05, 5.0, Auto::always},
    {"PDX2", Group::longitudinal, "-", Bound::none, 0, 0, Auto::loads2},
    {"PEX1", Group::longitudinal, "-", Bound::range, -20.0, 1.0, Auto::always},
    {"PKX1", Group::longitudinal, "-", Bound::keep_sign, 0.5, 500.0, Auto::always},
    {"PKX2", Group::longitudinal, "-", Bound::none, 0, 0, Auto::loads2},
    {"PKX3", Group::longitudinal, "-", Bound::none, 0, 0, Auto::loads3},
    {"PHX1", Group::longitudinal, "-", Bound::none, 0, 0, Auto::always},
    {"PVX1", Group::longitudinal, "-", Bound::none, 0, 0, Auto::always},
    {"QBZ1", Group::aligning, "-", Bound::range, 0.1, 200.0, Auto::always},
    {"QBZ2", Group::aligning, "-", Bound::none, 0, 0, Auto::loads2},
    {"QCZ1", Group::aligning, "-", Bound::range, 0.3, 2.0, Auto::always},
    {"QDZ1", Group::aligning, "-", Bound::keep_sign, 1e-4, 2.0, Auto::always},
    {"QDZ2", Group::aligning, "-", Bound::none, 0, 0, Auto::loads2},
    {"QEZ1", Group::aligning, "-", Bound::range, -50.0, 1.0, Auto::always},
    {"QEZ2", Group::aligning, "-", Bound::none, 0, 0, Auto::loads2},
    {"QHZ1", Group::aligning, "-", Bound::none, 0, 0, Auto::always},
    // Residual torque Mzr = Dr cos(atan(Br alpha_r)), Br = QBZ10 By Cy. Dr at zero camber (QDZ6)
    // only on request (with Dr ~ 0, Br is not identifiable); Br with camber data, where the
    // camber torque QDZ8 gamma is part of Dr and needs a slip dependence.
    {"QDZ6", Group::aligning, "-", Bound::none, 0, 0, Auto::never},
    {"QBZ10", Group::aligning, "-", Bound::range, 0.0, 50.0, Auto::camber},
    {"QDZ8", Group::aligning, "1/rad", Bound::none, 0, 0, Auto::camber},
    {"QHZ3", Group::aligning, "-", Bound::none, 0, 0, Auto::camber},
    {"QBZ5", Group::aligning, "1/rad", Bound::none, 0, 0, Auto::camber},
    {"QDZ3", Group::aligning, "1/rad", Bound::none, 0, 0, Auto::camber},
};

const FitRule* find_rule(const std::string& name) {
  for (const FitRule& r : kRules) {
    if (name == r.name) return &r;
  }
  return nullptr;
}

Group group_of(const std::string& name) {
  if (const FitRule* r = find_rule(name)) return r->group;
  // Coefficients without a rule: by their .tir section.
  const CoefficientInfo* c = find_coefficient(name);
  const std::string s = c ? c->section : "";
  if (s == "LATERAL_COEFFICIENTS") return Group::lateral;
  if (s == "LONGITUDINAL_COEFFICIENTS") return Group::longitudinal;
  if (s == "ALIGNING_COEFFICIENTS") return Group::aligning;
  return Group::other;
}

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

bool at_bound(double v, const FitRule* r) {
  if (!r || r->bound == Bound::none) return false;
  const double a = r->bound == Bound::range ? v : std::abs(v);   // keep_sign bounds |v|
  const double tol = kAtBoundTolerance * std::max(r->hi - r->lo, 1.0);
  return a <= r->lo + tol || a >= r->hi - tol;
}


// ---------------------------------------------------------------- identifiability

// Jacobian d(residual)/d(x) of a one-block problem at its current parameter values (dense).
Eigen::MatrixXd evaluate_jacobian(ceres::Problem& problem) {
  ceres::CRSMatrix crs;
  ceres::Problem::EvaluateOptions eo;
  eo.num_threads = 1;
  if (!problem.Evaluate(eo, nullptr, nullptr, nullptr, &crs)) return Eigen::MatrixXd();
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[static_cast<std::size_t>(r)]; k < crs.rows[static_cast<std::size_t>(r) + 1]; ++k) {
      j(r, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
    }
  }
  return j;
}

// SVD of the Jacobian with unit-norm columns (the rank decision then does not depend on the
// parameters' units): J = J_s diag(1 / scale), J_s = U diag(singular) V^T. A zero column has
// scale 0 (and a zero singular value with V's column e_i).
struct JacobianSvd {
  Eigen::VectorXd scale;      // 1 / column norm of J, 0 for a zero column
  Eigen::VectorXd singular;   // descending
  Eigen::MatrixXd v;          // right singular vectors (columns), scaled coordinates
};

JacobianSvd analyse_jacobian(const Eigen::MatrixXd& j) {
  JacobianSvd a;
  a.scale = Eigen::VectorXd::Zero(j.cols());
  for (Eigen::Index c = 0; c < j.cols(); ++c) {
    const double norm = j.col(c).norm();
    if (norm > 0.0 && std::isfinite(norm)) a.scale(c) = 1.0 / norm;
  }
  const Eigen::MatrixXd js = j * a.scale.asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinV);
  a.singular = svd.singularValues();
  a.v = svd.matrixV();
  return a;
}

// Covariance (J^T J)^+ by the pseudo-inverse of the column-scaled Jacobian: directions with a
// singular value below kUndeterminedSingular are left out, and the parameters with more than
// kPoorlyDeterminedWeight of their (scaled) weight in those directions are marked. Computed here
// rather than by ceres::Covariance, which logs through glog on a rank-deficient Jacobian.
struct Covariance {
  bool ok = false;                      // computed (a Jacobian could be evaluated)
  std::vector<double> matrix;           // row-major p x p
  std::vector<bool> poorly_determined;  // per parameter
  bool full_rank = false;               // no direction left out
};

Covariance pseudo_inverse_covariance(const Eigen::MatrixXd& j) {
  Covariance c;
  const Eigen::Index np = j.cols();
  if (j.rows() < np || np == 0) return c;
  const JacobianSvd a = analyse_jacobian(j);
  Eigen::MatrixXd inner = Eigen::MatrixXd::Zero(np, np);
  c.poorly_determined.assign(static_cast<std::size_t>(np), false);
  Eigen::VectorXd left_out = Eigen::VectorXd::Zero(np);
  for (Eigen::Index k = 0; k < np; ++k) {
    const double sk = a.singular(k);
    if (sk >= kUndeterminedSingular) {
      inner += a.v.col(k) * a.v.col(k).transpose() / (sk * sk);
    } else {
      left_out += a.v.col(k).cwiseAbs2();
    }
  }
  c.full_rank = true;
  for (Eigen::Index i = 0; i < np; ++i) {
    // A zero column (scale 0) is undetermined whatever its singular vector weight.
    const bool poor = left_out(i) > kPoorlyDeterminedWeight || a.scale(i) == 0.0;
    c.poorly_determined[static_cast<std::size_t>(i)] = poor;
    if (poor) c.full_rank = false;
  }
  const Eigen::MatrixXd cov = a.scale.asDiagonal() * inner * a.scale.asDiagonal();
  c.matrix.resize(static_cast<std::size_t>(np * np));
  for (Eigen::Index r = 0; r < np; ++r)
    for (Eigen::Index q = 0; q < np; ++q) c.matrix[static_cast<std::size_t>(r * np + q)] = cov(r, q);
  c.ok = true;
  return c;
}

// Full-rank covariance of a one-block problem at its solution into out (p x p, row-major);
// false if the Jacobian is rank deficient.
bool full_rank_covariance(ceres::Problem& problem, int p, double* out) {
  const Eigen::MatrixXd j = evaluate_jacobian(problem);
  if (j.cols() != p) return false;
  const Covariance c = pseudo_inverse_covariance(j);
  if (!c.ok || !c.full_rank) return false;
  std::copy(c.matrix.begin(), c.matrix.end(), out);
  return true;
}

// The most undetermined direction of j (smallest singular value of the column-scaled Jacobian,
// if below kUndeterminedSingular): its members (components within kNullMemberFraction of the
// largest), and the index of the one to drop (the last member), or -1 when none.
int undetermined_parameter(const Eigen::MatrixXd& j, std::vector<int>& members) {
  members.clear();
  const Eigen::Index np = j.cols();
  if (np == 0 || j.rows() < np) return -1;
  const JacobianSvd a = analyse_jacobian(j);
  for (Eigen::Index i = 0; i < np; ++i) {
    if (a.scale(i) == 0.0) {   // a zero column: the parameter alone
      members.push_back(static_cast<int>(i));
      return static_cast<int>(i);
    }
  }
  if (a.singular(np - 1) >= kUndeterminedSingular) return -1;
  const Eigen::VectorXd v = a.v.col(np - 1).cwiseAbs();
  const double vmax = v.maxCoeff();
  for (Eigen::Index i = 0; i < np; ++i) {
    if (v(i) >= kNullMemberFraction * vmax) members.push_back(static_cast<int>(i));
  }
  return members.back();
}

ceres::Solver::Options solver_options(int max_iterations) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = max_iterations;
  o.num_threads = 1;                    // deterministic
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.function_tolerance = kFunctionTolerance;
  o.parameter_tolerance = kParameterTolerance;
  o.gradient_tolerance = kGradientTolerance;
  return o;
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

// ---------------------------------------------------------------- per-load pure-slip curve

// y = D sin(C atan(B u - E (B u - atan(B u)))) + Sv, u = x + Sh; p = {B, C, D, E, Sh, Sv}.
struct PureSlipCurve {
  template <typename T>
  static T eval(const T* p, double x) {
    const T bu = p[0] * (x + p[4]);
    return p[2] * sin(p[1] * atan(bu - p[3] * (bu - atan(bu)))) + p[5];
  }
};

struct PureSlipResidual {
  double x, y, w;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = (T(y) - PureSlipCurve::eval(p, x)) * w;
    return true;
  }
};

struct PureSlipFit {
  bool ok = false;
  double p[6] = {0, 0, 0, 0, 0, 0};
  double stiffness = 0.0;       // B C D
  double stiffness_se = kNaN;
  double peak = 0.0;            // |D| + |Sv|
  double rms = 0.0;
  int count = 0;
};

// Slope of y over the innermost fraction of the x range (least squares through all of them).
double small_slip_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double xmax = 0.0;
  for (double v : x) xmax = std::max(xmax, std::abs(v));
  std::vector<std::size_t> idx(x.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return std::abs(x[a]) < std::abs(x[b]); });
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i : idx) {
    if (n >= kMinSmallSlipPoints && std::abs(x[i]) > kSmallSlipFraction * xmax) break;
    sx += x[i]; sy += y[i]; sxx += x[i] * x[i]; sxy += x[i] * y[i];
    ++n;
  }
  const double den = n * sxx - sx * sx;
  return den > 0.0 ? (n * sxy - sx * sy) / den : 0.0;
}

PureSlipFit fit_pure_slip(const std::vector<double>& x, const std::vector<double>& y, double sigma,
                          int max_iterations) {
  PureSlipFit fit;
  fit.count = static_cast<int>(x.size());
  constexpr int kCurveParameters = 6;
  if (fit.count <= kCurveParameters) return fit;
  const double k0 = small_slip_slope(x, y);
  double ymax = 0.0;
  for (double v : y) ymax = std::max(ymax, std::abs(v));
  if (k0 == 0.0 || ymax == 0.0) return fit;
  const double d0 = (k0 > 0.0 ? 1.0 : -1.0) * ymax;
  double p[kCurveParameters] = {k0 / (kStartShapeC * d0), kStartShapeC, d0, 0.0, 0.0, 0.0};
  const double w = sigma > 0.0 ? 1.0 / sigma : 1.0;
  ceres::Problem problem;
  for (std::size_t i = 0; i < x.size(); ++i) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PureSlipResidual, 1, kCurveParameters>(new PureSlipResidual{x[i], y[i], w}),
        nullptr, p);
  }
  problem.SetParameterLowerBound(p, 0, 0.0);            // B > 0
  problem.SetParameterLowerBound(p, 1, 0.5);            // shape as the MF rules above
  problem.SetParameterUpperBound(p, 1, 2.0);
  problem.SetParameterUpperBound(p, 3, 1.0);            // E <= 1
  if (d0 > 0.0) problem.SetParameterLowerBound(p, 2, 0.0); else problem.SetParameterUpperBound(p, 2, 0.0);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options(max_iterations), &problem, &summary);
  if (!summary.IsSolutionUsable()) return fit;
  fit.ok = true;
  std::copy(p, p + kCurveParameters, fit.p);
  fit.stiffness = p[0] * p[1] * p[2];
  fit.peak = std::abs(p[2]) + std::abs(p[5]);
  const double ssr = 2.0 * summary.final_cost;
  const int dof = fit.count - kCurveParameters;
  fit.rms = std::sqrt(ssr / (w * w) / fit.count);
  double c[kCurveParameters * kCurveParameters];
  if (full_rank_covariance(problem, kCurveParameters, c)) {
    // Delta method: K = B C D, gradient (C D, B D, B C, 0, 0, 0).
    const double g[3] = {p[1] * p[2], p[0] * p[2], p[0] * p[1]};
    double var = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) var += g[i] * c[i * kCurveParameters + j] * g[j];
    const double scale = sigma > 0.0 ? 1.0 : ssr / dof;   // noise unknown: residual variance
    fit.stiffness_se = std::sqrt(var * scale);
  }
  return fit;
}

// C(Fz) = c1 sin(2 atan(Fz / c2)), weighted by 1 / se.
struct StiffnessCurveResidual {
  double fz, k, w;
  template <typename T>
  bool operator()(const T* c, T* r) const {
    r[0] = (T(k) - c[0] * sin(2.0 * atan(T(fz) / c[1]))) * w;
    return true;
  }
};

// Start for c2: a log-spaced scan, c1 by weighted linear least squares at each c2.
constexpr double kC2ScanMinFactor = 0.3;   // times the largest load
constexpr double kC2ScanMaxFactor = 30.0;
constexpr int kC2ScanSteps = 200;

void fit_stiffness_curve(StiffnessCurveFit& out, int max_iterations) {
  std::vector<const StiffnessAtLoad*> pts;
  for (const StiffnessAtLoad& s : out.loads) {
    if (std::isfinite(s.std_error_N_per_rad) && s.std_error_N_per_rad > 0.0) pts.push_back(&s);
  }
  if (pts.size() < 2) return;
  double fzmax = 0.0;
  for (const auto* s : pts) fzmax = std::max(fzmax, s->fz_N);
  double best_c1 = 0.0, best_c2 = 0.0, best_chi2 = kInf;
  for (int i = 0; i <= kC2ScanSteps; ++i) {
    const double c2 = fzmax * kC2ScanMinFactor *
                      std::pow(kC2ScanMaxFactor / kC2ScanMinFactor, static_cast<double>(i) / kC2ScanSteps);
    double sgg = 0.0, sgk = 0.0;
    for (const auto* s : pts) {
      const double g = std::sin(2.0 * std::atan(s->fz_N / c2));
      const double w2 = 1.0 / (s->std_error_N_per_rad * s->std_error_N_per_rad);
      sgg += w2 * g * g;
      sgk += w2 * g * std::abs(s->cornering_stiffness_N_per_rad);
    }
    const double c1 = sgk / sgg;
    double chi2 = 0.0;
    for (const auto* s : pts) {
      const double r = (std::abs(s->cornering_stiffness_N_per_rad) - c1 * std::sin(2.0 * std::atan(s->fz_N / c2))) /
                       s->std_error_N_per_rad;
      chi2 += r * r;
    }
    if (chi2 < best_chi2) { best_chi2 = chi2; best_c1 = c1; best_c2 = c2; }
  }
  double c[2] = {best_c1, best_c2};
  ceres::Problem problem;
  for (const auto* s : pts) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<StiffnessCurveResidual, 1, 2>(new StiffnessCurveResidual{
                                 s->fz_N, std::abs(s->cornering_stiffness_N_per_rad), 1.0 / s->std_error_N_per_rad}),
                             nullptr, c);
  }
  problem.SetParameterLowerBound(c, 0, 0.0);
  problem.SetParameterLowerBound(c, 1, 0.0);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options(max_iterations), &problem, &summary);
  out.termination = ceres::TerminationTypeToString(summary.termination_type);
  if (!summary.IsSolutionUsable()) return;
  out.fitted = true;
  out.c1_N_per_rad = c[0];
  out.c2_N = c[1];
  const int dof = static_cast<int>(pts.size()) - 2;
  out.reduced_chi2 = dof > 0 ? 2.0 * summary.final_cost / dof : 0.0;
  double cc[4];
  if (full_rank_covariance(problem, 2, cc)) {
    out.c1_std_error = std::sqrt(cc[0]);
    out.c2_std_error = std::sqrt(cc[3]);
  } else {
    out.c1_std_error = out.c2_std_error = kNaN;
  }
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

// ---------------------------------------------------------------- public

std::vector<std::string> fittable_parameter_names() {
  std::vector<std::string> names;
  for (const CoefficientInfo& c : kAllCoefficients) {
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
    for (const FitRule& r : kRules) {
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
    report.notes.push_back(free[static_cast<std::size_t>(d)].name + " dropped from the free set " + where + ": " + why +
                           "; kept at its start value " + fmt("%.7g", start.mf.*free[static_cast<std::size_t>(d)].member));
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

std::string format_fit_report(const FitReport& r) {
  std::ostringstream o;
  o << "Magic Formula fit to " << r.source << "\n";
  o << "  residuals " << r.residual_count << ", parameters " << r.parameters.size() << ", iterations " << r.iterations
    << ", termination " << r.termination << "\n";
  o << "  cost (1/2 sum of weighted squares): initial " << fmt("%.6g", r.initial_cost) << ", final "
    << fmt("%.6g", r.final_cost) << ", reduced chi^2 " << fmt("%.4g", r.reduced_chi2) << "\n";
  o << "  standard errors " << (r.noise_given ? "from the given noise sigma" : "scaled by the residual variance") << "\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-8s %15s %13s %15s  %-6s %s\n", "param", "value", "std error", "start", "unit",
                "description");
  o << line;
  for (const FittedParameter& p : r.parameters) {
    std::snprintf(line, sizeof line, "  %-8s %15.7g %13.4g %15.7g  %-6s %s%s%s\n", p.name.c_str(), p.value, p.std_error,
                  p.start, p.unit.c_str(), p.description.c_str(), p.at_bound ? " [at bound]" : "",
                  p.poorly_determined ? " [poorly determined]" : "");
    o << line;
  }
  o << "\n";
  std::snprintf(line, sizeof line, "  %-8s %8s %13s %13s\n", "channel", "points", "rms resid", "sigma");
  o << line;
  for (const ChannelResidual& c : r.channels) {
    std::snprintf(line, sizeof line, "  %-8s %8d %13.5g %13.5g %s\n", c.channel.c_str(), c.count, c.rms, c.sigma,
                  c.sigma == 0.0 ? "(not fitted)" : c.sigma_given ? "(given)" : "(estimated)");
    o << line;
  }
  const StiffnessCurveFit& s = r.stiffness;
  if (!s.loads.empty()) {
    o << "\n  cornering stiffness per load (pure-slip curve fit at gamma = kappa = 0) and the fitted MF's\n";
    std::snprintf(line, sizeof line, "  %10s %14s %12s %14s %10s %6s\n", "fz_N", "C_Fa N/rad", "std error",
                  "MF C_Fa N/rad", "peak_N", "points");
    o << line;
    for (const StiffnessAtLoad& l : s.loads) {
      std::snprintf(line, sizeof line, "  %10.1f %14.6g %12.4g %14.6g %10.5g %6d\n", l.fz_N, l.cornering_stiffness_N_per_rad,
                    l.std_error_N_per_rad, l.mf_cornering_stiffness_N_per_rad, l.peak_fy_N, l.count);
      o << line;
    }
    if (s.fitted) {
      o << "  similarity curve C_Fa(Fz) = c1 sin(2 atan(Fz / c2)): c1 = " << fmt("%.6g", s.c1_N_per_rad) << " +- "
        << fmt("%.3g", s.c1_std_error) << " N/rad, c2 = " << fmt("%.6g", s.c2_N) << " +- " << fmt("%.3g", s.c2_std_error)
        << " N, reduced chi^2 " << fmt("%.3g", s.reduced_chi2) << " (" << s.termination << ")\n";
    }
  }
  for (const std::string& n : r.notes) o << "  note: " << n << "\n";
  for (const std::string& p : r.problems) o << "  PROBLEM: " << p << "\n";
  if (!r.problems.empty()) o << "  the fitted coefficients are not usable\n";
  return o.str();
}

}  // namespace deckhand::tire_fit
