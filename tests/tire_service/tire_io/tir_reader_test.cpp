// .tir reader and Magic Formula .tir reading/writing: the three MFeval fixture files, the
// grammar (comments, quotes, tables, CRLF), errors naming file/line/key, exact round trip.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "deckhand/tire_io/tir_magic_formula.hpp"
#include "deckhand/tire_io/tir_reader.hpp"
#include "deckhand/tire_io/tire_file_error.hpp"
#include "deckhand/tire_io/tire_loader.hpp"

#include <fstream>
#include <sstream>

namespace deckhand::tire_io {
namespace {

std::string fixture(const std::string& v) {
  return std::string(DECKHAND_TEST_DATA_DIR) + "/tir/MagicFormula" + v + "_Parameters.tir";
}

// Minimal valid file; `extra` is appended.
std::string minimal(const std::string& extra = "") {
  return "[UNITS]\nLENGTH = 'meter'\n[VERTICAL]\nFNOMIN = 4000\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n" + extra;
}

// Runs f, expects a TireFileError, returns it.
template <class F>
TireFileError expect_error(F&& f) {
  try {
    f();
  } catch (const TireFileError& e) {
    return e;
  }
  ADD_FAILURE() << "no TireFileError thrown";
  return TireFileError("", 0, "", "");
}

TEST(TirReader, ReadsTheMFevalFixtures) {
  const auto m61 = read_tir_magic_formula(fixture("61"));
  EXPECT_EQ(m61.FITTYP, 61);
  EXPECT_EQ(m61.TYRESIDE, "RIGHT");
  EXPECT_DOUBLE_EQ(m61.FNOMIN, 6752.0);
  EXPECT_DOUBLE_EQ(m61.UNLOADED_RADIUS, 0.3943);
  EXPECT_DOUBLE_EQ(m61.PKY1, -28.3155);
  EXPECT_DOUBLE_EQ(m61.PKY4, 2.7364);
  EXPECT_DOUBLE_EQ(m61.QDZ8, -0.34545);
  EXPECT_DOUBLE_EQ(m61.PDYP1, 0.4);
  EXPECT_DOUBLE_EQ(m61.QCRP2, 0.1);
  EXPECT_DOUBLE_EQ(m61.LATERAL_STIFFNESS, 189871.776);
  EXPECT_DOUBLE_EQ(m61.IYY, 0.7);   // [INERTIA] MASS/IYY, not [UNITS] MASS = 'kg'
  EXPECT_DOUBLE_EQ(m61.MASS, 17.451);
  EXPECT_DOUBLE_EQ(m61.reference_mu, 1.0);   // no [DECKHAND] section

  const auto m52 = read_tir_magic_formula(fixture("52"));
  EXPECT_EQ(m52.FITTYP, 6);
  EXPECT_DOUBLE_EQ(m52.FNOMIN, 9416.6);
  EXPECT_DOUBLE_EQ(m52.PTY1, 1.6245);
  EXPECT_DOUBLE_EQ(m52.PTX2, -6.148e-4);
  EXPECT_DOUBLE_EQ(m52.PKY6, 0.0);      // MF 6.1 key absent: neutral default
  EXPECT_DOUBLE_EQ(m52.PDYP1, 0.0);

  const auto m62 = read_tir_magic_formula(fixture("62"));
  EXPECT_EQ(m62.FITTYP, 62);
  EXPECT_GT(m62.FNOMIN, 0.0);
}

TEST(TirReader, KeepsUnknownSectionsKeysAndTables) {
  const TirFile f = TirFile::read(fixture("52"));
  const TirSection* shape = f.section("shape");
  ASSERT_NE(shape, nullptr);
  EXPECT_EQ(shape->table_lines.size(), 5u);   // {radial width} and four rows
  const TirEntry* e = f.find("model", "property_file_format");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->value, "USER");
  EXPECT_TRUE(e->quoted);
  EXPECT_GT(e->line, 0);
  ASSERT_NE(f.find("SCALING_COEFFICIENTS", "LGAY"), nullptr);   // MF 5.2 key, kept
}

TEST(TirReader, ParsesCommentsQuotesAndWindowsLineEnds) {
  const std::string text =
      "$ header comment\r\n! another comment\r\n[MODEL]\r\nTYRESIDE = 'LEFT' $ side\r\n"
      "NAME = \"a b\"\r\nX = -6.148E-4   $ exponent\r\n\r\n[OTHER]\r\nX = 2\r\n";
  const TirFile f = TirFile::parse(text, "mem.tir");
  EXPECT_EQ(f.find("MODEL", "TYRESIDE")->value, "LEFT");
  EXPECT_EQ(f.find("MODEL", "NAME")->value, "a b");
  EXPECT_DOUBLE_EQ(f.number(*f.find("MODEL", "X")), -6.148e-4);
  EXPECT_EQ(f.find("MODEL", "X")->line, 6);
  EXPECT_DOUBLE_EQ(*f.optional_number("OTHER", "X"), 2.0);   // same key in another section is fine
  EXPECT_FALSE(f.optional_number("OTHER", "Y").has_value());
}

TEST(TirReader, DuplicateKeyNamesFileLineAndKey) {
  const auto e = expect_error([] { TirFile::parse("[A]\nK = 1\nk = 2\n", "dup.tir"); });
  EXPECT_EQ(e.file(), "dup.tir");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "k");
}

TEST(TirReader, MalformedLinesAreErrors) {
  EXPECT_EQ(expect_error([] { TirFile::parse("[A]\nK = 1\nthis is not a key\n", "m.tir"); }).line(), 3);
  EXPECT_EQ(expect_error([] { TirFile::parse("[A\nK = 1\n", "m.tir"); }).line(), 1);
  EXPECT_EQ(expect_error([] { TirFile::parse("K = 1\n", "m.tir"); }).key(), "K");
  EXPECT_EQ(expect_error([] { TirFile::parse("[A]\nK = 'open\n", "m.tir"); }).line(), 2);
  EXPECT_EQ(expect_error([] { TirFile::parse("[A]\nK =\n", "m.tir"); }).key(), "K");
}

TEST(TirReader, NonNumericCoefficientNamesLineAndKey) {
  const auto e = expect_error([] { parse_tir_magic_formula(minimal("[LATERAL_COEFFICIENTS]\nPKY1 = abc\n"), "n.tir"); });
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.key(), "PKY1");
  EXPECT_NE(std::string(e.what()).find("n.tir:8"), std::string::npos);
}

TEST(TirReader, MissingRequiredKeysAreErrors) {
  EXPECT_EQ(expect_error([] { parse_tir_magic_formula("[DIMENSION]\nUNLOADED_RADIUS = 0.3\n", "r.tir"); }).key(),
            "FNOMIN");
  EXPECT_EQ(expect_error([] { parse_tir_magic_formula("[VERTICAL]\nFNOMIN = 100\n", "r.tir"); }).key(),
            "UNLOADED_RADIUS");
  EXPECT_EQ(expect_error([] { parse_tir_magic_formula(minimal("[DECKHAND]\nREFERENCE_MU = 0\n"), "r.tir"); }).key(),
            "REFERENCE_MU");
  EXPECT_EQ(expect_error([] { read_tir_magic_formula("/nonexistent/x.tir"); }).file(), "/nonexistent/x.tir");
}

TEST(TirReader, NonSiUnitsAreRejected) {
  const auto e = expect_error([] {
    parse_tir_magic_formula("[UNITS]\nLENGTH = 'mm'\n[VERTICAL]\nFNOMIN = 4000\n[DIMENSION]\nUNLOADED_RADIUS = 300\n",
                            "u.tir");
  });
  EXPECT_EQ(e.key(), "LENGTH");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NO_THROW(parse_tir_magic_formula(minimal(), "ok.tir"));
}

TEST(TirMagicFormula, WriteThenReadIsExact) {
  for (const char* v : {"52", "61", "62"}) {
    auto c = read_tir_magic_formula(fixture(v));
    c.reference_mu = 0.9;
    c.TYRESIDE = "LEFT";
    const std::string path = std::string(::testing::TempDir()) + "/roundtrip_" + v + ".tir";
    write_tir_magic_formula(path, c, "round trip\nsecond line");
    const auto back = read_tir_magic_formula(path);
    EXPECT_EQ(back.FITTYP, c.FITTYP);
    EXPECT_EQ(back.TYRESIDE, c.TYRESIDE);
    EXPECT_EQ(back.reference_mu, c.reference_mu);
#define DECKHAND_MF_EXPECT_SAME(section, name, default_value, description) EXPECT_EQ(back.name, c.name) << #name;
    DECKHAND_MF_NUMERIC_COEFFICIENTS(DECKHAND_MF_EXPECT_SAME)
#undef DECKHAND_MF_EXPECT_SAME
    // The written file has the standard sections.
    const TirFile f = TirFile::read(path);
    for (const char* s : {"MDI_HEADER", "UNITS", "MODEL", "DIMENSION", "VERTICAL", "STRUCTURAL",
                          "SCALING_COEFFICIENTS", "LONGITUDINAL_COEFFICIENTS", "LATERAL_COEFFICIENTS",
                          "ALIGNING_COEFFICIENTS", "TURNSLIP_COEFFICIENTS", "DECKHAND"}) {
      EXPECT_NE(f.section(s), nullptr) << s;
    }
    std::remove(path.c_str());
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = std::string(::testing::TempDir()) + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(TirReader, NanInfAndHexValuesAreNotNumbers) {
  for (const char* v : {"nan", "NaN", "inf", "-inf", "infinity", "0x1p3", "1e999", "1.5abc"}) {
    const auto e = expect_error([&] { parse_tir_magic_formula(minimal(std::string("[LATERAL_COEFFICIENTS]\nPDY1 = ") + v + "\n"), "v.tir"); });
    EXPECT_EQ(e.key(), "PDY1") << v;
    EXPECT_EQ(e.line(), 8) << v;
  }
}

TEST(TirReader, AbsurdFiniteValuesNameTheKeyAndTheAllowedRange) {
  const auto e = expect_error([] { parse_tir_magic_formula(minimal("[LATERAL_COEFFICIENTS]\nPDY1 = 1e308\n"), "a.tir"); });
  EXPECT_EQ(e.key(), "PDY1");
  EXPECT_NE(std::string(e.what()).find("[-1e+06, 1e+06]"), std::string::npos) << e.what();
  const auto load = expect_error([] { parse_tir_magic_formula("[VERTICAL]\nFNOMIN = 1e9\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n", "l.tir"); });
  EXPECT_EQ(load.key(), "FNOMIN");
  EXPECT_NE(std::string(load.what()).find("normal load"), std::string::npos) << load.what();
  // "0 = not given" in a key whose neutral value is 0 stays accepted (files write MASS = 0).
  EXPECT_NO_THROW(parse_tir_magic_formula(minimal("[INERTIA]\nMASS = 0\n"), "m.tir"));
}

TEST(TirReader, TruncatedFileIsRefusedByTheLoaderNamingAMissingKey) {
  // The shipped main-wheel file cut after its first 60 lines: the force coefficients are gone.
  const std::string full = read_text(std::string(DECKHAND_SOURCE_DIR) + "/data/tires/seahawk_main.tir");
  std::istringstream in(full);
  std::string cut, line;
  for (int i = 0; i < 60 && std::getline(in, line); ++i) cut += line + "\n";
  const std::string path = write_text("truncated.tir", cut);
  EXPECT_NO_THROW(read_tir_magic_formula(path));  // as written: what it has
  const auto e = expect_error([&] { load_tire_data(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_NE(std::string(e.what()).find("required key missing"), std::string::npos) << e.what();
  EXPECT_FALSE(e.key().empty());
  EXPECT_NO_THROW(load_tire_data(write_text("full.tir", full)));
}

TEST(TirReader, ZeroPeakFrictionIsRefusedByTheLoader) {
  std::string text = read_text(std::string(DECKHAND_SOURCE_DIR) + "/data/tires/seahawk_main.tir");
  const auto at = text.find("\nPDY1 ");
  ASSERT_NE(at, std::string::npos);
  const auto eol = text.find('\n', at + 1);
  text.replace(at, eol - at, "\nPDY1 = 0");
  const auto e = expect_error([&] { load_tire_data(write_text("zero_pdy1.tir", text)); });
  EXPECT_NE(std::string(e.what()).find("PDY1"), std::string::npos) << e.what();
}

TEST(TirReader, DuplicateSectionNamesBothLines) {
  const auto e = expect_error([] { TirFile::parse("[A]\nK = 1\n[B]\n[a]\n", "dup.tir"); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("first at line 1"), std::string::npos) << e.what();
}

TEST(TirReader, DuplicateKeyChecksRestartInEachSectionAfterALargeOne) {
  // The key set is reset at each section: after 1000 keys in [A], the same names in [B]
  // are fine, but a repeat inside [B] (other case) is still found, naming its first line.
  std::string text = "[A]\n";
  for (int i = 0; i < 1000; ++i) text += "K" + std::to_string(i) + " = 1\n";
  text += "[B]\nK1 = 2\nK999 = 3\n";
  const TirFile f = TirFile::parse(text, "big.tir");
  EXPECT_EQ(f.section("A")->entries.size(), 1000u);
  EXPECT_DOUBLE_EQ(*f.optional_number("B", "K999"), 3.0);
  const auto e = expect_error([&] { TirFile::parse(text + "k1 = 4\n", "big.tir"); });
  EXPECT_EQ(e.line(), 1005);
  EXPECT_EQ(e.key(), "k1");
  EXPECT_NE(std::string(e.what()).find("first at line 1003"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace deckhand::tire_io
