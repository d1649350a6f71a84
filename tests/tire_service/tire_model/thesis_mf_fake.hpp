// Test-only steady-state model: the thesis form of the Magic Formula built directly from
// TireProperties (docs/physics.md 4.1), so the transient-model tests do not depend on the MF
// engineer's implementation. D = mu Fz, B = C_F / (C D); C_Falpha(Fz) = c1 sin(2 atan(Fz/c2)),
// C_Fkappa proportional to Fz; camber thrust as a vertical shift C_Fgamma(Fz) gamma; a simple
// cosine weighting for combined slip; Mz = -t(alpha) Fy. Turn slip is ignored.
#pragma once

#include <cmath>
#include <string_view>

#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"
#include "reference_tires.hpp"

namespace deckhand::tire_model::testing {

class ThesisMfFake final : public SteadyStateModel {
 public:
  explicit ThesisMfFake(const TireProperties& p) : p_(p) {}

  std::string_view name() const override { return "thesis_mf_fake"; }

  ForceMoment evaluate(const SlipInputs& in, const SteadyStateOptions& opt) const override {
    ForceMoment fm;
    if (in.fz_N <= 0.0 || in.mu <= 0.0) return fm;
    const double d = in.mu * in.fz_N;
    const double by = cornering_stiffness(in.fz_N, opt) / (p_.lateral.shape_C * d);
    const double bx = slip_stiffness(in.fz_N) / (p_.longitudinal.shape_C * d);
    const double fy0 = mf(d, by, p_.lateral.shape_C, p_.lateral.curvature_E, in.alpha_rad) +
                       camber_stiffness(in.fz_N) * in.gamma_rad;
    const double fx0 = mf(d, bx, p_.longitudinal.shape_C, p_.longitudinal.curvature_E, in.kappa);
    const double gyk = std::cos(std::atan(kCombinedB * in.kappa));
    const double gxa = std::cos(std::atan(kCombinedB * in.alpha_rad));
    fm.fx_N = fx0 * gxa;
    fm.fy_N = fy0 * gyk;
    const double a = p_.aligning.trail_Bt_per_rad * in.alpha_rad;
    const double t = p_.aligning.trail_at_zero_slip_m * in.fz_N / p_.nominal_load_N *
                     std::cos(p_.aligning.trail_shape_Ct * std::atan(a - p_.aligning.trail_Et * (a - std::atan(a))));
    fm.mz_Nm = -t * fm.fy_N;
    return fm;
  }

  SlipCharacteristics characteristics(double fz, double mu, const SteadyStateOptions& opt) const override {
    SlipCharacteristics c;
    if (fz <= 0.0 || mu <= 0.0) return c;
    const double d = mu * fz;
    c.cornering_stiffness_N_per_rad = cornering_stiffness(fz, opt);
    c.slip_stiffness_N = slip_stiffness(fz);
    c.camber_stiffness_N_per_rad = camber_stiffness(fz);
    c.peak_fy_N = d;
    c.peak_fx_N = d;
    c.peak_alpha_rad = peak_slip(c.cornering_stiffness_N_per_rad / (p_.lateral.shape_C * d), p_.lateral.shape_C,
                                 p_.lateral.curvature_E);
    c.peak_kappa = peak_slip(c.slip_stiffness_N / (p_.longitudinal.shape_C * d), p_.longitudinal.shape_C,
                             p_.longitudinal.curvature_E);
    return c;
  }

  double effective_rolling_radius_m(double fz) const override {
    return p_.unloaded_radius_m - std::max(fz, 0.0) / p_.vertical_stiffness_N_per_m;
  }
  double nominal_load_N() const override { return p_.nominal_load_N; }

  double cornering_stiffness(double fz, const SteadyStateOptions& opt) const {
    if (!opt.load_sensitivity) return p_.lateral.cornering_stiffness_N_per_rad * fz / p_.nominal_load_N;
    return p_.load_sensitivity.c1_N_per_rad * std::sin(2.0 * std::atan(fz / p_.load_sensitivity.c2_N));
  }
  double slip_stiffness(double fz) const { return p_.longitudinal.slip_stiffness_N * fz / p_.nominal_load_N; }
  double camber_stiffness(double fz) const { return p_.lateral.camber_stiffness_N_per_rad * fz / p_.nominal_load_N; }

 private:
  static constexpr double kCombinedB = 4.0;   // combined-slip weighting slope (test model only)

  static double mf(double d, double b, double c, double e, double x) {
    const double bx = b * x;
    return d * std::sin(c * std::atan(bx - e * (bx - std::atan(bx))));
  }
  // Peak: C atan(phi) = pi/2 with phi = B x - E (B x - atan B x) increasing in x (E < 1); bisection.
  static double peak_slip(double b, double c, double e) {
    const double target = std::tan(0.5 * M_PI / c);
    double lo = 0.0, hi = 50.0 / b;
    for (int i = 0; i < 64; ++i) {   // 2^-64 of the bracket: machine precision
      const double m = 0.5 * (lo + hi), bm = b * m;
      if (bm - e * (bm - std::atan(bm)) < target) lo = m; else hi = m;
    }
    return 0.5 * (lo + hi);
  }

  TireProperties p_;
};

// The reference main-wheel tire, as loaded from data/tires/seahawk_main.yaml.
inline TireProperties seahawk_main_properties() { return reference_main_tire().properties; }

}  // namespace deckhand::tire_model::testing
