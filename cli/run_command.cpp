// `deckhand run <scenario>`: batch simulation of a scenario file (sim_core batch mode),
// writes the measurement CSV + YAML sidecar, prints a summary, optionally an SVG plot.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "deckhand/tire_model/model_registry.hpp"
#include "cli/option_checks.hpp"
#include "cli/staged_outputs.hpp"
#include "deckhand/report/svg_plot.hpp"
#include "deckhand/sim_core/batch/batch_run.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"

namespace deckhand::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string tire_model;
  bool no_transient = false;
  std::string effects;
  std::vector<std::string> effect_params;   // effect.parameter=value
  double rtol = 1e-6;
  double atol = 1e-8;
  double output_rate_hz = 0.0;
  std::string coupling = "monolithic";
  double frame_hz = 1000.0;
  std::string out;
  std::string plot;
};

double peak_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

void write_plot(const std::string& path, const sim_core::RunResult& r) {
  using namespace deckhand::report;
  const auto& t = r.table.column("time_s");
  auto panel = [&](const std::string& title, const std::string& unit,
                   std::vector<std::pair<std::string, std::string>> channels) {
    LinePanel p;
    p.title = title;
    p.x_axis = Axis("time", "s");
    p.y_axis = Axis(title, unit);
    for (const auto& [label, ch] : channels) p.series.emplace_back(label, t, r.table.column(ch));
    return p;
  };
  Figure f;
  f.title = "deckhand run: " + r.info.scenario;
  f.share_x = true;
  f.plot_height_px = 160.0;
  f.panels.push_back(panel("probe force", "N", {{"probe_fx", "probe_fx_N"}, {"probe_fy", "probe_fy_N"}}));
  f.panels.push_back(panel("heading", "deg", {{"heading", "heading_deg"}}));
  {
    // Castor unwrapped (continuous through +-180 deg) so that a flip is a smooth swing, not a jump.
    std::vector<double> castor = r.table.column("castor_deg");
    for (std::size_t i = 1; i < castor.size(); ++i) {
      castor[i] = castor[i - 1] + sim_core::wrap_deg(castor[i] - castor[i - 1]);
    }
    LinePanel p;
    p.title = "castor (unwrapped; 0 = trailing aft, +-180 = trailing forward)";
    p.x_axis = Axis("time", "s");
    p.y_axis = Axis("castor", "deg");
    p.series.emplace_back("castor", t, castor);
    f.panels.push_back(p);
  }
  f.panels.push_back(panel("position", "m", {{"pos_x", "pos_x_m"}, {"pos_y", "pos_y_m"}, {"claw_x", "claw_x_m"},
                                             {"claw_y", "claw_y_m"}}));
  f.panels.push_back(panel("lateral deflection", "m", {{"left", "defl_left_y_m"}, {"right", "defl_right_y_m"},
                                                       {"tail", "defl_tail_y_m"}}));
  f.panels.push_back(panel("normal load", "N", {{"left", "fz_left_N"}, {"right", "fz_right_N"}, {"tail", "fz_tail_N"}}));
  write_svg(f, path);
}

int run(const RunArgs& a) {
  // Outputs under temporary names until everything (run, CSV, plot) has succeeded.
  StagedOutputs outputs({a.scenario});
  const std::string out_csv = outputs.stage_measurement(a.out, "--out");
  const std::string out_plot = outputs.stage(a.plot, "--plot");
  check_effect_switches(a.effects, "--effects");
  const sim_core::Scenario sc = sim_core::load_scenario_file(a.scenario);
  sim_core::RunOptions opt;
  if (!a.tire_model.empty()) opt.tire_model = a.tire_model;
  if (a.no_transient) opt.transient = false;
  opt.effects = a.effects;
  for (const auto& s : a.effect_params) {
    const auto dot = s.find('.');
    const auto eq = s.find('=');
    if (dot == std::string::npos || eq == std::string::npos || eq < dot) {
      throw std::invalid_argument("--effect-param expects effect.parameter=value, got '" + s + "'");
    }
    opt.effect_parameters.emplace_back(s.substr(0, dot), s.substr(dot + 1, eq - dot - 1),
                                       parse_option_number(s.substr(eq + 1), "--effect-param"));
  }
  opt.integrator.rtol = a.rtol;
  opt.integrator.atol = a.atol;
  if (a.output_rate_hz > 0.0) opt.output_rate_hz = a.output_rate_hz;
  opt.coupling = a.coupling == "frame" ? sim_core::Coupling::kFrame : sim_core::Coupling::kMonolithic;
  opt.frame_hz = a.frame_hz;

  const sim_core::RunResult r = sim_core::run_scenario(sc, opt);
  const auto& s = r.integration.stats;
  std::ostringstream os;
  os << std::fixed;
  os << "scenario      " << sc.name << " (" << sc.source << ")\n";
  os << "model         tires " << r.info.tire_main << "/" << r.info.tire_tail
     << (r.info.transient ? " transient" : " steady-state") << "; effects:";
  for (const auto& e : r.info.effects) os << " " << e;
  os << "\n";
  if (!r.integration.ok) {
    std::cout << os.str();
    std::cerr << "deckhand: error: " << r.integration.diagnostic << "\n";
    std::cerr << "deckhand: no output written (the run did not finish)\n";
    return 2;
  }
  os << std::setprecision(1);
  os << "peak probe    |fx| " << peak_abs(r.table.column("probe_fx_N")) << " N, |fy| "
     << peak_abs(r.table.column("probe_fy_N")) << " N\n";
  os << std::setprecision(2);
  os << "final         heading " << r.table.column("heading_deg").back() << " deg, castor "
     << r.table.column("castor_deg").back() << " deg; castor flips " << r.castor_flips << "\n";
  if (r.info.coupling == "frame") os << "coupling      frame, " << std::setprecision(0) << r.info.frame_hz << " Hz\n";
  os << "integrator    " << s.method << ", rtol " << std::scientific << std::setprecision(1) << a.rtol << " atol "
     << a.atol << std::fixed << "\n";
  os << "              steps " << s.steps << ", rhs evals " << s.rhs_evals << ", jac evals " << s.jac_evals
     << ", error test fails " << s.err_test_fails << ", newton iters " << s.nonlin_iters << " (conv fails "
     << s.nonlin_conv_fails << "), states " << s.states << ", restarts " << s.reinits << ", last step "
     << std::setprecision(5) << s.last_step_s << " s\n";
  os << std::setprecision(3) << "time          " << r.integration.t_end_s << " s simulated in " << r.wall_time_s
     << " s wall, real-time factor " << std::setprecision(0) << r.realtime_factor << "x\n";
  if (!a.out.empty()) {
    sim_core::RunInfo info = r.info;
    sim_core::write_run(out_csv, r.table, info);
    os << "wrote         " << a.out << " + " << sim_core::sidecar_path(a.out) << "\n";
  }
  if (!a.plot.empty()) {
    write_plot(out_plot, r);
    os << "plot          " << a.plot << "\n";
  }
  outputs.commit();
  std::cout << os.str();
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Simulate a scenario in batch mode and write the measurement CSV + sidecar");
  cmd->add_option("scenario", args->scenario, "Scenario file (data/scenarios/*.yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--tire-model", args->tire_model, "Tire model on every wheel (the registry's names)")
      ->check(CLI::IsMember(tire_model::steady_state_model_names()));
  cmd->add_flag("--no-transient", args->no_transient, "Steady-state tires at the kinematic slips");
  cmd->add_option("--effects", args->effects, "Effects relative to the default model, e.g. +turn_slip,-castor_friction");
  cmd->add_option("--effect-param", args->effect_params, "Effect parameter, e.g. castor_friction.torque_Nm=120");
  cmd->add_option("--rtol", args->rtol, "CVODE relative tolerance")->check(plausible(config::Quantity::kTolerance));
  cmd->add_option("--atol", args->atol, "CVODE absolute tolerance (scaled per state)")
      ->check(plausible(config::Quantity::kTolerance));
  cmd->add_option("--coupling", args->coupling,
                  "monolithic: tires inside one CVODE system; frame: the distributed system's frame seam in one "
                  "process (docs/coupling.md)")
      ->check(CLI::IsMember({"monolithic", "frame"}));
  cmd->add_option("--frame-hz", args->frame_hz, "Frame rate of --coupling frame, Hz (default 1000)")
      ->check(plausible(config::Quantity::kRate_Hz));
  cmd->add_option("--output-rate", args->output_rate_hz, "Output rate, Hz (default: the scenario's)")
      ->check(plausible(config::Quantity::kRate_Hz));
  cmd->add_option("--out", args->out, "Output CSV (the YAML sidecar goes next to it)");
  cmd->add_option("--plot", args->plot, "SVG plot of the main channels");
  cmd->callback([args]() {
    const int rc = run(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace deckhand::cli
