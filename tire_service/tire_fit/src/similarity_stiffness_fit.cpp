#include "similarity_stiffness_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "fit_solver.hpp"
#include "identifiability.hpp"

namespace deckhand::tire_fit::detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Small-slip window for the linear start estimates: the innermost fifth of the sweep.
constexpr double kSmallSlipFraction = 0.2;
// Starting shape of the per-load pure-slip curve (a typical tire: Pacejka 2012, table 4.2).
constexpr double kStartShapeC = 1.3;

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

}  // namespace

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

}  // namespace deckhand::tire_fit::detail
