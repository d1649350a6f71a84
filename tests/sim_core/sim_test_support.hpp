// Shared helpers of the sim_core tests: the project's vehicle and scenarios run with the
// test-only fake tires (fake_tire.hpp), so vehicle-dynamics tests do not depend on a
// particular tire model.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "deckhand/sim_core/batch/batch_run.hpp"
#include "deckhand/sim_core/effects/effect_set.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/sim_core/io/vehicle_file.hpp"
#include "deckhand/tire_io/tire_loader.hpp"
#include "deckhand/tire_model/model_registry.hpp"
#include "fake_tire.hpp"

namespace deckhand::sim_core::testing {

inline std::string repo_path(const std::string& rel) { return std::string(DECKHAND_SOURCE_DIR) + "/" + rel; }

inline VehicleParams reference_vehicle() { return load_vehicle_file(repo_path("data/vehicles/seahawk_dltv.yaml")); }

inline Scenario reference_scenario(const std::string& name) {
  return load_scenario_file(repo_path("data/scenarios/" + name + ".yaml"));
}

// A tire that makes no force at all.
class NoTire final : public tire_model::SteadyStateModel {
 public:
  std::string_view name() const override { return "none"; }
  tire_model::ForceMoment evaluate(const tire_model::SlipInputs&, const tire_model::SteadyStateOptions&) const override {
    return {};
  }
  tire_model::SlipCharacteristics characteristics(double, double, const tire_model::SteadyStateOptions&) const override {
    return {};
  }
  double effective_rolling_radius_m(double) const override { return 0.3; }
  double nominal_load_N() const override { return 1.0; }
};

// The reference vehicle with no tire forces (NoTire, quasi-steady), no claw-probe spring or
// damper and no castor damper: body and fork move freely but for the effects switched on by
// effect_switches (EffectSet::apply_switches syntax). The wheels keep the main tire's spin
// inertia; the carcass stiffnesses are 1 N/m (the deflections carry no force here).
struct ForceFreeVehicle {
  explicit ForceFreeVehicle(const std::string& effect_switches) : vehicle(free_vehicle()), effects(vehicle) {
    config.transient = false;
    effects.apply_switches(effect_switches);
    effects.configure(config);
    config.main_tire.properties.wheel_spin_inertia_kgm2 =
        tire_io::load_tire_data(vehicle.main_tire_file).properties.wheel_spin_inertia_kgm2;
    config.main_tire.properties.lateral.carcass_stiffness_N_per_m = 1.0;
    config.main_tire.properties.longitudinal.carcass_stiffness_N_per_m = 1.0;
    config.tail_tire.properties = config.main_tire.properties;
    tires.steady = {&none, &none, &none};
    inputs.mu.constant = 0.9;
    model.emplace(vehicle, config, tires, inputs, /*castor_locked=*/false, &effects);
  }
  ForceFreeVehicle(const ForceFreeVehicle&) = delete;  // the model points at members
  ForceFreeVehicle& operator=(const ForceFreeVehicle&) = delete;

  VehicleParams vehicle;
  ModelConfig config;
  EffectSet effects;
  NoTire none;
  TireSet tires;
  InputSchedule inputs;
  std::optional<HelicopterModel> model;

 private:
  static VehicleParams free_vehicle() {
    VehicleParams v = reference_vehicle();
    v.claw_probe.stiffness_N_per_m = 0.0;
    v.claw_probe.damping_Ns_per_m = 0.0;
    v.castor.damping_Nms_per_rad = 0.0;
    return v;
  }
};

// Largest |value - first value| of a channel over the run.
inline double max_deviation(const RunResult& r, const std::string& channel) {
  const auto& c = r.table.column(channel);
  double m = 0.0;
  for (double value : c) m = std::max(m, std::abs(value - c.front()));
  return m;
}

// Runs a scenario with the fake saturating linear tires (transient).
inline RunResult run_with_fake_tires(const Scenario& sc, const RunOptions& opt = {}) {
  static const FakeTireSet fakes;
  const VehicleParams v = reference_vehicle();
  const PreparedRun p = prepare_run(sc, opt, v, fake_tire_data(fakes.main_p), fake_tire_data(fakes.tail_p));
  TireSet tires;
  tires.steady = {&fakes.main_steady, &fakes.main_steady, &fakes.tail_steady};
  if (p.config.transient) tires.transient = {&fakes.main_transient, &fakes.main_transient, &fakes.tail_transient};
  return run_with_tires(sc, p, tires, opt);
}

// A run with access to the model's full state and outputs at every output time (for
// quantities that are not output channels, e.g. the castor friction state). Tires: the
// registry's models named by the prepared run (real_tires) or the fake tires.
using SampleCallback = std::function<void(double t_s, const double* x, const ModelOutputs& o)>;
inline IntegrationResult trace_run(const Scenario& sc, const RunOptions& opt, bool real_tires, const VehicleParams& v,
                                   const SampleCallback& on_sample) {
  static const FakeTireSet fakes;
  const PreparedRun p = real_tires ? prepare_run(sc, opt, v, tire_io::load_tire_data(v.main_tire_file),
                                                 tire_io::load_tire_data(v.tail_tire_file))
                                   : prepare_run(sc, opt, v, fake_tire_data(fakes.main_p),
                                                 fake_tire_data(fakes.tail_p));
  TireSet tires;
  TireModels models;
  if (real_tires) {
    models = build_tire_models(p);
    tires = models.set;
  } else {
    tires.steady = {&fakes.main_steady, &fakes.main_steady, &fakes.tail_steady};
    if (p.config.transient) tires.transient = {&fakes.main_transient, &fakes.main_transient, &fakes.tail_transient};
  }
  const HelicopterModel model(p.vehicle, p.config, tires, sc.inputs, sc.castor_locked, p.effects.get());
  return integrate(model, model.initial_state(sc.initial), opt.duration_s.value_or(sc.duration_s),
                   1.0 / opt.output_rate_hz.value_or(sc.output_rate_hz), opt.integrator,
                   [&](double t, const double* x) { on_sample(t, x, model.outputs(t, x)); });
}

// Value of a channel at time t (nearest output sample).
inline double at(const RunResult& r, const std::string& channel, double t_s) {
  const auto& time = r.table.column("time_s");
  std::size_t best = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (std::abs(time[i] - t_s) < std::abs(time[best] - t_s)) best = i;
  }
  return r.table.column(channel)[best];
}

// Checks shared by the ship_motion_hold runs with any tire model: the claw spring 2 MN/m
// against m g sin 6 deg ~ 9 kN holds the body to millimetres, the tires hold the yaw, and
// with starboard down at t = 9/4 s (roll peak) the right main carries more.
inline void expect_ship_motion_hold_bounded(const RunResult& r) {
  constexpr double kMaxDrift_m = 0.02;
  constexpr double kMaxYaw_deg = 1.0;
  constexpr double kRollPeak_s = 2.25;
  EXPECT_LT(max_deviation(r, "pos_y_m"), kMaxDrift_m);
  EXPECT_LT(max_deviation(r, "heading_deg"), kMaxYaw_deg);
  EXPECT_GT(at(r, "fz_right_N", kRollPeak_s), at(r, "fz_left_N", kRollPeak_s));
}

// Checks shared by the case5_locked_tail_lateral runs: at the standstill (t 5-8 s) a preload
// remains in the probe and nothing creeps.
inline void expect_case5_preload_without_creep(const RunResult& r) {
  constexpr double kMinPreload_N = 1000.0;
  constexpr double kCreepTol_m = 1e-4;    // over 2 s of standstill
  constexpr double kPreloadDrift = 0.02;  // of the preload over the same 2 s
  const double preload = at(r, "probe_fy_N", 7.5);
  EXPECT_GT(std::abs(preload), kMinPreload_N);
  EXPECT_NEAR(at(r, "pos_y_m", 7.9), at(r, "pos_y_m", 5.9), kCreepTol_m);
  EXPECT_NEAR(at(r, "probe_fy_N", 7.9), at(r, "probe_fy_N", 5.9), kPreloadDrift * std::abs(preload));
}

// Checks shared by the case3/case4 pairs: the pause changes the path, not the end state
// (the tires relax at rest), so case4 ends as the mirror image of case3.
inline void expect_mirror_end_states(const RunResult& r3, const RunResult& r4) {
  constexpr double kHeadingTol_deg = 1.0;
  constexpr double kPosTol_m = 0.05;
  EXPECT_NEAR(r4.table.column("heading_deg").back(), -r3.table.column("heading_deg").back(), kHeadingTol_deg);
  EXPECT_NEAR(r4.table.column("pos_y_m").back(), -r3.table.column("pos_y_m").back(), kPosTol_m);
  EXPECT_NEAR(r4.table.column("pos_x_m").back(), r3.table.column("pos_x_m").back(), kPosTol_m);
}

// Checks shared by the case7_traverse_reverse runs. Moving aft (t 1-14.3 s, straight) the
// contact point trails the pivot, so the fork points forward, |castor| near 180 deg; moving
// forward (t 16.3-23 s) the pushed return leg yaws the body and the wheel follows the tail's
// curved path, within 45 deg of the body axis; the castor flips out and back.
inline void expect_case7_castor_trails_and_flips(const RunResult& r) {
  constexpr double kTrailTol_deg = 20.0;
  constexpr double kCurvedPathTol_deg = 45.0;
  EXPECT_GT(std::abs(at(r, "castor_deg", 12.0)), 180.0 - kTrailTol_deg);
  EXPECT_LT(std::abs(at(r, "castor_deg", 22.0)), kCurvedPathTol_deg);
  EXPECT_EQ(r.castor_flips, 2);
}

}  // namespace deckhand::sim_core::testing
