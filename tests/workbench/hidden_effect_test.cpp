// Hidden-effect tests: synthetic measurements of the reference scenarios with an effect
// the baseline model lacks (truth parameters away from the effect's defaults, so a fit
// that stays at its start cannot pass); the baseline is compared with the data, diagnose
// must rank the hidden effect first, and adding it at its fitted parameters must cut the
// RMS error of every affected channel (baseline RMS above kAffectedNoiseRatio x sigma)
// by at least half and bring it within 1.5 x the noise. Plus: nothing hidden (diagnose
// must say "none"), two hidden effects (found one after the other), and a wrong deck
// friction rather than a missing effect. Prints the top-1 accuracy over all cases.
//
// Budget: each diagnose runs ~100-200 short simulations; the scenarios are cut to the
// manoeuvre that shows the effect, and the fits use few iterations.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "deckhand/workbench/compare.hpp"
#include "deckhand/workbench/diagnose.hpp"
#include "deckhand/workbench/sim_runner.hpp"
#include "deckhand/workbench/study.hpp"
#include "deckhand/workbench/synth.hpp"
#include "deckhand/workbench/workflow.hpp"

namespace wb = deckhand::workbench;

namespace {

constexpr double kAffectedNoiseRatio = 3.0;  // baseline RMS above 3 sigma: the effect shows there
constexpr double kRequiredCut = 0.5;         // the ">= 50 %"
constexpr double kWithinNoise = 1.5;         // the "within 1.5 x the noise"
constexpr int kThreads = 2;                  // the test machine's cores
constexpr int kFitIterations = 5;            // screening fits; each costs (k + 1) simulations
constexpr int kAddIterationFactor = 3;       // the fit of the effect that is added: 15 iterations
constexpr double kAddStepFraction = 1e-4;    // its finite-difference step (of the bound range):
                                             // on a sliding deck the probe force feels mu at 1e-3

std::string scenario(const std::string& name) {
  return std::string(DECKHAND_SOURCE_DIR) + "/data/scenarios/" + name + ".yaml";
}

struct HiddenCase {
  std::string name;
  wb::SynthConfig truth;
  std::vector<std::string> expected;  // candidates in the order they must be found; {"none"}
  bool to_noise = true;               // require the final RMS within 1.5 sigma
  bool imperfect = false;             // the base model differs from the truth beyond the hidden
                                      // effect: only the verdict is required
};

// The sensors of a real trial file: claw position logged with 0.2 mm of noise (smoothed by
// the runner with that declared sigma), 150 N load cells, a 0.5 deg deck heel, the heading
// wrapped like the castor, jitter and a logger gap.
void real_sensors(wb::SynthConfig& c, double gap_start_s) {
  c.input_noise = {{"claw_x_m", 2e-4}, {"claw_y_m", 2e-4}};
  c.noise = {{"probe_fx_N", 150.0}, {"probe_fy_N", 150.0}};
  c.deck_heel_deg = 0.5;
  c.wrap_heading = true;
  c.gaps = {{gap_start_s, gap_start_s + 0.4}};
}

wb::SynthConfig truth(const std::string& sc, double duration_s, unsigned long long seed) {
  wb::SynthConfig c;
  c.scenario = scenario(sc);
  c.duration_s = duration_s;
  c.seed = seed;
  c.jitter = 0.3;
  return c;
}

std::vector<HiddenCase> cases() {
  std::vector<HiddenCase> v;
  {
    auto c = truth("case1_lateral", 8.0, 101);
    c.effects = "+turn_slip";
    c.effect_parameters = {{"turn_slip", "torsional_stiffness_main_Nm_per_rad", 40000.0},
                           {"turn_slip", "spin_relaxation_length_m", 0.45}};
    v.push_back({"turn_slip on the lateral pivot", c, {"turn_slip"}});
  }
  {
    auto c = truth("case1_lateral", 8.0, 102);
    c.effects = "+castor_friction";
    c.effect_parameters = {{"castor_friction", "torque_Nm", 300.0}};
    v.push_back({"castor_friction on the lateral pivot", c, {"castor_friction"}});
  }
  {
    // The mains are mirrored, so their camber thrusts are equal and opposite and cancel on the
    // symmetric vehicle in straight and yawing moves. On the rolling deck with the claw held, the
    // load transfer makes them differ: the net side force swings the free castor (castor_deg
    // ~5 sigma). Not case 6: its locked tail wheel slides at its friction limit from ~7.5 s and
    // that stretch is not converged in the CVODE tolerance (docs/physics.md 7.3, point 9).
    auto c = truth("ship_motion_hold", 12.0, 103);
    c.effects = "+camber";
    c.effect_parameters = {{"camber", "main_static_camber_deg", 2.6}};
    v.push_back({"camber on the rolling deck (claw held)", c, {"camber"}});
  }
  {
    auto c = truth("case2_diagonal", 12.0, 104);
    c.effects = "+ply_steer_conicity";
    c.effect_parameters = {{"ply_steer_conicity", "ply_steer_deg", 1.1},
                           {"ply_steer_conicity", "conicity_force_per_Fz", -0.02}};
    v.push_back({"ply_steer_conicity on the diagonal move", c, {"ply_steer_conicity"}});
  }
  {
    auto c = truth("case2_diagonal", 12.0, 105);
    c.effects = "+brake_drag";
    c.effect_parameters = {{"brake_drag", "torque_per_main_wheel_Nm", 900.0}};
    v.push_back({"brake_drag on the diagonal move", c, {"brake_drag"}});
  }
  {
    auto c = truth("case1_lateral", 8.0, 106);
    c.bias["probe_fx_N"] = 400.0;
    v.push_back({"bias of the probe_fx load cell", c, {"sensor_bias(probe_fx_N)"}});
  }
  {
    auto c = truth("case1_lateral", 8.0, 107);
    c.effects = "+sensor_delay";
    c.effect_parameters = {{"sensor_delay", "delay_s", 0.15}};
    c.effect_channels = {{"sensor_delay", "heading_deg"}};
    c.gaps = {{6.0, 6.5}};
    v.push_back({"delay of the heading sensor (with a gap)", c, {"sensor_delay(heading_deg)"}});
  }
  {
    auto c = truth("case2_diagonal", 12.0, 108);
    v.push_back({"nothing hidden", c, {"none"}});
  }
  {
    auto c = truth("case1_lateral", 8.0, 109);
    c.effects = "+castor_friction";
    c.effect_parameters = {{"castor_friction", "torque_Nm", 300.0}};
    c.bias["probe_fy_N"] = -600.0;
    v.push_back({"two hidden: castor_friction and a probe_fy bias", c, {"castor_friction", "sensor_bias(probe_fy_N)"}});
  }
  {
    auto c = truth("case2_diagonal", 12.0, 110);
    c.truth_deck_mu = 0.35;  // wet painted deck; the sidecar says dry (0.9): the mains slide
    // The cost in mu has a kink at the truth (where a wheel breaks away moves with mu), side
    // minima (probe_fy RMS at mu 0.35: 57 N, 0.357: 1558 N, 0.37: 621 N) and a ripple at 1e-4:
    // the add step's compass polish (workbench/polish_1d.hpp) gets it to the noise.
    v.push_back({"wrong deck friction (wet deck, sidecar says dry)", c, {"parameter deck_mu"}});
  }
  {
    auto c = truth("case1_lateral", 8.0, 111);
    c.effects = "+turn_slip";
    c.effect_parameters = {{"turn_slip", "torsional_stiffness_main_Nm_per_rad", 40000.0},
                           {"turn_slip", "spin_relaxation_length_m", 0.45}};
    real_sensors(c, 5.0);
    // Only the fall is required: the castor stands still after the leg, holding whatever the
    // last millimetre of claw motion left it at, and that millimetre is below the claw
    // sensor's noise: even at the truth's parameters the model's castor is ~12 sigma off
    // on the smoothed inputs (1 sigma on the clean ones). A limit of input smoothing alone.
    v.push_back({"turn_slip on a real-sensor file", c, {"turn_slip"}, false});
  }
  {
    auto c = truth("case2_diagonal", 12.0, 112);
    real_sensors(c, 7.0);
    v.push_back({"nothing hidden on a real-sensor file", c, {"none"}});
  }
  {
    auto c = truth("case1_lateral", 8.0, 113);
    c.effects = "+castor_friction";
    c.effect_parameters = {{"castor_friction", "torque_Nm", 300.0}};
    c.truth_tire = "brush";  // the truth's tires are not the model's (Magic Formula)
    v.push_back({"castor_friction with a brush-tire truth (imperfect model)", c, {"castor_friction"}, false, true});
  }
  return v;
}

const wb::ChannelComparison* find_channel(const wb::CompareResult& r, const std::string& col) {
  for (const auto& c : r.channels) {
    if (c.column == col) return &c;
  }
  return nullptr;
}

}  // namespace

TEST(HiddenEffects, DiagnoseFindsTheHiddenEffectAndAddingItBringsTheErrorToTheNoise) {
  const auto t0 = std::chrono::steady_clock::now();
  wb::DiagnoseOptions opt;
  opt.threads = kThreads;
  opt.max_iterations = kFitIterations;
  // The add step refines diagnose's screening fit with the options of the product's
  // `compare --add` (wb::add_effect's refinement stage: its line search, iterations, step and
  // 1-D polish; deck mu on a sliding deck: the cost has a kink at the optimum).
  wb::AddOptions add;
  add.fit = opt;
  add.iteration_factor = kAddIterationFactor;
  add.polish_step_fraction = kAddStepFraction;
  const wb::DiagnoseOptions add_opt = wb::add_refine_options(add);
  int hits = 0, total = 0;
  // DECKHAND_HIDDEN_CASE=<text>: run only the cases whose name contains it (while working on one).
  const char* only = std::getenv("DECKHAND_HIDDEN_CASE");
  for (const auto& hc : cases()) {
    if (only != nullptr && hc.name.find(only) == std::string::npos) continue;
    SCOPED_TRACE(hc.name);
    const wb::Measurement m = wb::synthesize(hc.truth).measurement;
    const std::vector<wb::Measurement> ms = {m};
    const wb::SimRunner runner;
    wb::ModelSetup setup;
    std::vector<wb::AddedEffect> added;
    bool case_hit = true;
    for (std::size_t step = 0; step < hc.expected.size(); ++step) {
      const std::string& want = hc.expected[step];
      const wb::StudyProblem study = wb::build_study(runner, ms, setup);
      const wb::DiagnoseResult d = wb::diagnose(study.problem, opt);
      std::printf("[hidden] %-58s step %zu: verdict %-26s (expected %s, confidence %.2f, n_eff %.0f of %zu%s)\n",
                  hc.name.c_str(), step + 1, d.verdict.c_str(), want.c_str(), d.confidence, d.effective_samples,
                  d.samples, d.separable ? "" : ", not separable");
      std::fflush(stdout);
      if (want == "none") {
        EXPECT_EQ(d.verdict, "none") << d.reason;
        case_hit = case_hit && d.verdict == "none";
        break;
      }
      ASSERT_FALSE(d.candidates.empty());
      EXPECT_EQ(d.verdict, want) << d.reason;
      EXPECT_EQ(d.candidates.front().name, want);
      case_hit = case_hit && d.verdict == want;
      if (d.candidates.front().name != want) break;
      if (hc.imperfect) {
        std::printf("[hidden]     unexplained: %.0f %% of the error (%.0f %% above the noise)\n", 100.0 * d.unexplained_fraction,
                    100.0 * d.unexplained_excess.value_or(NAN));
        break;
      }
      // Add it at its fitted parameters and watch the error fall.
      const wb::CandidateResult& c = d.candidates.front();
      added.push_back({c.name, c.parameters, c.fitted, c.error_reduction, {}, 0.0});
      const bool last = step + 1 == hc.expected.size();
      // Adding refits from diagnose's screening fit with more iterations (what `compare
      // --add` does); found one after the other, the earlier fits absorbed part of the
      // later effects, so each addition is refitted once on top of the others.
      if (last) added = wb::refine_added(runner, ms, wb::ModelSetup{}, added, add_opt);
      const wb::ModelSetup after_setup = wb::setup_with_all(wb::ModelSetup{}, added);
      const wb::CompareResult& before = study.baselines.front();
      const wb::CompareResult after = wb::compare(m, runner.run(m, after_setup));
      int affected = 0;
      for (const auto& b : before.channels) {
        const double sigma = *b.metrics.noise_sigma;
        if (b.metrics.rms < kAffectedNoiseRatio * sigma) continue;
        const auto* a = find_channel(after, b.column);
        ASSERT_NE(a, nullptr);
        ++affected;
        std::printf("[hidden]     %-12s RMS %10.4g -> %10.4g  (noise %.3g)\n", b.column.c_str(), b.metrics.rms,
                    a->metrics.rms, sigma);
        // With a second effect still hidden only the fall is required of the first step.
        EXPECT_LE(a->metrics.rms, (1.0 - kRequiredCut) * b.metrics.rms) << b.column;
        if (last && hc.to_noise) {
          EXPECT_LE(a->metrics.rms, kWithinNoise * sigma) << b.column;
        }
      }
      EXPECT_GT(affected, 0) << "the hidden effect shows on no channel";
      setup = after_setup;
    }
    ++total;
    hits += case_hit ? 1 : 0;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[hidden] top-1 accuracy: %d of %d cases (%.0f %%), %.1f s\n", hits, total, 100.0 * hits / total, secs);
  EXPECT_EQ(hits, total);
}
