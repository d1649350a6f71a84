// Fitting Magic Formula 6.1 coefficients (and the Similarity Method's cornering-stiffness
// load curve) to tire-rig data with Ceres Solver (Levenberg-Marquardt, bounded).
//
// Problem: minimise 1/2 sum_i sum_ch ((y_ch,i - model_ch(x_i; p)) / sigma_ch)^2 over the free
// MF coefficients p, for the measured channels ch in {Fx, Fy, Mz}. The model is the project's
// Magic Formula (make_magic_formula_model), evaluated with combined slip, load sensitivity and
// (if any phi != 0) turn slip; the Jacobian is by central differences (Ceres numeric diff),
// since the model class is not templated for automatic differentiation.
// Stages (each a bounded Ceres solve from the previous one's result): Fy with the lateral
// coefficients, Fx with the longitudinal ones, Mz with the aligning ones (lateral held), then
// one joint solve of all free coefficients against all channels, whose Jacobian gives the
// covariance (pseudo-inverse by SVD of the column-scaled Jacobian).
// Identifiability: with the automatic free set, a coefficient the data cannot determine (a zero
// Jacobian column, or an (almost) exactly collinear combination, e.g. PKX2 with PKX3 when PKX2 ~ 0,
// since d/dPKX3 = (PKX1 + PKX2 dfz) d/dPKX2) is dropped with a note and the joint solve redone;
// with a named set, such coefficients are marked poorly determined (std error NaN).
// Noise: sigma_ch from FitOptions when known; otherwise each channel's sigma is estimated as
// the RMS residual of its staged fit (sqrt(SSR / (n - p_stage))) and the covariance is
// scaled by the joint fit's reduced chi^2 (standard errors "from the residual").
// Similarity stiffness curve: at each load, a pure-slip Magic Formula
// Fy = D sin(C atan(B x - E (B x - atan(B x)))) + Sv, x = alpha + Sh, is fitted to the Fy
// points with gamma = kappa = phi = 0 (Ceres auto-diff) giving C_Falpha = B C D with its
// standard error; then C_Falpha(Fz) = c1 sin(2 atan(Fz / c2)) (docs/physics.md 4.2) is fitted to
// those per-load stiffnesses, weighted by 1 / their standard error.
// Signs: the .tir convention (ISO-W, PKY1 < 0) of MagicFormulaCoefficients; the rig data are in
// the project's wheel frame (tire_types.hpp); the model maps between them.
#pragma once

#include <string>
#include <vector>

#include "deckhand/tire_fit/rig_data.hpp"
#include "deckhand/tire_model/tire_data.hpp"

namespace deckhand::tire_fit {

struct FitOptions {
  // Start values, and every coefficient that is not fitted (dimensions, transient, combined
  // slip, turn slip, scaling factors). Must hold a usable Magic Formula (FNOMIN > 0,
  // UNLOADED_RADIUS > 0), e.g. load_tire_data("data/tires/airtrac_600_6.yaml").
  tire_model::TireData start;
  // Rescale the start's PDY1, PKY1, PDX1, PKX1 and QDZ1 so its peak, stiffness and trail at the
  // data's load nearest FNOMIN match estimates taken from the data (robust start).
  bool initial_estimates_from_data = true;
  double mu = 0.0;                    // rig surface friction given to the model; 0: start.mf.reference_mu
  // Measurement noise (one standard deviation). 0: unknown, estimated from the residual.
  double fx_sigma_N = 0.0;
  double fy_sigma_N = 0.0;
  double mz_sigma_Nm = 0.0;
  // Coefficients to fit (MF 6.1 names, see fittable_parameter_names()). Empty: chosen from the
  // data content (which channels are measured, how many loads, whether there is camber and
  // longitudinal slip); PKY4 stays fixed unless named here.
  std::vector<std::string> free_parameters;
  bool fit_stiffness_curve = true;    // the similarity C_Falpha(Fz) curve (needs >= 2 loads)
  int max_iterations = 200;           // per Ceres solve
};

struct FittedParameter {
  std::string name;          // MF 6.1 name, e.g. "PKY1"
  std::string unit;          // "-" when dimensionless
  std::string description;
  double start = 0.0;        // value the joint solve started from
  double value = 0.0;
  double std_error = 0.0;    // NaN if the covariance could not be computed, or poorly determined
  bool at_bound = false;     // a bound is active: the standard error is not meaningful
  bool poorly_determined = false;   // in a direction the data do not fix (pseudo-inverse covariance)
};

struct ChannelResidual {
  std::string channel;       // "fx_N", "fy_N", "mz_Nm"
  int count = 0;             // measured points fitted
  double rms = 0.0;          // RMS of (measured - fitted), channel unit
  double sigma = 0.0;        // noise sigma used for the weights (given or estimated)
  bool sigma_given = false;
};

struct StiffnessAtLoad {
  double fz_N = 0.0;
  double cornering_stiffness_N_per_rad = 0.0;    // B C D of the per-load fit (project sign: > 0)
  double std_error_N_per_rad = 0.0;
  double peak_fy_N = 0.0;                        // D + |Sv| of the per-load fit
  int count = 0;                                 // Fy points at this load (gamma = kappa = phi = 0)
  double mf_cornering_stiffness_N_per_rad = 0.0; // the fitted MF's dFy/dalpha at this load, for comparison
};

struct StiffnessCurveFit {
  bool fitted = false;       // false with fewer than 2 loads (or when disabled)
  double c1_N_per_rad = 0.0, c1_std_error = 0.0;
  double c2_N = 0.0, c2_std_error = 0.0;
  double reduced_chi2 = 0.0; // of the weighted curve fit (dof = loads - 2; 0 when dof = 0)
  std::vector<StiffnessAtLoad> loads;
  std::string termination;
};

struct FitReport {
  std::string source;                    // rig data source
  tire_model::TireData fitted;           // start with the fitted coefficients set (write it as .tir)
  std::vector<FittedParameter> parameters;
  std::vector<ChannelResidual> channels;
  int residual_count = 0;
  double initial_cost = 0.0;             // Ceres cost 1/2 sum r^2 (weighted) of the joint solve
  double final_cost = 0.0;
  double reduced_chi2 = 0.0;             // 2 final_cost / (n - p)
  int iterations = 0;                    // all solves
  std::string termination;               // of the joint solve, e.g. "CONVERGENCE"
  bool converged = false;
  bool covariance_ok = false;
  bool noise_given = false;              // all fitted channels had a given sigma
  StiffnessCurveFit stiffness;
  std::vector<std::string> notes;        // warnings (e.g. a parameter at its bound, rank deficiency)
  // Why the fitted coefficients must not be used (empty: they may): the joint solve did not
  // end in CONVERGENCE (FAILURE, NO_CONVERGENCE), a fitted value, standard error or the
  // reduced chi^2 is not finite, the covariance could not be computed, or a named
  // coefficient is poorly determined (an ill-conditioned fit).
  std::vector<std::string> problems;
  bool usable() const { return problems.empty(); }
};

// Names accepted in FitOptions::free_parameters.
std::vector<std::string> fittable_parameter_names();

// Fits; throws std::invalid_argument for unusable data or options (no points, more than
// 100000 points, a start without FNOMIN, an unknown parameter name, fewer points than
// parameters). A fit that ran but must not be trusted returns with FitReport::problems
// filled (callers must check usable()).
FitReport fit_magic_formula(const RigData& data, const FitOptions& options);

// Text report: summary, a table (parameter, value, std error, start, unit), the channel RMS,
// the stiffness curve, notes and problems.
std::string format_fit_report(const FitReport& report);

}  // namespace deckhand::tire_fit
