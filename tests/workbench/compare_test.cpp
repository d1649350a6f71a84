// compare on a constructed measurement and model run (no simulator involved).
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/workbench/angles.hpp"
#include "deckhand/workbench/compare.hpp"
#include "deckhand/workbench/json_output.hpp"

namespace wb = deckhand::workbench;

namespace {
// Measured at 10 Hz with a gap; model at 50 Hz, exact = measured + a burst of error 8-10 s.
struct Fixture {
  wb::Measurement m;
  wb::ModelRun run;
  Fixture() {
    for (int i = 0; i < 200; ++i) m.time_s.push_back(0.1 * i);
    wb::Channel claw_x{"claw_x_m", "claw_x", "m", {}}, claw_y{"claw_y_m", "claw_y", "m", {}};
    wb::Channel fy{"probe_fy_N", "probe_fy", "N", {}}, fz{"fz_tail_N", "fz_tail", "N", {}};
    for (std::size_t i = 0; i < m.time_s.size(); ++i) {
      const double t = m.time_s[i];
      claw_x.values.push_back(0.1 * t);
      claw_y.values.push_back(0.0);
      fy.values.push_back((i >= 31 && i <= 35) ? NAN : 100.0 * std::sin(0.5 * t));  // a 5-sample gap
      fz.values.push_back(5000.0);
    }
    m.channels = {claw_x, claw_y, fy, fz};
    m.sidecar.inputs = {"claw_x_m", "claw_y_m"};
    m.sidecar.noise["probe_fy_N"] = 2.0;
    for (int i = 0; i <= 1000; ++i) {
      const double t = 0.02 * i;
      run.time_s.push_back(t);
      run.channels["claw_x_m"].push_back(0.1 * t);
      run.channels["claw_y_m"].push_back(0.0);
      run.channels["probe_fy_N"].push_back(100.0 * std::sin(0.5 * t) + ((t >= 8.0 && t <= 10.0) ? 20.0 : 0.0));
    }
    run.effects = {"load_sensitivity"};
  }
};
}  // namespace

TEST(Compare, ComparesOnlyWhatBothHaveAndFindsTheBadWindow) {
  Fixture f;
  wb::CompareOptions opt;
  opt.windows.window_s = 2.0;
  opt.windows.top_k = 2;
  const auto r = wb::compare(f.m, f.run, opt);
  ASSERT_EQ(r.channels.size(), 1u);
  EXPECT_EQ(r.channels[0].column, "probe_fy_N");
  EXPECT_EQ(r.not_in_model, (std::vector<std::string>{"fz_tail_N"}));
  // The error is 20 N on 8..10 s (21 of 200 samples at 10 Hz; the 5 gap samples are out).
  const auto& m = r.channels[0].metrics;
  EXPECT_EQ(m.samples, 195u);
  EXPECT_NEAR(m.rms, 20.0 * std::sqrt(21.0 / 195.0), 0.5);  // model interpolation of the step edges
  EXPECT_NEAR(m.max_abs_error, 20.0, 1e-9);
  ASSERT_FALSE(r.windows.empty());
  EXPECT_NEAR(r.windows[0].start_s, 8.0, 0.15);
  EXPECT_EQ(r.windows[0].phase, wb::Phase::SteadyTraverse);  // constant 0.1 m/s claw
  const auto doc = wb::compare_to_json({m}, r.windows, r.effects);
  EXPECT_EQ(doc["channels"][0]["column"], "probe_fy_N");
  EXPECT_EQ(doc["channels"][0]["nrmse_normalisation"], "measured range");
  EXPECT_EQ(doc["worst_windows"][0]["phase"], "steady traverse");
}

TEST(Compare, WeightedResidualLinesUpWithTheBaselineErrors) {
  Fixture f;
  const auto r = wb::compare(f.m, f.run);
  const auto layout = wb::residual_layout(f.m, r);
  EXPECT_TRUE(layout.noise_known);
  ASSERT_EQ(layout.entries.size(), 195u);
  Eigen::VectorXd res;
  ASSERT_TRUE(wb::weighted_residual(layout, f.m, f.run, res));
  for (std::size_t e = 0; e < layout.entries.size(); ++e) {
    const auto& en = layout.entries[e];
    EXPECT_DOUBLE_EQ(res(static_cast<Eigen::Index>(e)), r.channels[0].error[en.sample] / 2.0);
  }
  EXPECT_EQ(wb::layout_phases(layout, r).size(), layout.entries.size());
  // A run that stops early cannot be lined up.
  wb::ModelRun short_run = f.run;
  short_run.time_s.resize(500);
  for (auto& [k, v] : short_run.channels) v.resize(500);
  EXPECT_FALSE(wb::weighted_residual(layout, f.m, short_run, res));
}

namespace {
// A castor swinging through 180 deg: 170 -> 190 deg over 10 s, logged wrapped to (-180, 180].
struct WrapFixture {
  wb::Measurement m;
  wb::ModelRun run;
  explicit WrapFixture(double offset_deg, bool model_wrapped) {
    wb::Channel claw_x{"claw_x_m", "claw_x", "m", {}}, claw_y{"claw_y_m", "claw_y", "m", {}};
    wb::Channel castor{"castor_deg", "castor", "deg", {}};
    for (int i = 0; i < 100; ++i) {
      const double t = 0.1 * i + 0.03;
      m.time_s.push_back(t);
      claw_x.values.push_back(0.0);
      claw_y.values.push_back(0.0);
      castor.values.push_back(wb::wrap_deg(170.0 + 2.0 * t));
    }
    m.channels = {claw_x, claw_y, castor};
    m.sidecar.inputs = {"claw_x_m", "claw_y_m"};
    m.sidecar.noise["castor_deg"] = 0.05;
    for (int i = 0; i <= 1000; ++i) {
      const double t = 0.01 * i;
      run.time_s.push_back(t);
      const double c = 170.0 + 2.0 * t + offset_deg;
      run.channels["castor_deg"].push_back(model_wrapped ? wb::wrap_deg(c) : c);
    }
  }
};
}  // namespace

TEST(Compare, AngleThroughTheWrapHasNoErrorWhenModelAndDataAgree) {
  for (const bool wrapped : {false, true}) {
    SCOPED_TRACE(wrapped ? "model wrapped" : "model continuous");
    WrapFixture f(0.0, wrapped);
    const auto r = wb::compare(f.m, f.run);
    ASSERT_EQ(r.channels.size(), 1u);
    const auto& c = r.channels[0];
    EXPECT_EQ(c.metrics.samples, 100u);
    EXPECT_LT(c.metrics.max_abs_error, 1e-9);  // linear in time: resampling is exact
    EXPECT_LT(c.metrics.rms, 1e-9);
    const auto layout = wb::residual_layout(f.m, r);
    Eigen::VectorXd res;
    ASSERT_TRUE(wb::weighted_residual(layout, f.m, f.run, res));
    EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(Compare, AngleOffsetThroughTheWrapIsThatOffset) {
  WrapFixture f(2.5, true);
  const auto r = wb::compare(f.m, f.run);
  const auto& m = r.channels.at(0).metrics;
  EXPECT_NEAR(m.bias, 2.5, 1e-9);
  EXPECT_NEAR(m.rms, 2.5, 1e-9);
  EXPECT_NEAR(m.max_abs_error, 2.5, 1e-9);
  const auto layout = wb::residual_layout(f.m, r);
  Eigen::VectorXd res;
  ASSERT_TRUE(wb::weighted_residual(layout, f.m, f.run, res));
  for (Eigen::Index i = 0; i < res.size(); ++i) EXPECT_NEAR(res(i), 2.5 / 0.05, 1e-6);
}

TEST(Angles, WrapAndUnwrap) {
  EXPECT_DOUBLE_EQ(wb::wrap_deg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(wb::wrap_deg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(wb::wrap_deg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(wb::wrap_deg(-540.0 + 1.0), -179.0);
  const auto u = wb::unwrap_deg({170.0, 179.0, NAN, -175.0, -170.0});
  EXPECT_DOUBLE_EQ(u[3], 185.0);
  EXPECT_DOUBLE_EQ(u[4], 190.0);
  EXPECT_TRUE(std::isnan(u[2]));
  EXPECT_TRUE(wb::is_angle_column("castor_deg"));
  EXPECT_TRUE(wb::is_angle_column("heading_deg"));
  EXPECT_FALSE(wb::is_angle_column("probe_fy_N"));
}
