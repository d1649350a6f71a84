// tolerance_check on hand-made comparisons: the windows where two model runs of the same
// measurement differ by more than the fraction of a sigma, and nothing else.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "deckhand/workbench/tolerance_check.hpp"

namespace wb = deckhand::workbench;

namespace {

// 0, 0.1, ..., 9.9 s; one channel with noise sigma 10 and the given model series.
wb::CompareResult run(const std::vector<double>& model, double sigma = 10.0, const std::string& column = "probe_fy_N") {
  wb::CompareResult r;
  for (std::size_t k = 0; k < model.size(); ++k) r.time_s.push_back(0.1 * static_cast<double>(k));
  wb::ChannelComparison c;
  c.column = column;
  c.model = model;
  c.metrics.noise_sigma = sigma;
  c.metrics.rms = 2.0 * sigma;
  r.channels.push_back(c);
  return r;
}

}  // namespace

TEST(ToleranceCheck, IdenticalRunsHaveNoSensitiveWindow) {
  const std::vector<double> m(100, 3.0);
  const wb::ToleranceCheck t = wb::tolerance_check(run(m), run(m));
  EXPECT_TRUE(t.windows.empty());
  EXPECT_EQ(t.worst_over_sigma, 0.0);
}

TEST(ToleranceCheck, FindsTheStretchWhereTheRunsPartAndNamesItsChannel) {
  std::vector<double> a(100, 0.0), b(100, 0.0);
  for (int k = 40; k <= 60; ++k) b[static_cast<std::size_t>(k)] = 30.0;  // 3 sigma from 4.0 to 6.0 s
  b[10] = 4.0;                                                            // 0.4 sigma: below the fraction
  const wb::ToleranceCheck t = wb::tolerance_check(run(a), run(b));
  ASSERT_EQ(t.windows.size(), 1u);
  EXPECT_NEAR(t.windows[0].start_s, 4.0, 1e-9);
  EXPECT_NEAR(t.windows[0].end_s, 6.0, 1e-9);
  EXPECT_EQ(t.windows[0].worst_column, "probe_fy_N");
  EXPECT_NEAR(t.windows[0].worst_difference, 30.0, 1e-12);
  EXPECT_NEAR(t.windows[0].worst_over_sigma, 3.0, 1e-12);
  EXPECT_NEAR(t.worst_over_sigma, 3.0, 1e-12);
}

TEST(ToleranceCheck, StretchesApartByMoreThanTheMergeGapAreTwoWindows) {
  std::vector<double> a(100, 0.0), b(100, 0.0);
  b[20] = b[21] = 20.0;  // 2.0-2.1 s
  b[24] = 20.0;          // 2.4 s: within 0.5 s, same window
  b[80] = 20.0;          // 8.0 s: another
  const wb::ToleranceCheck t = wb::tolerance_check(run(a), run(b));
  ASSERT_EQ(t.windows.size(), 2u);
  EXPECT_NEAR(t.windows[0].start_s, 2.0, 1e-9);
  EXPECT_NEAR(t.windows[0].end_s, 2.4, 1e-9);
  EXPECT_NEAR(t.windows[1].start_s, 8.0, 1e-9);
}

TEST(ToleranceCheck, WithoutANoiseSigmaTheRmsErrorIsTheScale) {
  std::vector<double> a(100, 0.0), b(100, 0.0);
  b[50] = 15.0;
  wb::CompareResult ra = run(a), rb = run(b);
  ra.channels[0].metrics.noise_sigma.reset();  // rms 20: 15 is 0.75 of it
  const wb::ToleranceCheck t = wb::tolerance_check(ra, rb);
  ASSERT_EQ(t.windows.size(), 1u);
  EXPECT_NEAR(t.windows[0].worst_over_sigma, 0.75, 1e-12);
}

TEST(ToleranceCheck, MissingModelSamplesAreSkippedNotFlagged) {
  std::vector<double> a(100, 0.0), b(100, 0.0);
  b[30] = std::nan("");
  EXPECT_TRUE(wb::tolerance_check(run(a), run(b)).windows.empty());
}

TEST(ToleranceCheck, RefusesComparisonsOfDifferentSampleTimes) {
  EXPECT_THROW(wb::tolerance_check(run(std::vector<double>(10, 0.0)), run(std::vector<double>(11, 0.0))),
               std::invalid_argument);
}
