// Calibration of diagnose's stated confidence (issue 10, "Check calibration"): N synthetic
// measurements, each with a known hidden effect (or none) AND a base model that is
// deliberately imperfect beyond it (the truth rolls on brush tires while the model has the
// Magic Formula, or the true deck friction is 10 % below the sidecar's). Each is diagnosed as
// `deckhand diagnose --threads 2` would (the hidden-effect test's screening options); the
// verdict is right when it names the hidden effect ("none" when nothing is hidden). The
// cases are binned by stated confidence, and each bin's stated mean is set beside the
// fraction observed right: a calibrated diagnose has the two equal.
//
// Cases cycle through six hidden truths (turn slip, castor friction, ply steer + conicity,
// brake drag, a probe_fx bias, nothing) at effect sizes 0.3, 0.6 and 1 of the hidden-effect
// test's (so some are marginal), two imperfections, and a fresh noise seed each; the files
// are the hidden-effect test's short manoeuvres (8 s lateral pivot, 12 s diagonal move).
//
//   build/bench/diagnose_calibration --cases 36 --threads 2
//
// (36 cases cover every truth and size with both imperfections; --first splits a run.)
//
// A CLI, not in ctest (minutes). Prints one line per case and the table (markdown).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "deckhand/workbench/diagnose.hpp"
#include "deckhand/workbench/sim_runner.hpp"
#include "deckhand/workbench/study.hpp"
#include "deckhand/workbench/synth.hpp"

namespace wb = deckhand::workbench;

namespace {

struct Truth {
  std::string name;
  std::string scenario;
  double duration_s;
  std::string expected;  // candidate name or "none"
  // Fills the hidden effect at `size` (1 = the hidden-effect test's magnitude).
  void (*hide)(wb::SynthConfig&, double size);
};

const std::vector<Truth>& truths() {
  static const std::vector<Truth> t = {
      {"turn_slip", "case1_lateral", 8.0, "turn_slip",
       [](wb::SynthConfig& c, double size) {
         c.effects = "+turn_slip";
         // Larger size = stiffer spin spring, shorter relaxation (the test's values at 1).
         c.effect_parameters = {{"turn_slip", "torsional_stiffness_main_Nm_per_rad", 40000.0 * size},
                                {"turn_slip", "spin_relaxation_length_m", 0.45}};
       }},
      {"castor_friction", "case1_lateral", 8.0, "castor_friction",
       [](wb::SynthConfig& c, double size) {
         c.effects = "+castor_friction";
         c.effect_parameters = {{"castor_friction", "torque_Nm", 300.0 * size}};
       }},
      {"ply_steer_conicity", "case2_diagonal", 12.0, "ply_steer_conicity",
       [](wb::SynthConfig& c, double size) {
         c.effects = "+ply_steer_conicity";
         c.effect_parameters = {{"ply_steer_conicity", "ply_steer_deg", 1.1 * size},
                                {"ply_steer_conicity", "conicity_force_per_Fz", -0.02 * size}};
       }},
      {"brake_drag", "case2_diagonal", 12.0, "brake_drag",
       [](wb::SynthConfig& c, double size) {
         c.effects = "+brake_drag";
         c.effect_parameters = {{"brake_drag", "torque_per_main_wheel_Nm", 900.0 * size}};
       }},
      {"probe_fx bias", "case1_lateral", 8.0, "sensor_bias(probe_fx_N)",
       [](wb::SynthConfig& c, double size) { c.bias["probe_fx_N"] = 400.0 * size; }},
      {"nothing", "case2_diagonal", 12.0, "none", [](wb::SynthConfig&, double) {}},
  };
  return t;
}

struct Bin {
  double lo, hi;
  int n = 0, right = 0;
  double stated = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Calibration of diagnose's confidence on imperfect-model synthetic cases"};
  int n_cases = 36;
  int threads = 2;
  unsigned long long seed = 1000;
  app.add_option("--cases", n_cases, "Number of synthetic cases")->check(CLI::Range(1, 1000));
  app.add_option("--threads", threads, "Candidates screened in parallel")->check(CLI::Range(1, 64));
  app.add_option("--seed", seed, "Seed of case 0 (case i uses seed + i)");
  int first = 0;
  app.add_option("--first", first, "Index of the first case (cases first .. first + cases - 1; to split a run)")
      ->check(CLI::Range(0, 100000));
  CLI11_PARSE(app, argc, argv);

  const double sizes[] = {1.0, 0.6, 0.3};
  const char* imperfections[] = {"brush-tire truth", "deck mu 10 % low"};
  wb::DiagnoseOptions opt;  // the hidden-effect test's screening
  opt.threads = threads;
  opt.max_iterations = 5;
  std::vector<Bin> bins = {{0.0, 0.5}, {0.5, 0.7}, {0.7, 0.9}, {0.9, 1.0001}};
  const auto t0 = std::chrono::steady_clock::now();
  int right_total = 0;
  for (int i = first; i < first + n_cases; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Truth& tr = truths()[ui % truths().size()];
    const std::size_t round = ui / truths().size();
    const double size = tr.expected == "none" ? 0.0 : sizes[round % 3];
    const std::size_t imp = (round / 3 + ui) % 2;
    wb::SynthConfig c;
    c.scenario = std::string(DECKHAND_SOURCE_DIR) + "/data/scenarios/" + tr.scenario + ".yaml";
    c.duration_s = tr.duration_s;
    c.seed = seed + static_cast<unsigned long long>(i);
    c.jitter = 0.3;
    tr.hide(c, size);
    if (imp == 0) c.truth_tire = "brush";
    std::string verdict = "?";
    double confidence = 0.0;
    bool right = false;
    try {
      wb::Measurement m = wb::synthesize(c).measurement;
      if (imp == 1) {
        c.truth_deck_mu = 0.9 * m.sidecar.deck_mu.value_or(0.9);  // the sidecar keeps the nominal
        m = wb::synthesize(c).measurement;
      }
      const std::vector<wb::Measurement> ms = {m};  // the study's functions refer to it
      const wb::SimRunner runner;
      const wb::StudyProblem study = wb::build_study(runner, ms, {});
      const wb::DiagnoseResult d = wb::diagnose(study.problem, opt);
      verdict = d.verdict;
      confidence = d.confidence;
      // The screening's statistics, one line: enough to recompute the posterior offline.
      std::printf("stats %d n %zu n_eff %.3f rss0 %.6g within_noise %d eta %.6g excess %.6g", i, d.samples, d.effective_samples,
                  d.rss_baseline, d.within_noise ? 1 : 0, d.model_error_tempering, d.model_error_excess);
      for (const auto& cr : d.candidates) {
        std::printf(" | %s k %zu rss %.6g sig %d", cr.name.c_str(), cr.parameters.size(), cr.rss, cr.signature_present ? 1 : 0);
      }
      std::printf("\n");
      right = d.verdict == tr.expected;
    } catch (const std::exception& e) {
      std::printf("case %2d failed: %s\n", i, e.what());
    }
    for (auto& b : bins) {
      if (confidence >= b.lo && confidence < b.hi) {
        ++b.n;
        b.right += right ? 1 : 0;
        b.stated += confidence;
      }
    }
    right_total += right ? 1 : 0;
    std::printf("case %2d  %-18s size %.1f  %-17s  verdict %-26s confidence %5.1f %%  %s\n", i, tr.name.c_str(), size,
                imperfections[imp], verdict.c_str(), 100.0 * confidence, right ? "right" : "WRONG");
    std::fflush(stdout);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\n%d cases, %d right (%.0f %%), %.0f s wall\n\n", n_cases, right_total, 100.0 * right_total / n_cases,
              secs);
  std::printf("| stated confidence | cases | mean stated | observed right |\n|---|---|---|---|\n");
  for (const auto& b : bins) {
    if (b.n == 0) {
      std::printf("| %.0f-%.0f %% | 0 | - | - |\n", 100.0 * b.lo, std::min(100.0, 100.0 * b.hi));
      continue;
    }
    std::printf("| %.0f-%.0f %% | %d | %.0f %% | %d of %d (%.0f %%) |\n", 100.0 * b.lo, std::min(100.0, 100.0 * b.hi), b.n,
                100.0 * b.stated / b.n, b.right, b.n, 100.0 * b.right / b.n);
  }
  return 0;
}
