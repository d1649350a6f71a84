// Test-only fake tires: a saturating linear tire, simple enough to reason about by hand.
// Steady state: Fy = F_max tanh(C_alpha alpha / F_max), Fx likewise in kappa, F_max = mu Fz,
// Mz = -trail Fy (constant pneumatic trail). Transient: contact-point springs Fx = C_Fx u,
// Fy = C_Fy v (+ low-speed damping), du/dt = -Vsx - |Vcx| u / sigma_x, dv/dt = -Vcy - |Vcx| v / sigma_y
// (linear relaxation, sigma = C_slip / C_F), and sliding: once the spring force reaches
// F_max the deflection stops growing (the patch slides), so a scrubbed tire holds an
// elastic preload at standstill. Conventions of tire_types.hpp.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "deckhand/tire_io/tire_loader.hpp"
#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"
#include "deckhand/tire_model/transient_model.hpp"

namespace deckhand::sim_core::testing {

// The fake's parameters; fake_params_from() fills them from a data-sheet tire.
struct FakeTireParams {
  double cornering_stiffness_N_per_rad = 0.0;
  double slip_stiffness_N = 0.0;
  double carcass_y_N_per_m = 0.0;
  double carcass_x_N_per_m = 0.0;
  double trail_m = 0.0;              // constant pneumatic trail
  double radius_m = 0.0;
  double damping_Ns_per_m = 0.0;     // low-speed carcass damping
  double damping_fade_mps = 0.0;
  double nominal_load_N = 0.0;
  double rolling_resistance_coeff = 0.0;
  double spin_inertia_kgm2 = 0.0;
};

// The fake with a data-sheet tire's stiffnesses, radius, load, damping, rolling resistance
// and spin inertia; its constant trail is the tire's trail at zero slip.
inline FakeTireParams fake_params_from(const tire_model::TireProperties& t) {
  FakeTireParams p;
  p.cornering_stiffness_N_per_rad = t.lateral.cornering_stiffness_N_per_rad;
  p.slip_stiffness_N = t.longitudinal.slip_stiffness_N;
  p.carcass_y_N_per_m = t.lateral.carcass_stiffness_N_per_m;
  p.carcass_x_N_per_m = t.longitudinal.carcass_stiffness_N_per_m;
  p.trail_m = t.aligning.trail_at_zero_slip_m;
  p.radius_m = t.unloaded_radius_m;
  p.damping_Ns_per_m = t.low_speed_damping_Ns_per_m;
  p.damping_fade_mps = t.low_speed_damping_fade_mps;
  p.nominal_load_N = t.nominal_load_N;
  p.rolling_resistance_coeff = t.longitudinal.rolling_resistance_coeff;
  p.spin_inertia_kgm2 = t.wheel_spin_inertia_kgm2;
  return p;
}

class FakeSteadyTire final : public tire_model::SteadyStateModel {
 public:
  explicit FakeSteadyTire(FakeTireParams p) : p_(p) {}
  std::string_view name() const override { return "fake_linear"; }
  tire_model::ForceMoment evaluate(const tire_model::SlipInputs& in, const tire_model::SteadyStateOptions&) const override {
    const double fmax = std::max(in.mu * in.fz_N, 1e-6);
    tire_model::ForceMoment f;
    f.fy_N = fmax * std::tanh(p_.cornering_stiffness_N_per_rad * in.alpha_rad / fmax);
    f.fx_N = fmax * std::tanh(p_.slip_stiffness_N * in.kappa / fmax);
    f.mz_Nm = -p_.trail_m * f.fy_N;
    return f;
  }
  tire_model::SlipCharacteristics characteristics(double fz, double mu, const tire_model::SteadyStateOptions&) const override {
    tire_model::SlipCharacteristics c;
    c.cornering_stiffness_N_per_rad = p_.cornering_stiffness_N_per_rad;
    c.slip_stiffness_N = p_.slip_stiffness_N;
    c.peak_fy_N = mu * fz;
    c.peak_fx_N = mu * fz;
    return c;
  }
  double effective_rolling_radius_m(double) const override { return p_.radius_m; }
  double nominal_load_N() const override { return p_.nominal_load_N; }
  const FakeTireParams& params() const { return p_; }

 private:
  FakeTireParams p_;
};

class FakeTransientTire final : public tire_model::TransientTireModel {
 public:
  explicit FakeTransientTire(const FakeSteadyTire& steady) : steady_(steady) {}
  std::string_view name() const override { return "fake_linear_transient"; }
  void derivatives(const tire_model::TransientState& s, const tire_model::ContactKinematics& k,
                   const tire_model::TransientOptions& opt, tire_model::TransientState& sd,
                   tire_model::TransientOutput& out) const override {
    const FakeTireParams& p = steady_.params();
    const double fmax = std::max(k.mu * k.fz_N, 1e-6);
    const double sigma_y = p.cornering_stiffness_N_per_rad / p.carcass_y_N_per_m;
    const double sigma_x = p.slip_stiffness_N / p.carcass_x_N_per_m;
    const double vsx = k.vcx_mps - p.radius_m * k.spin_radps;
    double vd = -k.vcy_mps - std::abs(k.vcx_mps) * s.v_m() / sigma_y;
    double ud = -vsx - std::abs(k.vcx_mps) * s.u_m() / sigma_x;
    vd *= slide_factor(p.carcass_y_N_per_m * s.v_m(), vd, fmax);
    ud *= slide_factor(p.carcass_x_N_per_m * s.u_m(), ud, fmax);
    sd.x = {ud, vd, 0.0, 0.0};
    const double fade = opt.low_speed_damping ? std::exp(-std::abs(k.vcx_mps) / p.damping_fade_mps) : 0.0;
    out.force.fx_N = p.carcass_x_N_per_m * s.u_m() + fade * p.damping_Ns_per_m * ud;
    out.force.fy_N = p.carcass_y_N_per_m * s.v_m() + fade * p.damping_Ns_per_m * vd;
    out.rolling_resistance_N =
        opt.rolling_resistance ? -p.rolling_resistance_coeff * k.fz_N * std::tanh(k.vcx_mps / 0.01) : 0.0;
    out.force.fx_N += out.rolling_resistance_N;
    out.force.mz_Nm = -p.trail_m * out.force.fy_N;
  }
  void advance(tire_model::TransientState&, const tire_model::ContactKinematics&, const tire_model::TransientOptions&,
               double, tire_model::TransientOutput&, tire_model::LoadCharacteristicsCache&) const override {}
  const tire_model::SteadyStateModel& steady_state() const override { return steady_; }

 private:
  // 1 while the spring force is below the friction limit (or the rate unloads it),
  // smoothly 0 once it reaches the limit and the rate would load it further.
  static double slide_factor(double spring_force_N, double rate, double fmax) {
    if (spring_force_N * rate <= 0.0) return 1.0;
    constexpr double kSharpness = 40.0;  // transition over ~2.5 % of F_max
    return 1.0 / (1.0 + std::exp(kSharpness * (std::abs(spring_force_N) / fmax - 1.0)));
  }
  const FakeSteadyTire& steady_;
};

// TireData with what the vehicle model reads from it (spin inertia, carcass stiffnesses).
inline tire_model::TireData fake_tire_data(const FakeTireParams& p) {
  tire_model::TireData d;
  d.properties.wheel_spin_inertia_kgm2 = p.spin_inertia_kgm2;
  d.properties.unloaded_radius_m = p.radius_m;
  d.properties.nominal_load_N = p.nominal_load_N;
  d.properties.lateral.carcass_stiffness_N_per_m = p.carcass_y_N_per_m;
  d.properties.longitudinal.carcass_stiffness_N_per_m = p.carcass_x_N_per_m;
  d.properties.longitudinal.rolling_resistance_coeff = p.rolling_resistance_coeff;
  return d;
}

// Main and tail fake tires with the reference tires' data (data/tires/seahawk_main.yaml,
// seahawk_tail.yaml).
struct FakeTireSet {
  FakeTireParams main_p = fake_params_from(
      tire_io::load_tire_data(std::string(DECKHAND_SOURCE_DIR) + "/data/tires/seahawk_main.yaml").properties);
  FakeTireParams tail_p = fake_params_from(
      tire_io::load_tire_data(std::string(DECKHAND_SOURCE_DIR) + "/data/tires/seahawk_tail.yaml").properties);
  FakeSteadyTire main_steady{main_p}, tail_steady{tail_p};
  FakeTransientTire main_transient{main_steady}, tail_transient{tail_steady};
};

}  // namespace deckhand::sim_core::testing
