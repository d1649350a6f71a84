// `deckhand tire ...`: sweeps, transient steps, characteristic tables, plots and
// property-file export. Thin adapters: parse, call the tire library, print.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/cli_errors.hpp"
#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "cli/staged_outputs.hpp"
#include "cli/tire_plot.hpp"
#include "deckhand/config/decimal.hpp"
#include "deckhand/tire_fit/mf_fit.hpp"
#include "deckhand/tire_fit/rig_data.hpp"
#include "deckhand/tire_fit/rig_generator.hpp"
#include "deckhand/tire_io/tir_magic_formula.hpp"
#include "deckhand/tire_io/tire_loader.hpp"
#include "deckhand/tire_model/curve_analysis.hpp"
#include "deckhand/tire_model/model_registry.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::cli {
namespace {

using config::Quantity;
using tire_model::SlipInputs;
using tire_model::SteadyStateOptions;

constexpr double kDeg = numeric::kRadPerDeg;
constexpr double kStepUpdateInterval_s = 1e-3;  // largest transient update step of `tire step`
constexpr long kMaxSweepPoints = 1000000;       // rows of a sweep
constexpr long kMaxStepRows = 1000000;          // rows of a transient step
constexpr double kMaxStepUpdates = 1e8;         // transient updates of a step (about a minute)
constexpr double kMinStepSpeed_mps = 1e-3;      // |speed| of a step: 1 mm/s
constexpr double kMaxLoadFactor = 10.0;         // --load-factors: up to 10 x the nominal load
constexpr int kMaxFitIterations = 100000;

// "from:to:step" -> values (inclusive of `to` within half a step), every value within the
// plausible range of `q`.
std::vector<double> parse_range(const std::string& text, const std::string& option, Quantity q) {
  const auto c1 = text.find(':');
  const auto c2 = c1 == std::string::npos ? std::string::npos : text.find(':', c1 + 1);
  if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos) {
    throw CLI::ValidationError(option, "expected from:to:step, got '" + text + "'");
  }
  const double a = parse_option_number(text.substr(0, c1), option, q);
  const double b = parse_option_number(text.substr(c1 + 1, c2 - c1 - 1), option, q);
  const double s = parse_option_number(text.substr(c2 + 1), option);
  if (!(s > 0) || b < a) throw CLI::ValidationError(option, "need from <= to and step > 0, got '" + text + "'");
  const double count = std::floor((b - a) / s + 0.5) + 1.0;
  if (count > static_cast<double>(kMaxSweepPoints)) {
    throw CLI::ValidationError(option, "'" + text + "' gives " + std::to_string(count) + " points, more than " +
                                           std::to_string(kMaxSweepPoints) + ": use a larger step");
  }
  std::vector<double> v;
  const auto n = static_cast<long>(count) - 1;
  for (long i = 0; i <= n; ++i) v.push_back(a + static_cast<double>(i) * s);
  return v;
}

// --load-factors: each in (0, kMaxLoadFactor].
CLI::Validator load_factor() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        if (config::parse_decimal(s, v) != config::DecimalStatus::kOk) return "'" + s + "' is not a number";
        if (!(v > 0.0 && v <= kMaxLoadFactor)) return "'" + s + "' outside (0, 10] (multiples of the nominal load)";
        return "";
      },
      "FACTOR in (0, 10]", "load_factor");
}

// The road friction: --mu if given, else the tire data's reference friction.
double friction(const CLI::Option* mu_option, double mu, const tire_model::TireData& data) {
  return mu_option->count() > 0 ? mu : data.properties.reference_mu;
}

// Refuses to print a non-finite model output (exit code 2), naming where.
void require_finite(std::initializer_list<double> values, const std::string& where) {
  for (double v : values) {
    if (!std::isfinite(v)) {
      throw NotTrustworthy("the tire model gives a non-finite force or moment at " + where +
                           ": nothing printed (check the tire data and the operating point)");
    }
  }
}

struct TireChoice {
  std::string tire_file;
  std::string model = "mf";
};

void add_tire_options(CLI::App* cmd, TireChoice& t) {
  cmd->add_option("--tire", t.tire_file, "Tire file: .tir property file or Deckhand .yaml tire file")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("--model", t.model, "Steady-state model")
      ->check(CLI::IsMember(tire_model::steady_state_model_names()))->capture_default_str();
}

void add_sweep(CLI::App* tire) {
  struct Args {
    TireChoice t;
    double fz_N = 0, mu = 0, gamma_deg = 0, phi_per_m = 0;
    std::string alpha_range, kappa_range;
    double alpha_deg = 0, kappa = 0;
    bool no_load_sensitivity = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = tire->add_subcommand("sweep", "Steady-state force and moment over a slip sweep, as CSV on stdout");
  add_tire_options(cmd, a->t);
  cmd->add_option("--fz", a->fz_N, "Normal load (N)")->required()->check(plausible(Quantity::kLoad_N));
  auto* mu = cmd->add_option("--mu", a->mu, "Road friction coefficient (default: the tire data's reference mu)")
                 ->check(plausible_positive(Quantity::kFriction));
  cmd->add_option("--gamma-deg", a->gamma_deg, "Camber angle (deg)")->check(plausible(Quantity::kSlipAngle_deg));
  auto* phi = cmd->add_option("--phi-per-m", a->phi_per_m, "Turn slip (1/m); giving it switches turn slip on")
                  ->check(plausible(Quantity::kTurnSlip_per_m));
  auto* al = cmd->add_option("--alpha-deg", a->alpha_range, "Slip-angle sweep from:to:step (deg)");
  auto* ka = cmd->add_option("--kappa", a->kappa_range, "Longitudinal-slip sweep from:to:step");
  al->excludes(ka);
  cmd->add_option("--at-alpha-deg", a->alpha_deg, "Fixed slip angle during a kappa sweep (deg)")
      ->check(plausible(Quantity::kSlipAngle_deg));
  cmd->add_option("--at-kappa", a->kappa, "Fixed longitudinal slip during an alpha sweep")->check(plausible(Quantity::kSlipRatio));
  cmd->add_flag("--no-load-sensitivity", a->no_load_sensitivity, "Switch the load_sensitivity effect off");
  cmd->callback([a, phi, al, ka, mu]() {
    if (al->count() == 0 && ka->count() == 0) throw CLI::ValidationError("give --alpha-deg or --kappa");
    const bool alpha_sweep = al->count() > 0;
    const auto values = alpha_sweep ? parse_range(a->alpha_range, "--alpha-deg", Quantity::kSlipAngle_deg)
                                    : parse_range(a->kappa_range, "--kappa", Quantity::kSlipRatio);
    const auto data = tire_io::load_tire_data(a->t.tire_file);
    const auto model = tire_model::make_steady_state_model(a->t.model, data);
    SteadyStateOptions opt;
    opt.turn_slip = phi->count() > 0;
    opt.load_sensitivity = !a->no_load_sensitivity;
    SlipInputs in;
    in.fz_N = a->fz_N;
    in.mu = friction(mu, a->mu, data);
    in.gamma_rad = a->gamma_deg * kDeg;
    in.phi_per_m = a->phi_per_m;
    in.alpha_rad = a->alpha_deg * kDeg;
    in.kappa = a->kappa;
    // Everything computed before anything is printed: a non-finite row refuses the sweep.
    std::string out = "alpha_deg,kappa,gamma_deg,phi_per_m,fz_N,fx_N,fy_N,mz_Nm\n";
    char row[256];
    for (double v : values) {
      if (alpha_sweep) in.alpha_rad = v * kDeg; else in.kappa = v;
      const auto f = model->evaluate(in, opt);
      std::snprintf(row, sizeof row, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", in.alpha_rad / kDeg, in.kappa,
                    a->gamma_deg, in.phi_per_m, in.fz_N, f.fx_N, f.fy_N, f.mz_Nm);
      require_finite({f.fx_N, f.fy_N, f.mz_Nm}, std::string(alpha_sweep ? "alpha_deg = " : "kappa = ") + std::to_string(v));
      out += row;
    }
    std::fputs(out.c_str(), stdout);
  });
}

void add_step(CLI::App* tire) {
  struct Args {
    TireChoice t;
    double fz_N = 0, mu = 0, speed_mps = 1.0, alpha_deg = 0, kappa = 0, distance_m = 3.0, ds_m = 0.005;
    bool linear = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = tire->add_subcommand(
      "step", "Transient response to a slip step at constant speed, as CSV over the distance rolled");
  add_tire_options(cmd, a->t);
  cmd->add_option("--fz", a->fz_N, "Normal load (N)")->required()->check(plausible(Quantity::kLoad_N));
  auto* mu = cmd->add_option("--mu", a->mu, "Road friction coefficient (default: the tire data's reference mu)")
                 ->check(plausible_positive(Quantity::kFriction));
  cmd->add_option("--speed-mps", a->speed_mps, "Forward speed of the wheel (m/s, may be negative; |speed| >= 1 mm/s)")
      ->check(plausible(Quantity::kSpeed_mps))->capture_default_str();
  cmd->add_option("--alpha-deg", a->alpha_deg, "Slip-angle step (deg)")->check(plausible(Quantity::kSlipAngle_deg));
  cmd->add_option("--kappa", a->kappa, "Longitudinal-slip step")->check(plausible(Quantity::kSlipRatio));
  cmd->add_option("--distance-m", a->distance_m, "Distance to roll (m)")
      ->check(plausible_positive(Quantity::kPosition_m))->capture_default_str();
  cmd->add_option("--ds-m", a->ds_m, "Output interval (m); the state is updated every 1 ms or finer")
      ->check(plausible_positive(Quantity::kPosition_m))->capture_default_str();
  cmd->add_flag("--linear", a->linear, "Constant relaxation length (nonlinear_relaxation off)");
  cmd->callback([a, mu]() {
    if (!(std::abs(a->speed_mps) >= kMinStepSpeed_mps)) {
      throw CLI::ValidationError("--speed-mps", "|speed| must be at least 0.001 m/s to roll a distance");
    }
    const double rows = std::ceil(a->distance_m / a->ds_m) + 1.0;
    if (rows > static_cast<double>(kMaxStepRows)) {
      throw CLI::ValidationError("--ds-m", "--distance-m / --ds-m gives " + std::to_string(rows) + " rows, more than " +
                                               std::to_string(kMaxStepRows));
    }
    const double updates = a->distance_m / std::abs(a->speed_mps) / kStepUpdateInterval_s;
    if (updates > kMaxStepUpdates) {
      throw CLI::ValidationError("--speed-mps", "rolling " + std::to_string(a->distance_m) + " m at " +
                                                    std::to_string(a->speed_mps) + " m/s takes " + std::to_string(updates) +
                                                    " transient updates (more than 1e8): raise the speed or shorten "
                                                    "--distance-m");
    }
    const auto data = tire_io::load_tire_data(a->t.tire_file);
    const auto steady = tire_model::make_steady_state_model(a->t.model, data);
    const auto transient = tire_model::make_transient_model(*steady, data);
    tire_model::TransientOptions opt;
    opt.nonlinear_relaxation = !a->linear;
    opt.rolling_resistance = false;  // a pure slip step: no rolling-resistance offset
    tire_model::ContactKinematics k;
    k.fz_N = a->fz_N;
    k.mu = friction(mu, a->mu, data);
    k.vcx_mps = a->speed_mps;
    k.vcy_mps = -std::abs(a->speed_mps) * std::tan(a->alpha_deg * kDeg);
    const double re = steady->effective_rolling_radius_m(a->fz_N);
    // kappa = (Vr - Vcx) / |Vcx|  ->  Vr = Vcx + kappa |Vcx|
    k.spin_radps = (a->speed_mps + a->kappa * std::abs(a->speed_mps)) / re;
    // Output every ds; integrate with the tire service's frame (1 ms) or finer.
    const double dt = a->ds_m / std::abs(a->speed_mps);
    const auto substeps = static_cast<long>(std::ceil(dt / kStepUpdateInterval_s));
    const double h = dt / static_cast<double>(substeps);
    tire_model::TransientState x;
    tire_model::TransientOutput out;
    std::string text = "distance_m,time_s,u_m,v_m,kappa_transient,alpha_transient_deg,fx_N,fy_N,mz_Nm,sigma_y_m\n";
    char row[320];
    const auto n = static_cast<long>(rows) - 1;
    for (long i = 0; i <= n; ++i) {
      if (i > 0) {
        for (long j = 0; j < substeps; ++j) transient->advance(x, k, opt, h, out);
      } else {
        tire_model::TransientState xd;
        transient->derivatives(x, k, opt, xd, out);
      }
      const double s_m = static_cast<double>(i) * a->ds_m;
      require_finite({x.u_m(), x.v_m(), out.kappa_transient, out.alpha_transient_rad, out.force.fx_N, out.force.fy_N,
                      out.force.mz_Nm, out.relaxation_length_y_m},
                     "distance " + std::to_string(s_m) + " m");
      std::snprintf(row, sizeof row, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", s_m,
                    static_cast<double>(i) * dt, x.u_m(), x.v_m(), out.kappa_transient,
                    out.alpha_transient_rad / kDeg, out.force.fx_N, out.force.fy_N, out.force.mz_Nm,
                    out.relaxation_length_y_m);
      text += row;
    }
    std::fputs(text.c_str(), stdout);
  });
}

void add_table(CLI::App* tire) {
  struct Args {
    std::vector<std::string> tires;
    std::string model = "mf";
    std::vector<double> load_factors{0.5, 1.0, 1.5};
  };
  auto a = std::make_shared<Args>();
  auto* cmd = tire->add_subcommand("table", "Characteristic table of tires at three loads");
  cmd->add_option("--tire", a->tires, "Tire files (repeatable)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--model", a->model, "Steady-state model")
      ->check(CLI::IsMember(tire_model::steady_state_model_names()))->capture_default_str();
  cmd->add_option("--load-factors", a->load_factors, "Loads as multiples of the nominal load")
      ->delimiter(',')->check(load_factor())->capture_default_str();
  cmd->callback([a]() {
    std::string text;
    for (const auto& file : a->tires) {
      const auto data = tire_io::load_tire_data(file);
      text += print_characteristic_table(data, a->model, a->load_factors) + "\n";
    }
    std::cout << text;
  });
}

void add_plot(CLI::App* tire) {
  struct Args {
    std::vector<std::string> tires;
    std::string model = "mf", out = "tire_curves.svg";
    double phi_per_m = 1.0;
    std::vector<double> load_factors{0.5, 1.0, 1.5};
  };
  auto a = std::make_shared<Args>();
  auto* cmd = tire->add_subcommand("plot", "SVG plot of Fy and Mz against slip angle at three loads, with and without turn slip");
  cmd->add_option("--tire", a->tires, "Tire files (repeatable)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--model", a->model, "Steady-state model")
      ->check(CLI::IsMember(tire_model::steady_state_model_names()))->capture_default_str();
  cmd->add_option("--phi-per-m", a->phi_per_m, "Turn slip of the 'with turn slip' curves (1/m)")
      ->check(plausible(Quantity::kTurnSlip_per_m))->capture_default_str();
  cmd->add_option("--load-factors", a->load_factors, "Loads as multiples of the nominal load")
      ->delimiter(',')->check(load_factor())->capture_default_str();
  cmd->add_option("--out", a->out, "Output SVG file")->capture_default_str();
  cmd->callback([a]() {
    StagedOutputs outputs(a->tires);
    const std::string out = outputs.stage(a->out, "--out");
    std::vector<tire_model::TireData> data;
    for (const auto& f : a->tires) data.push_back(tire_io::load_tire_data(f));
    write_tire_curve_plot(data, a->model, a->load_factors, a->phi_per_m, out);
    outputs.commit();
    std::cout << "wrote " << a->out << "\n";
  });
}

void add_export_tir(CLI::App* tire) {
  struct Args {
    std::string tire_file, out;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = tire->add_subcommand("export-tir", "Write a tire's Magic Formula coefficients as a TNO/Adams .tir file");
  cmd->add_option("--tire", a->tire_file, "Tire file (.yaml or .tir)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Output .tir file")->required();
  cmd->callback([a]() {
    StagedOutputs outputs({a->tire_file});
    const std::string out = outputs.stage(a->out, "--out");
    const auto data = tire_io::load_tire_data(a->tire_file);
    tire_io::write_tir_magic_formula(out, data.mf, "Generated by deckhand tire export-tir from " + a->tire_file);
    outputs.commit();
    std::cout << "wrote " << a->out << "\n";
  });
}

void add_rig(CLI::App* tire) {
  struct Args {
    TireChoice t;
    double mu = 0, force_sigma_N = 20.0, moment_sigma_Nm = 1.0;
    std::uint64_t seed = 1;
    std::string out;
  };
  auto a = std::make_shared<Args>();
  a->t.model = "brush";
  auto* cmd = tire->add_subcommand(
      "rig", "Synthetic tire-rig data (the thesis' Airtrac 6.00-6 test plan) from a model, with noise, as rig CSV");
  add_tire_options(cmd, a->t);
  auto* mu = cmd->add_option("--mu", a->mu, "Rig surface friction (default: the tire data's reference mu)")
                 ->check(plausible_positive(Quantity::kFriction));
  cmd->add_option("--noise-N", a->force_sigma_N, "Noise sigma on Fx and Fy (N)")
      ->check(plausible_or_zero(Quantity::kNoiseForce_N, "no noise"))->capture_default_str();
  cmd->add_option("--noise-Nm", a->moment_sigma_Nm, "Noise sigma on Mz (Nm)")
      ->check(plausible_or_zero(Quantity::kNoiseTorque_Nm, "no noise"))->capture_default_str();
  cmd->add_option("--seed", a->seed, "Random seed (same seed, same file)")->capture_default_str();
  cmd->add_option("--out", a->out, "Output rig CSV")->required();
  cmd->callback([a, mu]() {
    StagedOutputs outputs({a->t.tire_file});
    const std::string out = outputs.stage(a->out, "--out");
    const auto data = tire_io::load_tire_data(a->t.tire_file);
    const auto model = tire_model::make_steady_state_model(a->t.model, data);
    auto plan = tire_fit::airtrac_rig_plan(friction(mu, a->mu, data));
    const auto rig = tire_fit::generate_rig_data(*model, plan, {a->force_sigma_N, a->moment_sigma_Nm, a->seed},
                                                 a->t.model + " model, " + a->t.tire_file);
    for (const auto& p : rig.points) {
      require_finite({p.fx_N, p.fy_N, p.mz_Nm}, "the rig point at line " + std::to_string(p.line));
    }
    tire_fit::write_rig_csv_file(out, rig);
    outputs.commit();
    std::cout << "wrote " << a->out << "\n";
  });
}

void add_fit(CLI::App* tire) {
  struct Args {
    std::string rig, start, out;
    double fx_sigma_N = 0, fy_sigma_N = 0, mz_sigma_Nm = 0, mu = 0;
    int max_iterations = 200;
    std::vector<std::string> free;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = tire->add_subcommand("fit", "Fit Magic Formula coefficients to rig data (Ceres) and write a .tir");
  cmd->footer(
      "Exit code 2 and no file written when the fit must not be used: the solver did not converge (or failed),\n"
      "a value or standard error is not finite, or a named coefficient is not determined by the data.");
  cmd->add_option("--rig", a->rig, "Rig CSV (fz_N, alpha_deg, gamma_deg, phi_per_m, kappa; fx_N, fy_N, mz_Nm)")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("--start", a->start, "Tire file giving start values and the fixed coefficients")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Write the fitted coefficients as a .tir file");
  cmd->add_option("--mu", a->mu, "Rig surface friction (default: the start tire's reference mu)")
      ->check(plausible_positive(Quantity::kFriction));
  const std::string estimated = "unknown: estimated from the residual";
  cmd->add_option("--sigma-fx-N", a->fx_sigma_N, "Known Fx noise sigma (default: estimated from the residual)")
      ->check(plausible_or_zero(Quantity::kNoiseForce_N, estimated));
  cmd->add_option("--sigma-fy-N", a->fy_sigma_N, "Known Fy noise sigma")->check(plausible_or_zero(Quantity::kNoiseForce_N, estimated));
  cmd->add_option("--sigma-mz-Nm", a->mz_sigma_Nm, "Known Mz noise sigma")->check(plausible_or_zero(Quantity::kNoiseTorque_Nm, estimated));
  cmd->add_option("--max-iterations", a->max_iterations, "Levenberg-Marquardt iterations per solve")
      ->check(CLI::Range(1, kMaxFitIterations))->capture_default_str();
  cmd->add_option("--free", a->free, "Coefficients to fit (MF 6.1 names; default: chosen from the data)")->delimiter(',');
  cmd->callback([a]() {
    StagedOutputs outputs({a->rig, a->start});
    const std::string out = outputs.stage(a->out, "--out");
    tire_fit::FitOptions opt;
    opt.start = tire_io::load_tire_data(a->start);
    opt.mu = a->mu;
    opt.fx_sigma_N = a->fx_sigma_N;
    opt.fy_sigma_N = a->fy_sigma_N;
    opt.mz_sigma_Nm = a->mz_sigma_Nm;
    opt.max_iterations = a->max_iterations;
    opt.free_parameters = a->free;
    const auto rig = tire_fit::read_rig_csv(a->rig);
    const auto report = tire_fit::fit_magic_formula(rig, opt);
    std::cout << tire_fit::format_fit_report(report);
    if (!report.usable()) {
      std::string why;
      for (const auto& p : report.problems) why += "\n  " + p;
      throw NotTrustworthy("tire fit: the fit must not be used" + std::string(a->out.empty() ? "" : " (nothing written)") +
                           ":" + why);
    }
    if (!out.empty()) {
      tire_io::write_tir_magic_formula(out, report.fitted.mf, "Fitted by deckhand tire fit to " + a->rig);
      outputs.commit();
      std::cout << "wrote " << a->out << "\n";
    }
  });
}

}  // namespace

void add_tire_commands(CLI::App& app) {
  auto* tire = app.add_subcommand("tire", "Tire models: sweeps, transient steps, tables, plots, .tir export, rig data, fitting");
  tire->require_subcommand(1);
  add_sweep(tire);
  add_step(tire);
  add_table(tire);
  add_plot(tire);
  add_export_tir(tire);
  add_rig(tire);
  add_fit(tire);
}

}  // namespace deckhand::cli
