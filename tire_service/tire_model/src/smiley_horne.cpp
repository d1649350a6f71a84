// Smiley & Horne steady-state model: see smiley_horne.hpp for the relations and their status.
#include "deckhand/tire_model/smiley_horne.hpp"
#include "deckhand/numeric/constants.hpp"
#include "deckhand/numeric/require.hpp"
#include "deckhand/numeric/smooth.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace deckhand::tire_model {
namespace {

using namespace smiley_horne;

using numeric::kPi;

void require_positive(double value, const char* field) { numeric::require_positive(value, "smiley_horne model", field); }

void validate(const TireProperties& p) {
  require_positive(p.unloaded_radius_m, "unloaded_radius_m");
  require_positive(p.width_m, "width_m");
  require_positive(p.inflation_pressure_Pa, "inflation_pressure_Pa");
  require_positive(p.vertical_stiffness_N_per_m, "vertical_stiffness_N_per_m");
  require_positive(p.nominal_load_N, "nominal_load_N");
  require_positive(p.longitudinal.slip_stiffness_N, "longitudinal.slip_stiffness_N");
}

// The relations of smiley_horne.hpp; p already validated.
SmileyHorneDerived derive(const TireProperties& p, double fz_N) {
  const double d = 2.0 * p.unloaded_radius_m;
  const double w = p.width_m;
  SmileyHorneDerived r;
  r.deflection_m = std::clamp(fz_N / p.vertical_stiffness_N_per_m, 0.0, kMaxDeflectionPerDiameter * d);
  const double dd = r.deflection_m / d;
  const double dw = r.deflection_m / w;
  r.footprint_half_length_m = 0.5 * kFootprintLengthCoeff * d * std::sqrt(std::max(dd - dd * dd, 0.0));
  r.relaxation_length_m = std::max(w * (kRelaxationIntercept - kRelaxationSlope * dw), r.footprint_half_length_m);
  r.cornering_power_N_per_rad = kCorneringPowerCoefficient_per_rad * p.inflation_pressure_Pa * w * w *
                                std::max(dw - kCorneringPowerQuadratic * dw * dw, 0.0);
  r.lateral_spring_constant_N_per_m =
      r.relaxation_length_m > 0.0 ? r.cornering_power_N_per_rad / r.relaxation_length_m : 0.0;
  r.pneumatic_caster_m = kCasterPerHalfLength * r.footprint_half_length_m;
  return r;
}

double rolling_direction(double vcx) { return numeric::smooth_sign(vcx, kRollingBlendSpeed_mps); }

class SmileyHorneModel final : public SteadyStateModel {
 public:
  explicit SmileyHorneModel(const TireProperties& p)
      : p_(p), at_fz0_(derive(p, p.nominal_load_N)) {}

  std::string_view name() const override { return "smiley_horne"; }

  ForceMoment evaluate(const SlipInputs& in, const SteadyStateOptions& opt) const override {
    const double fz = std::max(in.fz_N, 0.0);
    const double limit = std::max(in.mu, 0.0) * fz;
    const Linear lin = linear(fz, opt.load_sensitivity);
    ForceMoment out;
    if (!(limit > 0.0)) return out;
    const double fx_lin = lin.slip_stiffness_N * in.kappa;
    const double fy_lin = lin.cornering_power_N_per_rad * in.alpha_rad + lin.camber_stiffness_N_per_rad * in.gamma_rad;
    const double ratio = std::hypot(fx_lin, fy_lin) / limit;   // > 1: sliding
    const double scale = ratio > 1.0 ? 1.0 / ratio : 1.0;
    out.fx_N = fx_lin * scale;
    out.fy_N = fy_lin * scale;
    out.mz_Nm = -rolling_direction(in.vcx_mps) * lin.caster_m * out.fy_N * scale * scale;
    return out;
  }

  SlipCharacteristics characteristics(double fz_N, double mu, const SteadyStateOptions& opt) const override {
    const double fz = std::max(fz_N, 0.0);
    const double limit = std::max(mu, 0.0) * fz;
    const Linear lin = linear(fz, opt.load_sensitivity);
    SlipCharacteristics c;
    c.cornering_stiffness_N_per_rad = lin.cornering_power_N_per_rad;
    c.slip_stiffness_N = lin.slip_stiffness_N;
    c.camber_stiffness_N_per_rad = lin.camber_stiffness_N_per_rad;
    const double half_pi = 0.5 * kPi;
    // Saturation is reached at alpha = mu Fz / N (if below 90 deg) and kappa = mu Fz / C_Fkappa.
    c.peak_fy_N = std::min(limit, lin.cornering_power_N_per_rad * half_pi);
    c.peak_alpha_rad = lin.cornering_power_N_per_rad > 0.0 ? std::min(limit / lin.cornering_power_N_per_rad, half_pi) : half_pi;
    c.peak_fx_N = limit;
    c.peak_kappa = lin.slip_stiffness_N > 0.0 ? limit / lin.slip_stiffness_N : 0.0;
    return c;
  }

  double effective_rolling_radius_m(double fz_N) const override {
    return p_.unloaded_radius_m - kRollingRadiusDeflectionFraction * derive(p_, std::max(fz_N, 0.0)).deflection_m;
  }

  double nominal_load_N() const override { return p_.nominal_load_N; }

 private:
  struct Linear {
    double cornering_power_N_per_rad;
    double camber_stiffness_N_per_rad;
    double slip_stiffness_N;
    double caster_m;
  };

  // Linear-range coefficients at fz; without load sensitivity those at Fz0 scaled by Fz/Fz0.
  Linear linear(double fz, bool load_sensitivity) const {
    const double load_ratio = fz / p_.nominal_load_N;
    const SmileyHorneDerived r = load_sensitivity ? derive(p_, fz) : at_fz0_;
    const double n = load_sensitivity ? r.cornering_power_N_per_rad : r.cornering_power_N_per_rad * load_ratio;
    const double n0 = at_fz0_.cornering_power_N_per_rad;
    Linear l;
    l.cornering_power_N_per_rad = n;
    l.camber_stiffness_N_per_rad = n0 > 0.0 ? p_.lateral.camber_stiffness_N_per_rad * n / n0 : 0.0;
    l.slip_stiffness_N = p_.longitudinal.slip_stiffness_N * load_ratio;
    l.caster_m = r.pneumatic_caster_m;
    return l;
  }

  TireProperties p_;
  SmileyHorneDerived at_fz0_;
};

}  // namespace

SmileyHorneDerived smiley_horne_derived(const TireProperties& p, double fz_N) {
  validate(p);
  return derive(p, std::max(fz_N, 0.0));
}

std::unique_ptr<SteadyStateModel> make_smiley_horne_model(const TireData& data) {
  validate(data.properties);
  return std::make_unique<SmileyHorneModel>(data.properties);
}

}  // namespace deckhand::tire_model
