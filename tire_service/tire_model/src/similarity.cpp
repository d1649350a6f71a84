// Similarity Method steady-state model: see similarity.hpp for the equations and sources.
#include "deckhand/tire_model/similarity.hpp"
#include "deckhand/numeric/constants.hpp"
#include "deckhand/numeric/require.hpp"
#include "deckhand/numeric/smooth.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace deckhand::tire_model {
namespace similarity {
namespace {

using numeric::kPi;
constexpr double kRollingRadiusDeflectionFraction = 1.0 / 3.0;  // re = r0 - delta/3 (Pacejka 2006 sec. 9.2, typical)
constexpr double kMaxDeflectionFraction = 0.5;                  // deflection capped at r0/2 for re
constexpr int kPeakNewtonIterations = 60;
constexpr double kPeakNewtonTolerance = 1e-14;

void require_positive(double value, const char* field) { numeric::require_positive(value, "similarity model", field); }

double clamp_slip(double s) { return std::clamp(s, -kMaxTheoreticalSlip, kMaxTheoreticalSlip); }

double bell(double c1, double c2, double fz) { return c1 * std::sin(2.0 * std::atan(fz / c2)); }

// Load ratio of C_Falpha (and C_Fgamma): C(Fz) / C(Fz0).
double cornering_ratio(const Parameters& par, double fz, bool load_sensitivity) {
  if (!load_sensitivity || par.bell_c1_N_per_rad <= 0.0 || par.bell_c2_N <= 0.0) return fz / par.fz0_N;
  return bell(par.bell_c1_N_per_rad, par.bell_c2_N, fz) / bell(par.bell_c1_N_per_rad, par.bell_c2_N, par.fz0_N);
}

// C1-continuous rolling-direction factor: +1 / -1 beyond the blend speed, cubic in between.
double rolling_direction(double vcx) { return numeric::smooth_sign(vcx, kRollingBlendSpeed_mps); }

// Slip u = B s at which C atan(u (1-E) + E atan(u)) = pi/2 (the peak), or -1 if the curve has no
// interior peak (C <= 1 or E >= 1). Newton on a monotone function (E < 1).
double nominal_peak_slip(const MagicCurve& c) {
  if (c.C <= 1.0 || c.E >= 1.0 || c.B <= 0.0) return -1.0;
  const double y = std::tan(0.5 * kPi / c.C);
  double u = y;
  for (int i = 0; i < kPeakNewtonIterations; ++i) {
    const double g = (1.0 - c.E) * u + c.E * std::atan(u) - y;
    const double dg = (1.0 - c.E) + c.E / (1.0 + u * u);
    const double step = g / dg;
    u -= step;
    if (std::abs(step) <= kPeakNewtonTolerance * (1.0 + std::abs(u))) break;
  }
  return u / c.B;
}

class SimilarityModel final : public SteadyStateModel {
 public:
  explicit SimilarityModel(const Parameters& par) : par_(par) {}

  std::string_view name() const override { return "similarity"; }

  ForceMoment evaluate(const SlipInputs& in, const SteadyStateOptions& opt) const override {
    const double fz = std::max(in.fz_N, 0.0);
    const double mu = std::max(in.mu, 0.0);
    const bool ls = opt.load_sensitivity;
    // Turn slip = path curvature of the yaw rate alone: phi less the camber spin Omega sin(gamma) / Vcx
    // it contains (tire_types.hpp), Omega / Vcx = (1 + kappa sgn(Vcx)) / re; camber acts once, through
    // sh_gamma (as the MF's phi_t, magic_formula.hpp).
    const double phi =
        opt.turn_slip ? in.phi_per_m - (1.0 + in.kappa * (in.vcx_mps < 0.0 ? -1.0 : 1.0)) * std::sin(in.gamma_rad) /
                                           effective_rolling_radius_m(fz)
                      : 0.0;

    const double r_f = mu * fz / (par_.mu0 * par_.fz0_N);               // force ratio
    const double q_phi = par_.turn_peak_q * par_.r0_m * phi;
    const double zeta = 1.0 / std::sqrt(1.0 + q_phi * q_phi);          // cos(atan(q r0 |phi|))
    const double r_fy = r_f * zeta;
    const double lambda_x = slip_stiffness_ratio(fz, ls) / std::max(r_f, kMinForceRatio);
    const double lambda_y = cornering_ratio(par_, fz, ls) / std::max(r_fy, kMinForceRatio);
    const double r_t = ls ? std::sqrt(fz / par_.fz0_N) : 1.0;           // trail ~ contact length

    // Equivalent slip shifts (rad) of camber and turn slip, load independent.
    const double sh_gamma = par_.camber_stiffness0_N_per_rad / par_.cornering_stiffness0_N_per_rad * in.gamma_rad;
    const double sh_phi = par_.turn_slip_stiffness_N_m / par_.cornering_stiffness0_N_per_rad * phi;

    const double one_plus_kappa = std::max(1.0 + in.kappa, kMinOnePlusKappa);
    const double tan_alpha = clamp_slip(std::tan(in.alpha_rad));
    const double sx = clamp_slip(in.kappa / one_plus_kappa);
    const double sy = clamp_slip((tan_alpha + sh_gamma + sh_phi) / one_plus_kappa);
    const double s = std::hypot(sx, sy);

    ForceMoment out;
    double trail_m = par_.trail_Dt_m * r_t;
    if (s > 0.0) {
      out.fx_N = r_f * par_.fx0.value(lambda_x * s) * (sx / s);
      out.fy_N = r_fy * par_.fy0.value(lambda_y * s) * (sy / s);
      trail_m = r_t * nominal_trail_m(par_, lambda_y * s);
    }
    out.mz_Nm = -rolling_direction(in.vcx_mps) * trail_m * out.fy_N + r_f * r_t * par_.residual_torque_Nm +
                par_.fx_moment_arm_m * out.fx_N;
    if (opt.turn_slip) {
      const double d = in.vcx_mps >= 0.0 ? 1.0 : -1.0;
      const double x = par_.spin_moment_shape_q * par_.r0_m * phi * d;
      out.mz_Nm += par_.spin_moment_saturation_Nm * r_f * x / std::sqrt(1.0 + x * x);  // sin(atan(x))
    }
    return out;
  }

  // Pure-slip curves: evaluate() with the other slip, camber and turn slip zero (the slip vector
  // lies on one axis, so the curve value is the nominal curve at the scaled slip; curves are odd).
  double pure_lateral_force_at_tangent_N(double tan_alpha, double fz_N, double mu, double /*vcx_mps*/,
                                         const SteadyStateOptions& opt) const override {
    const double fz = std::max(fz_N, 0.0);
    const double r_f = std::max(mu, 0.0) * fz / (par_.mu0 * par_.fz0_N);
    const double lambda_y = cornering_ratio(par_, fz, opt.load_sensitivity) / std::max(r_f, kMinForceRatio);
    return r_f * par_.fy0.value(lambda_y * clamp_slip(tan_alpha));
  }
  double pure_longitudinal_force_N(double kappa, double fz_N, double mu, double /*vcx_mps*/,
                                   const SteadyStateOptions& opt) const override {
    const double fz = std::max(fz_N, 0.0);
    const double r_f = std::max(mu, 0.0) * fz / (par_.mu0 * par_.fz0_N);
    const double lambda_x = slip_stiffness_ratio(fz, opt.load_sensitivity) / std::max(r_f, kMinForceRatio);
    const double sx = clamp_slip(kappa / std::max(1.0 + kappa, kMinOnePlusKappa));
    return r_f * par_.fx0.value(lambda_x * sx);
  }

  SlipCharacteristics characteristics(double fz_N, double mu, const SteadyStateOptions& opt) const override {
    const double fz = std::max(fz_N, 0.0);
    const bool ls = opt.load_sensitivity;
    SlipCharacteristics c;
    c.cornering_stiffness_N_per_rad = cornering_stiffness_N_per_rad(par_, fz, ls);
    c.slip_stiffness_N = slip_stiffness_N(par_, fz, ls);
    c.camber_stiffness_N_per_rad = par_.camber_stiffness0_N_per_rad * cornering_ratio(par_, fz, ls);
    const double r_f = std::max(mu, 0.0) * fz / (par_.mu0 * par_.fz0_N);
    if (!(r_f > 0.0)) return c;
    const double lambda_y = cornering_ratio(par_, fz, ls) / r_f;
    const double lambda_x = slip_stiffness_ratio(fz, ls) / r_f;

    const double sy_peak = nominal_peak_slip(par_.fy0);
    if (sy_peak > 0.0) {
      c.peak_fy_N = r_f * par_.fy0.D;
      c.peak_alpha_rad = std::atan(sy_peak / lambda_y);
    } else {  // monotone curve: supremum at alpha -> 90 deg
      c.peak_alpha_rad = 0.5 * kPi;
      c.peak_fy_N = std::abs(r_f * par_.fy0.value(lambda_y * kMaxTheoreticalSlip));
    }
    const double sx_peak = nominal_peak_slip(par_.fx0);
    const double sx_at_peak = sx_peak > 0.0 ? sx_peak / lambda_x : 1.0;
    if (sx_at_peak < 1.0) {  // sigma_x = kappa / (1 + kappa) < 1 for finite kappa > 0
      c.peak_fx_N = r_f * par_.fx0.D;
      c.peak_kappa = sx_at_peak / (1.0 - sx_at_peak);
    } else {  // not reached for finite kappa: supremum at kappa -> infinity (sigma_x -> 1)
      c.peak_fx_N = std::abs(r_f * par_.fx0.value(lambda_x));
      c.peak_kappa = 1.0 / kMinOnePlusKappa - 1.0;
    }
    return c;
  }

  double effective_rolling_radius_m(double fz_N) const override {
    if (par_.vertical_stiffness_N_per_m <= 0.0) return par_.r0_m;
    const double deflection = std::clamp(fz_N / par_.vertical_stiffness_N_per_m, 0.0, kMaxDeflectionFraction * par_.r0_m);
    return par_.r0_m - kRollingRadiusDeflectionFraction * deflection;
  }

  double nominal_load_N() const override { return par_.fz0_N; }

 private:
  double slip_stiffness_ratio(double fz, bool ls) const {
    return slip_stiffness_N(par_, fz, ls) / par_.slip_stiffness0_N;
  }

  Parameters par_;
};

}  // namespace

double MagicCurve::value(double s) const {
  const double bs = B * s;
  return D * std::sin(C * std::atan(bs - E * (bs - std::atan(bs))));
}

Parameters parameters_from(const TireProperties& p) {
  require_positive(p.nominal_load_N, "nominal_load_N");
  require_positive(p.reference_mu, "reference_mu");
  require_positive(p.unloaded_radius_m, "unloaded_radius_m");
  require_positive(p.lateral.cornering_stiffness_N_per_rad, "lateral.cornering_stiffness_N_per_rad");
  require_positive(p.lateral.shape_C, "lateral.shape_C");
  require_positive(p.longitudinal.slip_stiffness_N, "longitudinal.slip_stiffness_N");
  require_positive(p.longitudinal.shape_C, "longitudinal.shape_C");

  Parameters par;
  par.fz0_N = p.nominal_load_N;
  par.mu0 = p.reference_mu;
  par.r0_m = p.unloaded_radius_m;
  par.vertical_stiffness_N_per_m = p.vertical_stiffness_N_per_m;
  const double d0 = par.mu0 * par.fz0_N;
  par.fy0 = MagicCurve{p.lateral.cornering_stiffness_N_per_rad / (p.lateral.shape_C * d0), p.lateral.shape_C, d0,
                       p.lateral.curvature_E};
  par.fx0 = MagicCurve{p.longitudinal.slip_stiffness_N / (p.longitudinal.shape_C * d0), p.longitudinal.shape_C, d0,
                       p.longitudinal.curvature_E};
  par.cornering_stiffness0_N_per_rad = p.lateral.cornering_stiffness_N_per_rad;
  par.slip_stiffness0_N = p.longitudinal.slip_stiffness_N;
  par.camber_stiffness0_N_per_rad = p.lateral.camber_stiffness_N_per_rad;
  par.trail_Dt_m = p.aligning.trail_at_zero_slip_m;
  par.trail_Ct = p.aligning.trail_shape_Ct;
  par.trail_Bt = p.aligning.trail_Bt_per_rad;
  par.trail_Et = p.aligning.trail_Et;
  par.residual_torque_Nm = p.aligning.residual_torque_Nm;
  par.fx_moment_arm_m = p.aligning.fx_moment_arm_m;
  par.bell_c1_N_per_rad = p.load_sensitivity.c1_N_per_rad;
  par.bell_c2_N = p.load_sensitivity.c2_N;
  par.turn_peak_q = p.turn_slip.lateral_peak_reduction_q;
  par.turn_slip_stiffness_N_m = p.turn_slip.turn_slip_stiffness_N_m;
  par.spin_moment_saturation_Nm = p.turn_slip.spin_moment_saturation_Nm;
  par.spin_moment_shape_q = p.turn_slip.spin_moment_shape_q;
  return par;
}

double nominal_trail_m(const Parameters& par, double s) {
  const double bs = par.trail_Bt * s;
  return par.trail_Dt_m * std::cos(par.trail_Ct * std::atan(bs - par.trail_Et * (bs - std::atan(bs))));
}

double cornering_stiffness_N_per_rad(const Parameters& par, double fz_N, bool load_sensitivity) {
  return par.cornering_stiffness0_N_per_rad * cornering_ratio(par, std::max(fz_N, 0.0), load_sensitivity);
}

double slip_stiffness_N(const Parameters& par, double fz_N, bool /*load_sensitivity*/) {
  // Proportional to Fz with and without load sensitivity (see similarity.hpp).
  return par.slip_stiffness0_N * std::max(fz_N, 0.0) / par.fz0_N;
}

}  // namespace similarity

std::unique_ptr<SteadyStateModel> make_similarity_model(const TireData& data) {
  return std::make_unique<similarity::SimilarityModel>(similarity::parameters_from(data.properties));
}

}  // namespace deckhand::tire_model
