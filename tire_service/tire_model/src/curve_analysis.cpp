#include "deckhand/tire_model/curve_analysis.hpp"
#include "deckhand/numeric/constants.hpp"

#include <cmath>

namespace deckhand::tire_model {
namespace {

constexpr double kStiffnessStep = 1e-5;   // slip step for central differences (rad or -)
constexpr int kScanPoints = 180;          // coarse scan of the pure-slip curve
constexpr int kGoldenIterations = 60;

template <class F>
void find_peak(F&& f, double max_slip, double& peak_value, double& peak_slip) {
  double best = 0.0, best_s = 0.0;
  for (int i = 1; i <= kScanPoints; ++i) {
    const double s = max_slip * i / kScanPoints;
    const double v = std::abs(f(s));
    if (v > best) {
      best = v;
      best_s = s;
    }
  }
  const double h = max_slip / kScanPoints;
  double a = std::max(best_s - h, 0.0), b = std::min(best_s + h, max_slip);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < kGoldenIterations; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (std::abs(f(c)) > std::abs(f(d))) b = d; else a = c;
  }
  const double s = 0.5 * (a + b);
  peak_value = std::max(best, std::abs(f(s)));
  peak_slip = std::abs(f(s)) >= best ? s : best_s;
}

}  // namespace

SlipCharacteristics numeric_characteristics(const SteadyStateModel& model, double fz_N, double mu,
                                            const SteadyStateOptions& opt) {
  SlipInputs in;
  in.fz_N = fz_N;
  in.mu = mu;
  auto fy = [&](double alpha) {
    SlipInputs s = in;
    s.alpha_rad = alpha;
    return model.evaluate(s, opt).fy_N;
  };
  auto fx = [&](double kappa) {
    SlipInputs s = in;
    s.kappa = kappa;
    return model.evaluate(s, opt).fx_N;
  };
  auto fy_gamma = [&](double gamma) {
    SlipInputs s = in;
    s.gamma_rad = gamma;
    return model.evaluate(s, opt).fy_N;
  };
  SlipCharacteristics c;
  const double h = kStiffnessStep;
  c.cornering_stiffness_N_per_rad = (fy(h) - fy(-h)) / (2 * h);
  c.slip_stiffness_N = (fx(h) - fx(-h)) / (2 * h);
  c.camber_stiffness_N_per_rad = (fy_gamma(h) - fy_gamma(-h)) / (2 * h);
  find_peak(fy, numeric::kHalfPi * 0.999, c.peak_fy_N, c.peak_alpha_rad);
  find_peak(fx, 1.0, c.peak_fx_N, c.peak_kappa);
  return c;
}

double pneumatic_trail_at_zero_slip_m(const SteadyStateModel& model, double fz_N, double mu,
                                      const SteadyStateOptions& opt) {
  SlipInputs s;
  s.fz_N = fz_N;
  s.mu = mu;
  s.alpha_rad = 1e-4;
  const ForceMoment fm = model.evaluate(s, opt);
  return fm.fy_N != 0.0 ? -fm.mz_Nm / fm.fy_N : 0.0;
}

}  // namespace deckhand::tire_model
