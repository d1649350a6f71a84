// The tolerance check on sim_core runs: on case 6 the locked tail wheel slides on the falling
// side of its force curve from ~7.5 s to the end of the claw motion (12 s) and the model is not
// converged in rtol there (docs/physics.md 7.3, point 9); with the claw held on the rolling deck
// it is converged everywhere.
#include <gtest/gtest.h>

#include "deckhand/workbench/compare.hpp"
#include "deckhand/workbench/sim_runner.hpp"
#include "deckhand/workbench/synth.hpp"
#include "deckhand/workbench/tolerance_check.hpp"

namespace wb = deckhand::workbench;

namespace {

wb::ToleranceCheck check(const std::string& scenario, double duration_s) {
  wb::SynthConfig c;
  c.scenario = std::string(DECKHAND_SOURCE_DIR) + "/data/scenarios/" + scenario + ".yaml";
  c.duration_s = duration_s;
  c.seed = 21;
  const wb::Measurement m = wb::synthesize(c).measurement;
  wb::SimRunnerOptions tight;
  tight.integrator.rtol = wb::SimRunnerOptions{}.integrator.rtol / wb::kToleranceCheckFactor;
  const wb::CompareResult a = wb::compare(m, wb::SimRunner().run(m, {}));
  const wb::CompareResult b = wb::compare(m, wb::SimRunner(tight).run(m, {}));
  return wb::tolerance_check(a, b);
}

}  // namespace

TEST(ToleranceCheckOnTheModel, FlagsTheSlidingLockedTailStretchOfCase6Only) {
  const wb::ToleranceCheck t = check("case6_locked_tail_roll", 12.0);
  ASSERT_FALSE(t.windows.empty());
  for (const auto& w : t.windows) {
    EXPECT_GE(w.start_s, 7.0) << "converged before the tail slides";
    EXPECT_LE(w.end_s, 12.0);
  }
  // How far the two runs part on that stretch depends on the file (1.8 sigma on this one, 319
  // on a 20 N load-cell file with jittered sampling): only that it is well above the flag.
  EXPECT_GT(t.worst_over_sigma, 1.0);
}

TEST(ToleranceCheckOnTheModel, TheHeldClawOnTheRollingDeckIsConverged) {
  const wb::ToleranceCheck t = check("ship_motion_hold", 12.0);
  EXPECT_TRUE(t.windows.empty()) << "worst " << t.worst_column << " " << t.worst_over_sigma << " sigma";
  EXPECT_LT(t.worst_over_sigma, 0.1);
}
