// Magic Formula against an outside reference: MFeval 4.0 values for the three .tir fixtures
// (tests/data/mfeval/NOTICE.md, tests/data/tir/NOTICE.md).
//
// Axis mapping (magic_formula.hpp, docs/conventions.md): MFeval is in ISO-W (y left, z up), the
// project in W (y right, z down): Fx = Fx_ISO, Fy = -Fy_ISO, Mz = -Mz_ISO, and at zero camber our
// spin is phi = -phit (MFeval's input turn slip). alpha and gamma are the same angles in both.
// MFeval use mode x1x takes alpha* = alpha, gamma* = gamma (MfSlipArguments::angle); x2x takes the
// book's alpha* = tan(alpha), gamma* = sin(gamma) (MfSlipArguments::tangent, the project's model).
// Tolerance: 1e-5 of the peak |value| of the sweep a row belongs to.
// Where MFeval departs from Pacejka's equations (docs/mf_turn_slip.md) the check is against the
// book's value, built from MFeval's own output columns, and the reason is written beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "deckhand/tire_io/tir_magic_formula.hpp"
#include "deckhand/tire_model/magic_formula.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::tire_model {
namespace {

using deckhand::numeric::kPi;
constexpr double kRelTol = 1e-5;   // of the sweep's peak

std::string data_path(const std::string& name) { return std::string(DECKHAND_TEST_DATA_DIR) + "/" + name; }

// One MFeval output row, ISO-W axes, angles in rad.
struct Row {
  std::string tir, tag;
  int use_mode = 0;
  double fz = 0, kappa = 0, alpha = 0, gamma = 0, phit = 0, vx = 0;
  double fx = 0, fy = 0, mz = NAN, trail = NAN, mzr = NAN;
  bool turn_slip() const { return use_mode % 10 == 2; }
  bool tangent() const { return (use_mode / 10) % 10 == 2; }
  // Rows of one sweep share the tire, use mode, load, camber and turn slip.
  std::string sweep() const {
    std::ostringstream os;
    os << tir << ' ' << use_mode << ' ' << fz << ' ' << gamma << ' ' << phit << ' ' << vx;
    return os.str();
  }
};

std::vector<Row> read_rows(const std::string& file) {
  std::ifstream in(data_path("mfeval/" + file));
  if (!in) throw std::runtime_error("cannot open " + file);
  std::string line;
  std::getline(in, line);
  std::map<std::string, size_t> col;
  {
    std::stringstream ss(line);
    std::string name;
    for (size_t i = 0; std::getline(ss, name, ','); ++i) col[name] = i;
  }
  auto has = [&](const char* n) { return col.count(n) > 0; };
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    auto num = [&](const char* n) { return std::stod(c.at(col.at(n))); };
    Row r;
    r.tir = c.at(col.at("tir"));
    r.use_mode = std::stoi(c.at(col.at("use_mode")));
    if (has("tag")) r.tag = c.at(col.at("tag"));
    r.fz = num("fz_N");
    r.kappa = num("kappa");
    r.alpha = has("alpha_rad") ? num("alpha_rad") : num("alpha_deg") * kPi / 180.0;
    r.gamma = has("gamma_rad") ? num("gamma_rad") : num("gamma_deg") * kPi / 180.0;
    r.phit = has("phit_per_m") ? num("phit_per_m") : 0.0;
    r.vx = num("vx_mps");
    r.fx = num("fx_N");
    r.fy = num("fy_N");
    if (has("mz_Nm")) {
      r.mz = num("mz_Nm");   // "NaN" parses to NaN
      r.trail = num("trail_m");
      r.mzr = num("mzr_Nm");
    }
    rows.push_back(r);
  }
  return rows;
}

const MagicFormulaCoefficients& fixture_tire(const std::string& tir) {
  static std::map<std::string, MagicFormulaCoefficients> cache;
  auto it = cache.find(tir);
  if (it == cache.end()) it = cache.emplace(tir, tire_io::read_tir_magic_formula(data_path("tir/" + tir))).first;
  return it->second;
}

std::unique_ptr<SteadyStateModel> model_for(const MagicFormulaCoefficients& mf, const Row& r) {
  TireData d;
  d.mf = mf;
  return make_magic_formula_model(d, r.tangent() ? MfSlipArguments::tangent : MfSlipArguments::angle);
}

// The project's result at a row's operating point, mapped back to ISO-W.
ForceMoment evaluate_iso(const SteadyStateModel& m, const Row& r, double phi_per_m) {
  SlipInputs in;
  in.fz_N = r.fz;
  in.kappa = r.kappa;
  in.alpha_rad = r.alpha;
  in.gamma_rad = r.gamma;
  in.phi_per_m = phi_per_m;
  in.mu = 1.0;   // the files' own surface (no REFERENCE_MU: 1)
  in.vcx_mps = r.vx;
  SteadyStateOptions o;
  o.turn_slip = r.turn_slip();
  ForceMoment f = m.evaluate(in, o);
  f.fy_N = -f.fy_N;
  f.mz_Nm = -f.mz_Nm;
  return f;
}

std::map<std::string, ForceMoment> sweep_peaks(const std::vector<Row>& rows) {
  std::map<std::string, ForceMoment> peak;
  for (const Row& r : rows) {
    ForceMoment& p = peak[r.sweep()];
    p.fx_N = std::max(p.fx_N, std::abs(r.fx));
    p.fy_N = std::max(p.fy_N, std::abs(r.fy));
    if (!std::isnan(r.mz)) p.mz_Nm = std::max(p.mz_Nm, std::abs(r.mz));
  }
  return peak;
}

const char* const kSweepFiles[] = {"mfeval_golden_MF52.csv", "mfeval_golden_MF52_vx15.csv", "mfeval_golden_MF61.csv",
                                   "mfeval_golden_MF62.csv", "mfeval_golden_checks.csv"};

// Fx and Fy, every row of every file (pure and combined slip, three loads, camber, turn slip,
// the points at and around the curve shifts, the fine alpha sweep): the book and MFeval agree.
TEST(MfevalReference, ForcesAgreeOnEveryRowOfTheThreeTires) {
  int compared = 0;
  for (const char* file : kSweepFiles) {
    const std::vector<Row> rows = read_rows(file);
    const auto peak = sweep_peaks(rows);
    std::map<std::string, std::unique_ptr<SteadyStateModel>> models;
    for (const Row& r : rows) {
      auto& m = models[r.tir + std::to_string(r.use_mode)];
      if (!m) m = model_for(fixture_tire(r.tir), r);
      const ForceMoment f = evaluate_iso(*m, r, -r.phit);
      const ForceMoment& p = peak.at(r.sweep());
      EXPECT_NEAR(f.fx_N, r.fx, kRelTol * p.fx_N) << file << ' ' << r.sweep() << " kappa " << r.kappa << " alpha " << r.alpha;
      EXPECT_NEAR(f.fy_N, r.fy, kRelTol * p.fy_N) << file << ' ' << r.sweep() << " kappa " << r.kappa << " alpha " << r.alpha;
      ++compared;
    }
  }
  EXPECT_GT(compared, 20000);   // all five files were read
}

// Mz without turn slip: use mode 211 (alpha* = alpha) agrees directly. Use mode 121 (alpha* =
// tan(alpha)) is compared with the book's value: MFeval multiplies Dr (4.E47) by cos(alpha*) =
// cos(tan(alpha)) where the book has cos(alpha); without turn slip Mzr is proportional to Dr, so
// the book's Mz is MFeval's plus Mzr_MFeval (cos(alpha) / cos(tan(alpha)) - 1), from its Mzr column.
TEST(MfevalReference, AligningMomentAgreesWithoutTurnSlip) {
  int compared_121 = 0, compared_211 = 0;
  for (const char* file : kSweepFiles) {
    const std::vector<Row> rows = read_rows(file);
    const auto peak = sweep_peaks(rows);
    std::map<std::string, std::unique_ptr<SteadyStateModel>> models;
    for (const Row& r : rows) {
      if (std::isnan(r.mz) || r.turn_slip()) continue;
      auto& m = models[r.tir + std::to_string(r.use_mode)];
      if (!m) m = model_for(fixture_tire(r.tir), r);
      const double mz = evaluate_iso(*m, r, 0.0).mz_Nm;
      double book = r.mz;
      if (r.tangent()) {
        book += r.mzr * (std::cos(r.alpha) / std::cos(std::tan(r.alpha)) - 1.0);
        ++compared_121;
      } else {
        ++compared_211;
      }
      EXPECT_NEAR(mz, book, kRelTol * peak.at(r.sweep()).mz_Nm) << file << ' ' << r.sweep() << " kappa " << r.kappa
                                                                << " alpha " << r.alpha;
    }
  }
  EXPECT_GT(compared_121, 100);
  EXPECT_GT(compared_211, 1000);
}

// Mz with turn slip (use mode 212, FNOMIN, zero camber and kappa), against the book's value:
//  - phit = 0: MFeval returns NaN (its zeta7 = 2/pi acos(Mzp90/|Drp|) is 0/0). The book's eps_r in
//    4.104 gives zeta7 = 1: Mz is the turn-slip-off value, MFeval's 211 row at the same alpha.
//  - phit != 0, three departures of MFeval (docs/mf_turn_slip.md):
//    (a) Fy' of 4.E74: MFeval leaves turn slip on in its Fy0(gamma = 0) (Fy' = Fy of the 212 row), the
//        book takes Fy0 at gamma = phi = 0 (Fy of the 211 row): the book's Mz_ISO is MFeval's
//        - t (Fy_211 - Fy_212), t from MFeval's trail column (4.E73, the same in both);
//    (b) Kzgr0 of 4.99: MFeval computes Fz R0 (QDZ8 QDZ9 dfz + QDZ10 + QDZ11 dfz |gamma|) where the book
//        has Fz R0 (QDZ8 + QDZ9 dfz + (QDZ10 + QDZ11 dfz) |gamma*|): at FNOMIN and zero camber QDZ10 in
//        place of QDZ8;
//    (c) Drp of 4.93: MFeval takes its input phit (= -phi) where the book takes the spin phi.
//    (b) and (c) together make MFeval's Drp the book's Drp of the tire with QDZ8 = -QDZ10 (QDZ8 enters
//    nothing else at zero camber, QDZ9 nothing at FNOMIN). With that tire and (a) the remaining
//    turn-slip chain (zeta2..zeta7, Mzp_inf, Mzp90, DDrp, BDrp with eps_gamma) must agree to 1e-5.
//    The book's own turn-slip moment is tested against physics in magic_formula_test.cpp
//    (spin moment = camber residual torque through spin, opposes the spin, saturates at Mzp_inf).
TEST(MfevalReference, TurnSlipMomentIsTheBooksWithMfevalDeparturesExplained) {
  for (const char* file : {"mfeval_golden_MF61.csv", "mfeval_golden_MF62.csv"}) {
    const std::vector<Row> rows = read_rows(file);
    const auto peak = sweep_peaks(rows);
    const MagicFormulaCoefficients& mf = fixture_tire(rows.front().tir);
    std::map<double, const Row*> no_turn_slip;   // 211 rows at FNOMIN, zero camber and kappa, by alpha
    for (const Row& r : rows)
      if (r.use_mode == 211 && r.fz == mf.FNOMIN && r.gamma == 0.0 && r.kappa == 0.0) no_turn_slip[r.alpha] = &r;
    TireData book;
    book.mf = mf;
    TireData mfeval_drp = book;
    mfeval_drp.mf.QDZ8 = -mf.QDZ10;
    const auto m_book = make_magic_formula_model(book, MfSlipArguments::angle);
    const auto m_mfeval_drp = make_magic_formula_model(mfeval_drp, MfSlipArguments::angle);
    int zero_spin = 0, spinning = 0;
    for (const Row& r : rows) {
      if (r.use_mode != 212) continue;
      ASSERT_EQ(r.fz, mf.FNOMIN);
      ASSERT_EQ(r.gamma, 0.0);
      ASSERT_EQ(r.kappa, 0.0);
      const Row& off = *no_turn_slip.at(r.alpha);
      if (r.phit == 0.0) {
        EXPECT_TRUE(std::isnan(r.mz));   // MFeval's 0/0
        EXPECT_NEAR(evaluate_iso(*m_book, r, 0.0).mz_Nm, off.mz, kRelTol * peak.at(off.sweep()).mz_Nm) << r.alpha;
        ++zero_spin;
        continue;
      }
      const double book_fy_prime = r.mz - r.trail * (off.fy - r.fy);   // (a)
      EXPECT_NEAR(evaluate_iso(*m_mfeval_drp, r, -r.phit).mz_Nm, book_fy_prime, kRelTol * peak.at(r.sweep()).mz_Nm)
          << "phit " << r.phit << " alpha " << r.alpha;
      ++spinning;
    }
    EXPECT_EQ(zero_spin, 61);
    EXPECT_EQ(spinning, 3 * 61);
  }
}

}  // namespace
}  // namespace deckhand::tire_model
