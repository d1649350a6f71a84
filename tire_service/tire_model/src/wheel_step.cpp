#include "deckhand/tire_model/wheel_step.hpp"

#include <algorithm>
#include <cmath>

#include "deckhand/tire_model/ply_steer_conicity.hpp"
#include "deckhand/tire_model/rolling_resistance.hpp"

namespace deckhand::tire_model {
namespace {

// Central-difference steps of the sensitivity. Not smaller: the transient model inverts its
// curves to 1e-4 of the peak deflection, so a force difference carries a few newtons of
// inversion noise; over +-1 mm/s a 1.5e5 N s/m damping moves the force by 300 N (1 % noise).
// Not larger: the linearisation must hold over the change of the kinematics in one frame
// (mm/s at claw speeds), and the elasto-plastic loading switch is 0.5 mm/s wide.
constexpr double kSensitivitySpeedStep_mps = 1e-3;
constexpr double kSensitivityYawRateStep_radps = 1e-3;

}  // namespace

WheelTire make_wheel_tire(const TireData& data, const SteadyStateModel* steady, const TransientTireModel* transient) {
  WheelTire w;
  w.steady = steady;
  w.transient = transient;
  const TireProperties& p = data.properties;
  w.rolling_resistance_coeff = p.longitudinal.rolling_resistance_coeff;
  w.ply_steer_rad = p.effects.ply_steer_rad;
  w.conicity_force_per_Fz = p.effects.conicity_force_per_Fz;
  w.carcass_stiffness_x_N_per_m = p.longitudinal.carcass_stiffness_N_per_m;
  w.carcass_stiffness_y_N_per_m = p.lateral.carcass_stiffness_N_per_m;
  return w;
}

SlipInputs kinematic_slips(const ContactKinematics& k, double rolling_radius_m) {
  const double denom = std::sqrt(k.vcx_mps * k.vcx_mps + kSteadySlipSpeed_mps * kSteadySlipSpeed_mps);
  const double vr = rolling_radius_m * k.spin_radps;
  SlipInputs s;
  // The locked wheel is the limit: kappa = -1 rolling forward, +1 rolling backward (kappa is
  // -Vsx/|Vcx|, and a locked wheel has Vsx = Vcx). Beyond it the wheel turns against its travel,
  // which the curves' sliding ends cover; driving the other way (|kappa| > 1) is not clamped.
  const double kappa = -(k.vcx_mps - vr) / denom;
  s.kappa = k.vcx_mps < 0.0 ? std::min(kappa, 1.0) : std::max(kappa, -1.0);
  s.alpha_rad = std::atan2(-k.vcy_mps, denom);
  s.gamma_rad = k.gamma_rad;
  const double omega_z = k.yaw_rate_radps - k.spin_radps * std::sin(k.gamma_rad);
  s.phi_per_m = -omega_z * k.vcx_mps / (denom * denom);
  s.fz_N = k.fz_N;
  s.mu = k.mu;
  s.vcx_mps = k.vcx_mps;
  return s;
}

ForceMoment steady_tire_force(const WheelTire& tire, const ContactKinematics& k, const TransientOptions& opt,
                              double& rolling_resistance_N) {
  const double re = tire.steady->effective_rolling_radius_m(k.fz_N);
  SlipInputs s = kinematic_slips(k, re);
  if (opt.ply_steer_conicity) s.alpha_rad = slip_angle_with_ply_steer_rad(s.alpha_rad, tire.ply_steer_rad, k.vcx_mps);
  ForceMoment f = tire.steady->evaluate(s, opt.steady);
  if (opt.ply_steer_conicity) f.fy_N += conicity_force_N(tire.conicity_force_per_Fz, k.fz_N);
  rolling_resistance_N =
      opt.rolling_resistance ? tire_model::rolling_resistance_N(tire.rolling_resistance_coeff, k.fz_N, re * k.spin_radps)
                             : 0.0;
  f.fx_N += rolling_resistance_N;
  return f;
}

namespace {

// The step without sensitivity: the force at the end of the frame, state advanced.
// cache: the load characteristics shared by the step and its sensitivity probes (same Fz, mu).
void plain_step(const WheelTire& tire, TransientState& state, const ContactKinematics& kin,
                const TransientOptions& opt, double dt_s, WheelAnswer& a, LoadCharacteristicsCache& cache) {
  if (tire.transient != nullptr) {
    TransientOutput out;
    tire.transient->advance(state, kin, opt, dt_s, out, cache);
    a.force = out.force;
    a.rolling_resistance_N = out.rolling_resistance_N;
    a.deflection_x_m = state.u_m();
    a.deflection_y_m = state.v_m();
    a.kappa_transient = out.kappa_transient;
    a.alpha_transient_rad = out.alpha_transient_rad;
    a.state = state;
  } else {
    a.force = steady_tire_force(tire, kin, opt, a.rolling_resistance_N);
    // Equivalent deflections of the carcass springs carrying the steady force.
    a.deflection_x_m = a.force.fx_N / tire.carcass_stiffness_x_N_per_m;
    a.deflection_y_m = a.force.fy_N / tire.carcass_stiffness_y_N_per_m;
    const double re = tire.steady->effective_rolling_radius_m(kin.fz_N);
    const SlipInputs s = kinematic_slips(kin, re);
    a.kappa_transient = s.kappa;
    a.alpha_transient_rad = s.alpha_rad;
    a.state = TransientState{};
  }
}

}  // namespace

WheelAnswer step_wheel(const WheelTire& tire, TransientState& state, const ContactKinematics& kin,
                       const TransientOptions& opt, double dt_s, bool with_sensitivity) {
  WheelAnswer answer;
  const TransientState start = state;
  LoadCharacteristicsCache cache;
  plain_step(tire, state, kin, opt, dt_s, answer, cache);
  if (!with_sensitivity) return answer;

  const double re = std::max(tire.steady->effective_rolling_radius_m(kin.fz_N), 1e-3);
  const std::array<double, kNumSensitivityInputs> h = {kSensitivitySpeedStep_mps, kSensitivitySpeedStep_mps,
                                                       kSensitivitySpeedStep_mps / re,
                                                       kSensitivityYawRateStep_radps};
  for (int j = 0; j < kNumSensitivityInputs; ++j) {
    std::array<ForceMoment, 2> f{};
    for (int side = 0; side < 2; ++side) {
      ContactKinematics k = kin;
      const double dk = side == 0 ? h[static_cast<std::size_t>(j)] : -h[static_cast<std::size_t>(j)];
      switch (j) {
        case kSensVcx: k.vcx_mps += dk; break;
        case kSensVcy: k.vcy_mps += dk; break;
        case kSensSpin: k.spin_radps += dk; break;
        default: k.yaw_rate_radps += dk; break;
      }
      TransientState s = start;
      WheelAnswer probe;
      plain_step(tire, s, k, opt, dt_s, probe, cache);
      f[static_cast<std::size_t>(side)] = probe.force;
    }
    const double inv = 0.5 / h[static_cast<std::size_t>(j)];
    answer.sensitivity.at(kSensFx, j) = (f[0].fx_N - f[1].fx_N) * inv;
    answer.sensitivity.at(kSensFy, j) = (f[0].fy_N - f[1].fy_N) * inv;
    answer.sensitivity.at(kSensMz, j) = (f[0].mz_Nm - f[1].mz_Nm) * inv;
  }
  return answer;
}

}  // namespace deckhand::tire_model
