// Tests of the tire-rig fitting workflow: rig CSV I/O, the synthetic rig, and the Magic
// Formula / stiffness-curve fit (recovery of known coefficients within the reported
// standard errors, standard errors against a Monte-Carlo spread, brush data residual).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "deckhand/tire_fit/mf_fit.hpp"
#include "deckhand/tire_fit/rig_data.hpp"
#include "deckhand/tire_fit/rig_generator.hpp"
#include "deckhand/tire_io/tire_loader.hpp"
#include "deckhand/tire_io/tire_yaml.hpp"
#include "deckhand/tire_model/brush.hpp"
#include "deckhand/tire_model/magic_formula.hpp"
#include "deckhand/numeric/constants.hpp"

namespace {

using namespace deckhand;
using tire_fit::RigData;
using tire_fit::RigDataError;

using deckhand::numeric::kPi;
constexpr double kDegToRad = deckhand::numeric::kRadPerDeg;

std::string airtrac_path() { return std::string(DECKHAND_SOURCE_DIR) + "/data/tires/airtrac_600_6.yaml"; }

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Expects read_rig_csv(text) to throw naming line and column.
void expect_rig_error(const std::string& name, const std::string& text, int line, int column,
                      const std::string& column_name) {
  const std::string path = write_temp(name, text);
  try {
    tire_fit::read_rig_csv(path);
    ADD_FAILURE() << name << ": no error";
  } catch (const RigDataError& e) {
    EXPECT_EQ(e.file(), path) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_EQ(e.column_name(), column_name) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// Known MF 6.1 coefficients of an Airtrac-like tire (.tir convention, ISO-W: PKY1 < 0), chosen
// here by hand (independent of the data-sheet conversion): C_Falpha(Fz0) = 12 Fz0, mu 0.9,
// trail 0.0275 m at Fz0, every fitted coefficient with a load or camber effect non-zero.
tire_model::TireData airtrac_like_mf() {
  tire_model::TireData d;
  tire_model::MagicFormulaCoefficients& m = d.mf;
  m.FNOMIN = 2264.0;
  m.UNLOADED_RADIUS = 0.222;
  m.NOMPRES = m.INFLPRES = 262000.0;
  m.reference_mu = 0.9;
  m.PCY1 = 1.45;
  m.PDY1 = 0.9;
  m.PDY2 = -0.06;
  m.PEY1 = -0.5;
  m.PEY2 = 0.2;
  m.PKY1 = -17.40;   // 12 / sin(2 atan(1 / 2.5))
  m.PKY2 = 2.5;
  m.PKY4 = 2.0;
  m.PHY1 = 0.002;
  m.PVY1 = 0.01;
  m.PKY6 = -0.8;     // C_Fgamma / Fz
  m.PVY3 = -0.1;
  m.PCX1 = 1.65;
  m.PDX1 = 0.95;
  m.PDX2 = -0.05;
  m.PEX1 = -0.2;
  m.PKX1 = 15.0;
  m.PKX2 = 1.0;
  m.PKX3 = 0.2;
  m.PHX1 = 0.001;
  m.PVX1 = 0.005;
  m.QBZ1 = 8.0;
  m.QBZ2 = -1.0;
  m.QCZ1 = 1.2;
  m.QDZ1 = 0.124;    // 0.0275 m / R0
  m.QDZ2 = -0.01;
  m.QEZ1 = -1.0;
  m.QHZ1 = 0.001;
  m.QDZ8 = -0.05;
  m.QHZ3 = 0.01;
  m.QBZ10 = 0.8;
  return d;
}

// ------------------------------------------------------------------ rig CSV

TEST(RigCsv, ReadsAnySubsetOfColumnsMissingInputsAreZero) {
  const std::string path = write_temp("subset.csv",
                                      "# rig run 7\n"
                                      "fz_N, alpha_deg ,fy_N\n"
                                      "\n"
                                      "2264,5,1500.5\n"
                                      "# mid-file comment\n"
                                      "1561,-2.5,\n");
  const RigData d = tire_fit::read_rig_csv(path);
  ASSERT_EQ(d.points.size(), 2u);
  EXPECT_EQ(d.points[0].line, 4);
  EXPECT_EQ(d.points[1].line, 6);
  EXPECT_DOUBLE_EQ(d.points[0].alpha_rad, 5.0 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(d.points[1].alpha_rad, -2.5 * kPi / 180.0);
  EXPECT_EQ(d.points[0].kappa, 0.0);
  EXPECT_EQ(d.points[0].gamma_rad, 0.0);
  EXPECT_EQ(d.points[0].phi_per_m, 0.0);
  EXPECT_TRUE(d.points[0].has_fy);
  EXPECT_DOUBLE_EQ(d.points[0].fy_N, 1500.5);
  EXPECT_FALSE(d.points[0].has_fx);
  EXPECT_FALSE(d.points[0].has_mz);
  EXPECT_FALSE(d.points[1].has_fy);   // empty output cell: not measured there
  EXPECT_TRUE(d.any_fy());
  EXPECT_FALSE(d.any_fx());
  ASSERT_EQ(d.comments.size(), 2u);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(RigCsv, UnknownColumnIsAWarningAndIgnored) {
  const RigData d = tire_fit::read_rig_csv(write_temp("unknown.csv", "fz_N,speed_mps,fx_N\n1000,3,200\n"));
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("speed_mps"), std::string::npos);
  EXPECT_NE(d.warnings[0].find("column 2"), std::string::npos);
  ASSERT_EQ(d.points.size(), 1u);
  EXPECT_DOUBLE_EQ(d.points[0].fx_N, 200.0);
}

TEST(RigCsv, RejectsBadFilesNamingFileLineAndColumn) {
  expect_rig_error("nonnumeric.csv", "fz_N,alpha_deg,fy_N\n2264,1,10\n2264,abc,20\n", 3, 2, "alpha_deg");
  expect_rig_error("nan.csv", "# c\nfz_N,alpha_deg,fy_N\n2264,1,nan\n", 3, 3, "fy_N");
  expect_rig_error("trailing.csv", "fz_N,alpha_deg,fy_N\n2264,1.5x,10\n", 2, 2, "alpha_deg");
  expect_rig_error("nooutput.csv", "fz_N,alpha_deg,kappa\n2264,1,0\n", 1, 0, "");
  expect_rig_error("nofz.csv", "alpha_deg,fy_N\n1,10\n", 1, 0, "");
  expect_rig_error("cells.csv", "fz_N,alpha_deg,fy_N\n2264,1,10\n2264,2\n", 3, 0, "");
  expect_rig_error("emptyinput.csv", "fz_N,alpha_deg,fy_N\n2264,,10\n", 2, 2, "alpha_deg");
  expect_rig_error("negload.csv", "fz_N,fy_N\n-5,10\n", 2, 1, "fz_N");
  expect_rig_error("twoalpha.csv", "fz_N,alpha_deg,alpha_rad,fy_N\n1,1,1,1\n", 1, 3, "alpha_rad");
  expect_rig_error("dup.csv", "fz_N,fy_N,fy_N\n1,1,1\n", 1, 3, "fy_N");
  expect_rig_error("kappa.csv", "fz_N,kappa,fx_N\n1000,-1.5,1\n", 2, 2, "kappa");
  expect_rig_error("alpha.csv", "fz_N,alpha_deg,fy_N\n1000,95,1\n", 2, 2, "alpha_deg");
  expect_rig_error("empty.csv", "# only a comment\n", 0, 0, "");
  expect_rig_error("norows.csv", "fz_N,fy_N\n", 0, 0, "");
  expect_rig_error("missing_file_does_not_exist.csv", "", 0, 0, "");
}

TEST(RigCsv, AbsurdFiniteValuesAreRefusedNamingLineAndColumn) {
  // Issue 9: one 1e308 cell passed the NaN/inf check and changed the fitted coefficients.
  expect_rig_error("absurd_fy.csv", "fz_N,alpha_deg,fy_N\n2264,1,10\n2264,2,1e308\n", 3, 3, "fy_N");
  expect_rig_error("absurd_fz.csv", "fz_N,alpha_deg,fy_N\n1e9,1,10\n", 2, 1, "fz_N");
  expect_rig_error("absurd_phi.csv", "fz_N,phi_per_m,fy_N\n2264,1e6,10\n", 2, 2, "phi_per_m");
  expect_rig_error("hex.csv", "fz_N,alpha_deg,fy_N\n2264,0x10,10\n", 2, 2, "alpha_deg");
  expect_rig_error("inf.csv", "fz_N,alpha_deg,fy_N\n2264,1,-inf\n", 2, 3, "fy_N");
}

TEST(RigCsv, MissingFileIsAnError) {
  EXPECT_THROW(tire_fit::read_rig_csv(testing::TempDir() + "no/such/dir/rig.csv"), RigDataError);
}

TEST(RigCsv, WriteThenReadKeepsEveryValue) {
  RigData d;
  d.comments = {" generated"};
  tire_fit::RigPoint p;
  p.fz_N = 2264.0;
  p.alpha_rad = 3.0 * kDegToRad;
  p.gamma_rad = 2.0 * kDegToRad;
  p.kappa = -0.04;
  p.fx_N = -512.25;
  p.fy_N = 1234.5;
  p.mz_Nm = -21.75;
  p.has_fx = p.has_fy = true;   // mz not measured: an empty cell
  d.points.push_back(p);
  std::stringstream ss;
  tire_fit::write_rig_csv(ss, d);
  const RigData r = tire_fit::parse_rig_csv(ss, "memory");
  ASSERT_EQ(r.points.size(), 1u);
  // 9 significant digits on write: relative round trip error below 1e-8.
  constexpr double kRoundTripRel = 1e-8;
  EXPECT_NEAR(r.points[0].alpha_rad, p.alpha_rad, kRoundTripRel * std::abs(p.alpha_rad));
  EXPECT_NEAR(r.points[0].gamma_rad, p.gamma_rad, kRoundTripRel * std::abs(p.gamma_rad));
  EXPECT_DOUBLE_EQ(r.points[0].kappa, p.kappa);
  EXPECT_DOUBLE_EQ(r.points[0].fx_N, p.fx_N);
  EXPECT_DOUBLE_EQ(r.points[0].fy_N, p.fy_N);
  EXPECT_FALSE(r.points[0].has_mz);
  EXPECT_EQ(r.comments, d.comments);
}

// ------------------------------------------------------------------ noise and generator

TEST(RigGenerator, GaussianNoiseIsStandardNormalAndSeeded) {
  constexpr int kSamples = 40000;
  tire_fit::GaussianNoise g(42), same(42), other(43);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  bool identical = true, differs = false;
  for (int i = 0; i < kSamples; ++i) {
    const double v = g.next();
    identical = identical && v == same.next();
    differs = differs || v != other.next();
    sum += v;
    sum2 += v * v;
    sum4 += v * v * v * v;
  }
  EXPECT_TRUE(identical);
  EXPECT_TRUE(differs);
  const double mean = sum / kSamples, var = sum2 / kSamples - mean * mean;
  // Sampling errors: se(mean) = 1/sqrt(N) = 0.005, se(var) = sqrt(2/N) = 0.007; allow 5 se.
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(kSamples));
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / kSamples));
  // Normal kurtosis E[v^4] = 3 (se sqrt(96/N) ~ 0.05): distinguishes e.g. a uniform (1.8).
  EXPECT_NEAR(sum4 / kSamples, 3.0, 5.0 * std::sqrt(96.0 / kSamples));
}

TEST(RigGenerator, NoiseFreeDataEqualTheModelAndNoiseHasTheGivenSigma) {
  const tire_model::TireData tire = airtrac_like_mf();
  auto mf = tire_model::make_magic_formula_model(tire);
  const tire_fit::RigSweepPlan plan = tire_fit::airtrac_rig_plan(tire.mf.reference_mu);
  const RigData clean = tire_fit::generate_rig_data(*mf, plan, {0.0, 0.0, 1}, "mf");
  // 3 loads x (3 cambers x 31 slip angles + 31 slip ratios).
  ASSERT_EQ(clean.points.size(), 3u * (3u * 31u + 31u));
  constexpr double kForceSigma = 20.0, kMomentSigma = 1.0;
  const RigData noisy = tire_fit::generate_rig_data(*mf, plan, {kForceSigma, kMomentSigma, 7}, "mf");
  const RigData again = tire_fit::generate_rig_data(*mf, plan, {kForceSigma, kMomentSigma, 7}, "mf");
  double s_fy = 0.0, s_mz = 0.0;
  for (std::size_t i = 0; i < clean.points.size(); ++i) {
    const tire_fit::RigPoint& p = clean.points[i];
    tire_model::SlipInputs in;
    in.fz_N = p.fz_N;
    in.alpha_rad = p.alpha_rad;
    in.gamma_rad = p.gamma_rad;
    in.kappa = p.kappa;
    in.mu = plan.mu;
    const tire_model::ForceMoment f = mf->evaluate(in, {});
    ASSERT_EQ(p.fy_N, f.fy_N);
    ASSERT_EQ(p.mz_Nm, f.mz_Nm);
    ASSERT_EQ(noisy.points[i].fy_N, again.points[i].fy_N);   // same seed, same file
    s_fy += std::pow(noisy.points[i].fy_N - p.fy_N, 2);
    s_mz += std::pow(noisy.points[i].mz_Nm - p.mz_Nm, 2);
  }
  const double n = static_cast<double>(clean.points.size());
  // se of a sample sigma is sigma / sqrt(2 n) (~3 %): allow 4 se.
  const double tol = 4.0 / std::sqrt(2.0 * n);
  EXPECT_NEAR(std::sqrt(s_fy / n) / kForceSigma, 1.0, tol);
  EXPECT_NEAR(std::sqrt(s_mz / n) / kMomentSigma, 1.0, tol);
}

// ------------------------------------------------------------------ fitting

// MF rig data from known coefficients, alpha sweeps (gamma 0/2/4) and kappa sweeps.
struct MfFixture {
  tire_model::TireData truth = airtrac_like_mf();
  tire_fit::RigSweepPlan plan = tire_fit::airtrac_rig_plan(truth.mf.reference_mu);
};

// Start: the main coefficients moved away from the truth (x1.2 etc., offsets for zero ones).
tire_model::TireData perturbed(const tire_model::TireData& truth) {
  constexpr double kPerturbFactor = 1.2;
  constexpr double kPerturbOffset = 0.02;
  tire_model::TireData d = truth;
  d.mf.PCY1 *= 1.1;    // kept inside (0.5, 2)
  d.mf.PDY1 *= kPerturbFactor;
  d.mf.PKY1 *= kPerturbFactor;
  d.mf.PKY2 *= kPerturbFactor;
  d.mf.PEY1 += -0.3;
  d.mf.PDX1 *= kPerturbFactor;
  d.mf.PKX1 *= kPerturbFactor;
  d.mf.PCX1 *= 0.95;
  d.mf.QDZ1 *= kPerturbFactor;
  d.mf.QBZ1 *= kPerturbFactor;
  d.mf.QCZ1 *= 0.9;
  d.mf.PHY1 += kPerturbOffset * kDegToRad;
  d.mf.PKY6 *= kPerturbFactor;
  d.mf.QBZ10 *= kPerturbFactor;
  return d;
}

// The coefficient called `name` (by the coefficient list of magic_formula_coefficients.hpp).
double truth_value(const tire_model::TireData& truth, const std::string& name) {
#define DECKHAND_TEST_LOOKUP(section, nm, def, desc) \
  if (name == #nm) return truth.mf.nm;
  DECKHAND_MF_NUMERIC_COEFFICIENTS(DECKHAND_TEST_LOOKUP)
#undef DECKHAND_TEST_LOOKUP
  ADD_FAILURE() << "no coefficient " << name;
  return 0.0;
}

TEST(MfFit, RecoversTheCoefficientsItGeneratedDataFromWithinThreeStandardErrors) {
  MfFixture f;
  auto mf = tire_model::make_magic_formula_model(f.truth);
  constexpr double kForceSigma = 20.0, kMomentSigma = 1.0;
  const RigData data = tire_fit::generate_rig_data(*mf, f.plan, {kForceSigma, kMomentSigma, 11}, "mf truth");
  tire_fit::FitOptions opt;
  opt.start = perturbed(f.truth);
  opt.fx_sigma_N = opt.fy_sigma_N = kForceSigma;
  opt.mz_sigma_Nm = kMomentSigma;
  const tire_fit::FitReport r = tire_fit::fit_magic_formula(data, opt);
  SCOPED_TRACE(tire_fit::format_fit_report(r));
  EXPECT_TRUE(r.converged) << r.termination;
  ASSERT_TRUE(r.covariance_ok);
  EXPECT_GE(r.parameters.size(), 20u);
  for (const tire_fit::FittedParameter& p : r.parameters) {
    const double t = truth_value(f.truth, p.name);
    EXPECT_GT(p.std_error, 0.0) << p.name;
    // Three standard errors: a 0.3 % chance per parameter for a correct fit and correct errors.
    EXPECT_LE(std::abs(p.value - t), 3.0 * p.std_error) << p.name << " true " << t;
  }
  // With the model exact, the weighted residual variance is chi^2/dof ~ 1 (se sqrt(2/dof) ~ 0.05).
  EXPECT_NEAR(r.reduced_chi2, 1.0, 0.2);
  for (const tire_fit::ChannelResidual& c : r.channels) {
    const double sigma = c.channel == "mz_Nm" ? kMomentSigma : kForceSigma;
    EXPECT_NEAR(c.rms / sigma, 1.0, 0.15) << c.channel;
  }
}

TEST(MfFit, StandardErrorsMatchTheMonteCarloSpread) {
  MfFixture f;
  auto mf = tire_model::make_magic_formula_model(f.truth);
  tire_fit::RigSweepPlan plan = f.plan;
  plan.camber_deg = {0.0};
  plan.kappa_sweep = false;
  constexpr double kForceSigma = 20.0;
  const std::vector<std::string> names = {"PCY1", "PDY1", "PDY2", "PEY1", "PKY1", "PKY2"};
  constexpr int kSeeds = 16;
  std::vector<std::vector<double>> values(names.size());
  std::vector<double> mean_se(names.size(), 0.0);
  for (int s = 0; s < kSeeds; ++s) {
    RigData data = tire_fit::generate_rig_data(*mf, plan, {kForceSigma, 0.0, static_cast<std::uint64_t>(100 + s)}, "mc");
    for (auto& p : data.points) p.has_fx = p.has_mz = false;
    tire_fit::FitOptions opt;
    opt.start = perturbed(f.truth);
    opt.free_parameters = names;
    opt.fy_sigma_N = kForceSigma;
    opt.fit_stiffness_curve = false;
    const tire_fit::FitReport r = tire_fit::fit_magic_formula(data, opt);
    ASSERT_TRUE(r.covariance_ok);
    for (std::size_t i = 0; i < names.size(); ++i) {
      values[i].push_back(r.parameters[i].value);
      mean_se[i] += r.parameters[i].std_error / kSeeds;
    }
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    double m = 0.0, v = 0.0;
    for (double x : values[i]) m += x / kSeeds;
    for (double x : values[i]) v += (x - m) * (x - m) / (kSeeds - 1);
    // The sample std of 16 fits has a relative se of 1/sqrt(2 * 15) = 18 %: accept 0.55 .. 1.6
    // (about 2.5 se either way on a log scale).
    const double ratio = std::sqrt(v) / mean_se[i];
    EXPECT_GT(ratio, 0.55) << names[i];
    EXPECT_LT(ratio, 1.6) << names[i];
  }
}

TEST(MfFit, StiffnessCurveOfMfDataIsTheMfLoadCurve) {
  // With PKY4 = 2 and no camber, the MF cornering stiffness is PKY1 Fz0 sin(2 atan(Fz/(PKY2 Fz0))):
  // the similarity curve with c1 = |PKY1| Fz0 and c2 = PKY2 Fz0 (Pacejka 2012, 4.E25).
  MfFixture f;
  ASSERT_EQ(f.truth.mf.PKY4, 2.0);
  auto mf = tire_model::make_magic_formula_model(f.truth);
  tire_fit::RigSweepPlan plan = f.plan;
  plan.camber_deg = {0.0};
  plan.kappa_sweep = false;
  plan.loads_N = {1200.0, 2264.0, 3400.0, 4500.0};   // a wider range: c2 is identifiable
  constexpr double kForceSigma = 10.0;
  const RigData data = tire_fit::generate_rig_data(*mf, plan, {kForceSigma, 0.5, 5}, "mf");
  tire_fit::FitOptions opt;
  opt.start = f.truth;
  opt.fy_sigma_N = opt.fx_sigma_N = kForceSigma;
  opt.mz_sigma_Nm = 0.5;
  const tire_fit::FitReport r = tire_fit::fit_magic_formula(data, opt);
  SCOPED_TRACE(tire_fit::format_fit_report(r));
  ASSERT_TRUE(r.stiffness.fitted);
  ASSERT_EQ(r.stiffness.loads.size(), 4u);
  const double fz0 = f.truth.mf.FNOMIN * f.truth.mf.LFZO;
  const double c1 = std::abs(f.truth.mf.PKY1) * fz0, c2 = f.truth.mf.PKY2 * fz0;
  for (const tire_fit::StiffnessAtLoad& l : r.stiffness.loads) {
    const double k_true = c1 * std::sin(2.0 * std::atan(l.fz_N / c2));
    EXPECT_LE(std::abs(l.cornering_stiffness_N_per_rad - k_true), 3.0 * l.std_error_N_per_rad) << l.fz_N;
  }
  EXPECT_LE(std::abs(r.stiffness.c1_N_per_rad - c1), 3.0 * r.stiffness.c1_std_error);
  EXPECT_LE(std::abs(r.stiffness.c2_N - c2), 3.0 * r.stiffness.c2_std_error);
}

TEST(MfFit, RejectsUnknownCoefficientsAndTooLittleData) {
  MfFixture f;
  auto mf = tire_model::make_magic_formula_model(f.truth);
  tire_fit::RigSweepPlan plan = f.plan;
  plan.loads_N = {2264.0};
  plan.camber_deg = {0.0};
  plan.alpha_max_deg = 1.0;   // 3 points
  plan.kappa_sweep = false;
  const RigData data = tire_fit::generate_rig_data(*mf, plan, {0.0, 0.0, 1}, "tiny");
  tire_fit::FitOptions opt;
  opt.start = f.truth;
  opt.free_parameters = {"PKY1", "NOT_A_COEFFICIENT"};
  EXPECT_THROW(tire_fit::fit_magic_formula(data, opt), std::invalid_argument);
  opt.free_parameters = {"FNOMIN"};   // not a fit coefficient
  EXPECT_THROW(tire_fit::fit_magic_formula(data, opt), std::invalid_argument);
  opt.free_parameters.clear();        // automatic set: more coefficients than the 9 values
  EXPECT_THROW(tire_fit::fit_magic_formula(data, opt), std::invalid_argument);
}

// The brush saturates abruptly (Fy = mu Fz and Mz = 0 exactly once the whole patch slides, near
// 13 deg here) where the Magic Formula rounds off, and its camber acts through row slip, not
// through MF's camber terms: the MF cannot follow it exactly. Bound justified for the model form:
// an MF fit is expected to reproduce a tire's curves to about 1 % of the peak force mu Fz and its
// aligning torque to about 5 % of the peak torque (typical fit quality to rig data, Pacejka 2012
// sec. 4.3.2). With noise the RMS is then at most sqrt(sigma^2 + e^2), e the noise-free misfit.
TEST(MfFit, BrushAirtracDataAreFittedToTheNoiseLevel) {
  tire_model::TireData brush_tire;
  brush_tire.properties = tire_io::read_tire_yaml(airtrac_path());
  auto brush = tire_model::make_brush_model(brush_tire);
  const tire_fit::RigSweepPlan plan = tire_fit::airtrac_rig_plan(brush_tire.properties.reference_mu);
  tire_fit::FitOptions opt;
  opt.start = airtrac_like_mf();   // noise unknown to the fitter: estimated from the residual

  // Model-form error: noise-free data.
  const RigData clean = tire_fit::generate_rig_data(*brush, plan, {0.0, 0.0, 1}, "brush airtrac clean");
  double peak_force = 0.0, peak_mz = 0.0;
  for (const tire_fit::RigPoint& p : clean.points) {
    peak_force = std::max({peak_force, std::abs(p.fx_N), std::abs(p.fy_N)});
    peak_mz = std::max(peak_mz, std::abs(p.mz_Nm));
  }
  constexpr double kForceFormError = 0.01;    // of the peak force
  constexpr double kMomentFormError = 0.05;   // of the peak aligning torque
  const tire_fit::FitReport r0 = tire_fit::fit_magic_formula(clean, opt);
  SCOPED_TRACE(tire_fit::format_fit_report(r0));
  std::map<std::string, double> form_error;
  for (const tire_fit::ChannelResidual& c : r0.channels) {
    const double bound = c.channel == "mz_Nm" ? kMomentFormError * peak_mz : kForceFormError * peak_force;
    EXPECT_LT(c.rms, bound) << c.channel;
    form_error[c.channel] = c.rms;
  }

  // With rig noise: residual close to the noise level.
  constexpr double kForceSigma = 20.0, kMomentSigma = 0.5;
  const RigData data = tire_fit::generate_rig_data(*brush, plan, {kForceSigma, kMomentSigma, 1}, "brush airtrac");
  const tire_fit::FitReport r = tire_fit::fit_magic_formula(data, opt);
  SCOPED_TRACE(tire_fit::format_fit_report(r));
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_TRUE(r.covariance_ok);
  // Sampling scatter of an RMS over n = 372 points is 1/sqrt(2 n) = 4 %: allow 10 %.
  constexpr double kRmsSamplingAllowance = 1.10;
  for (const tire_fit::ChannelResidual& c : r.channels) {
    const double sigma = c.channel == "mz_Nm" ? kMomentSigma : kForceSigma;
    const double e = c.channel == "mz_Nm" ? kMomentFormError * peak_mz : kForceFormError * peak_force;
    EXPECT_LT(c.rms, kRmsSamplingAllowance * std::hypot(sigma, e)) << c.channel;
    EXPECT_LT(c.rms, 1.5 * sigma) << c.channel;   // the brief's bound holds for these noise levels
    EXPECT_GT(c.rms, sigma / kRmsSamplingAllowance) << c.channel;   // not fitting the noise
  }
  // The brush's cornering stiffness follows the file's load curve c1 sin(2 atan(Fz/c2)) scaled
  // to C_Falpha at Fz0 (brush.hpp), so the similarity fit recovers the file's c2 and C_Falpha(Fz0).
  ASSERT_TRUE(r.stiffness.fitted);
  const auto& ls = brush_tire.properties.load_sensitivity;
  EXPECT_LE(std::abs(r.stiffness.c2_N - ls.c2_N), 3.0 * r.stiffness.c2_std_error);
}

// The shipped workflow (deckhand tire rig --model brush, then tire fit from the Airtrac file's
// MF): with the automatic free set every coefficient the data cannot determine is dropped
// (on these data PKX2 ~ 0, where d/dPKX3 = (PKX1 + PKX2 dfz) d/dPKX2 is exactly collinear),
// so every reported standard error is a finite, positive number for every seed.
TEST(MfFit, BrushAirtracDefaultFreeSetHasFiniteStandardErrors) {
  tire_model::TireData brush_tire;
  brush_tire.properties = tire_io::read_tire_yaml(airtrac_path());
  auto brush = tire_model::make_brush_model(brush_tire);
  const tire_fit::RigSweepPlan plan = tire_fit::airtrac_rig_plan(brush_tire.properties.reference_mu);
  tire_fit::FitOptions opt;
  opt.start = tire_io::load_tire_data(airtrac_path());
  constexpr double kForceSigma = 20.0, kMomentSigma = 0.5;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RigData data = tire_fit::generate_rig_data(*brush, plan, {kForceSigma, kMomentSigma, seed}, "brush");
    const tire_fit::FitReport r = tire_fit::fit_magic_formula(data, opt);
    SCOPED_TRACE(tire_fit::format_fit_report(r));
    ASSERT_TRUE(r.covariance_ok) << seed;
    EXPECT_GE(r.parameters.size(), 20u);
    for (const tire_fit::FittedParameter& p : r.parameters) {
      EXPECT_FALSE(p.poorly_determined) << p.name << " seed " << seed;
      EXPECT_TRUE(std::isfinite(p.std_error)) << p.name << " seed " << seed;
      EXPECT_GT(p.std_error, 0.0) << p.name << " seed " << seed;
    }
  }
}

// A named free set is kept as given: a coefficient without any effect on the data (PKX1 on
// pure lateral Fy: kappa = 0) is marked poorly determined with a NaN std error, while the
// determined one keeps a finite standard error (the pseudo-inverse leaves the null direction out).
TEST(MfFit, NamedCoefficientWithoutEffectIsMarkedPoorlyDetermined) {
  MfFixture f;
  auto mf = tire_model::make_magic_formula_model(f.truth);
  tire_fit::RigSweepPlan plan = f.plan;
  plan.camber_deg = {0.0};
  plan.kappa_sweep = false;
  constexpr double kForceSigma = 20.0;
  RigData data = tire_fit::generate_rig_data(*mf, plan, {kForceSigma, 0.0, 7}, "fy only");
  for (auto& p : data.points) p.has_fx = p.has_mz = false;
  tire_fit::FitOptions opt;
  opt.start = f.truth;
  opt.free_parameters = {"PKY1", "PKX1"};
  opt.fy_sigma_N = kForceSigma;
  opt.fit_stiffness_curve = false;
  const tire_fit::FitReport r = tire_fit::fit_magic_formula(data, opt);
  SCOPED_TRACE(tire_fit::format_fit_report(r));
  ASSERT_TRUE(r.covariance_ok);
  ASSERT_EQ(r.parameters.size(), 2u);
  EXPECT_EQ(r.parameters[0].name, "PKY1");
  EXPECT_FALSE(r.parameters[0].poorly_determined);
  EXPECT_TRUE(std::isfinite(r.parameters[0].std_error));
  EXPECT_GT(r.parameters[0].std_error, 0.0);
  EXPECT_LE(std::abs(r.parameters[0].value - f.truth.mf.PKY1), 3.0 * r.parameters[0].std_error);
  EXPECT_EQ(r.parameters[1].name, "PKX1");
  EXPECT_TRUE(r.parameters[1].poorly_determined);
  EXPECT_TRUE(std::isnan(r.parameters[1].std_error));
  // An ill-conditioned fit is not usable, and says which coefficient.
  EXPECT_FALSE(r.usable());
  ASSERT_FALSE(r.problems.empty());
  EXPECT_NE(r.problems.front().find("PKX1"), std::string::npos) << r.problems.front();
}

// A solve Ceres cannot even start (weights 1/sigma of 1e300 overflow the residuals) and a
// solve stopped by the iteration limit both leave FitReport::problems filled.
TEST(MfFit, FailedOrUnconvergedSolvesAreReportedNotUsable) {
  MfFixture f;
  auto mf = tire_model::make_magic_formula_model(f.truth);
  tire_fit::RigSweepPlan plan = f.plan;
  plan.camber_deg = {0.0};
  plan.kappa_sweep = false;
  RigData data = tire_fit::generate_rig_data(*mf, plan, {20.0, 0.0, 3}, "fy only");
  for (auto& p : data.points) p.has_fx = p.has_mz = false;
  tire_fit::FitOptions opt;
  opt.start = perturbed(f.truth);
  opt.free_parameters = {"PKY1", "PDY1", "PCY1"};
  opt.fit_stiffness_curve = false;
  opt.fy_sigma_N = 1e-300;
  const tire_fit::FitReport failed = tire_fit::fit_magic_formula(data, opt);
  // Ceres may even call this CONVERGENCE (an infinite cost does not change): the report
  // must not be usable all the same.
  EXPECT_FALSE(failed.usable()) << tire_fit::format_fit_report(failed);
  EXPECT_NE(tire_fit::format_fit_report(failed).find("not usable"), std::string::npos);

  opt.fy_sigma_N = 20.0;
  opt.max_iterations = 1;
  const tire_fit::FitReport stopped = tire_fit::fit_magic_formula(data, opt);
  EXPECT_EQ(stopped.termination, "NO_CONVERGENCE") << tire_fit::format_fit_report(stopped);
  EXPECT_FALSE(stopped.usable());
  ASSERT_FALSE(stopped.problems.empty());
  EXPECT_NE(stopped.problems.front().find("iteration limit"), std::string::npos) << stopped.problems.front();

  opt.max_iterations = 200;
  const tire_fit::FitReport good = tire_fit::fit_magic_formula(data, opt);
  EXPECT_TRUE(good.usable()) << tire_fit::format_fit_report(good);
}

}  // namespace
