#include "deckhand/config/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace deckhand::config {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path, void (*fn)(YamlMap&)) {
  try {
    YamlMap m = YamlMap::load_file(path);
    fn(m);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ReadsNestedValuesAndRejectsUnknownKeys) {
  const auto path = write_temp("ok.yaml", "a_m: 1.5\nsub:\n  b_N: 2\nextra: 3\n");
  YamlMap m = YamlMap::load_file(path);
  EXPECT_DOUBLE_EQ(m.number("a_m"), 1.5);
  YamlMap sub = m.map("sub");
  EXPECT_DOUBLE_EQ(sub.number("b_N"), 2.0);
  sub.finish();
  try {
    m.finish();
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "extra");
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(YamlReader, MissingKeyNamesTheDottedPath) {
  const auto path = write_temp("missing.yaml", "sub:\n  b_N: 2\n");
  const std::string msg = error_of(path, [](YamlMap& m) { m.map("sub").number("c_N"); });
  EXPECT_NE(msg.find("sub.c_N"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST(YamlReader, RejectsNaNInfAndOutOfRangeWithLine) {
  const auto path = write_temp("bad.yaml", "ok: 1\nmass_kg: -3\nk: .nan\nq: .inf\nword: abc\n");
  EXPECT_NE(error_of(path, [](YamlMap& m) { m.number("mass_kg", Range::positive()); }).find(":2: mass_kg"),
            std::string::npos);
  EXPECT_NE(error_of(path, [](YamlMap& m) { m.number("k"); }).find(":3: k"), std::string::npos);
  EXPECT_NE(error_of(path, [](YamlMap& m) { m.number("q"); }).find(":4: q"), std::string::npos);
  EXPECT_NE(error_of(path, [](YamlMap& m) { m.number("word"); }).find("abc"), std::string::npos);
}

TEST(YamlReader, SyntaxErrorAndMissingFileNameTheFile) {
  const auto path = write_temp("syntax.yaml", "a: [1, 2\nb: 3\n");
  EXPECT_NE(error_of(path, [](YamlMap&) {}).find("syntax"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/x.yaml", [](YamlMap&) {}).find("/nonexistent/x.yaml"), std::string::npos);
}

TEST(YamlReader, MissingKeyHintsAtTheSameQuantityInAnotherUnit) {
  const auto path = write_temp("units.yaml", "pose:\n  heading_rad: 0.4\n  trail_ft: 0.5\n  stiffness_N_per_mm: 3\n");
  const std::string heading = error_of(path, [](YamlMap& m) { m.map("pose").number("heading_deg"); });
  EXPECT_NE(heading.find("pose.heading_deg: missing key (found 'heading_rad'"), std::string::npos) << heading;
  const std::string trail = error_of(path, [](YamlMap& m) { m.map("pose").number("trail_m"); });
  EXPECT_NE(trail.find("found 'trail_ft'"), std::string::npos) << trail;
  // Multi-segment units (N_per_m against N_per_mm) are the same quantity too.
  const std::string k = error_of(path, [](YamlMap& m) { m.map("pose").number("stiffness_N_per_m"); });
  EXPECT_NE(k.find("found 'stiffness_N_per_mm'"), std::string::npos) << k;
  // A different quantity that merely shares a prefix is no hint.
  const std::string other = error_of(path, [](YamlMap& m) { m.map("pose").number("heave_m"); });
  EXPECT_NE(other.find("missing key"), std::string::npos) << other;
  EXPECT_EQ(other.find("found"), std::string::npos) << other;
}

TEST(YamlReader, RawNodesAreMarkedReadAndFailAtTheirOwnLine) {
  const auto path = write_temp("raw.yaml", "mu: dry\ntable:\n  - [0, 0.9]\n  - [1, oops]\n");
  YamlMap m = YamlMap::load_file(path);
  EXPECT_EQ(m.node("mu").Scalar(), "dry");
  const YAML::Node tab = m.node("table");
  EXPECT_DOUBLE_EQ(m.number_at(tab[0][1], "table"), 0.9);
  EXPECT_NO_THROW(m.finish());  // both keys were read through node()
  try {
    m.number_at(tab[1][1], "table");
    FAIL() << "bad scalar accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "table");
    EXPECT_NE(e.reason().find("oops"), std::string::npos) << e.reason();
  }
  try {
    m.fail_at(tab[1], "table", "expected [t_s, mu]");
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.reason(), "expected [t_s, mu]");
  }
}

TEST(YamlReader, RangeErrorsSayPositiveOrNotNegativeAndListEntriesNameTheirIndex) {
  const auto path = write_temp("range.yaml", "a_m: 0\nb_m: -1\nys_m:\n  - 1\n  - -2\n");
  const std::string a = error_of(path, [](YamlMap& m) { m.number("a_m", Range::positive()); });
  EXPECT_NE(a.find("must be positive, got 0"), std::string::npos) << a;
  EXPECT_NE(a.find("out of range"), std::string::npos) << a;
  const std::string b = error_of(path, [](YamlMap& m) { m.number("b_m", Range::non_negative()); });
  EXPECT_NE(b.find("must not be negative"), std::string::npos) << b;
  const std::string ys = error_of(path, [](YamlMap& m) { m.numbers("ys_m", Range::non_negative()); });
  EXPECT_NE(ys.find(":5: ys_m[1]"), std::string::npos) << ys;
}

TEST(YamlReader, KeysInFileOrderAndNonMappingsRejected) {
  const auto path = write_temp("keys.yaml", "effects:\n  zeta: {}\n  alpha: {}\nlist: [1, 2]\n");
  YamlMap m = YamlMap::load_file(path);
  YamlMap e = m.map("effects");
  EXPECT_EQ(e.keys(), (std::vector<std::string>{"zeta", "alpha"}));
  try {
    YamlMap(m.node("list"), path, "list");
    FAIL() << "a sequence accepted as a mapping";
  } catch (const ConfigError& err) {
    EXPECT_EQ(err.key(), "list");
    EXPECT_EQ(err.line(), 4);
  }
}

TEST(YamlReader, DuplicateKeysAreRefusedAtAnyDepthNamingBothLines) {
  const auto top = write_temp("dup_top.yaml", "a_m: 1\nb_m: 2\na_m: 3\n");
  try {
    YamlMap::load_file(top);
    FAIL() << "a repeated top-level key accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "a_m");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("first at line 1"), std::string::npos) << e.what();
  }
  const auto nested = write_temp("dup_nested.yaml", "list:\n  - {x_m: 1, x_m: 2}\n");
  try {
    YamlMap::load_file(nested);
    FAIL() << "a repeated key inside a list entry accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "list[0].x_m");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(YamlReader, ComplexKeysAndExplodingAliasesAreRefused) {
  const std::string complex_key = "? [a, b]\n: 1\n";
  EXPECT_THROW(YamlMap::parse(complex_key, "complex.yaml"), ConfigError);
  // Ten levels of ten aliases each: 1e10 nodes when expanded.
  std::string laughs = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 10; ++i) {
    const std::string p = "*l" + std::to_string(i - 1);
    laughs += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + p;
    for (int k = 1; k < 10; ++k) laughs += ", " + p;
    laughs += "]\n";
  }
  try {
    YamlMap::parse(laughs, "laughs.yaml");
    FAIL() << "an exponential alias document accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
}

TEST(YamlReader, QuantityRangeIsCheckedWithTheKeysOwnRange) {
  YamlMap m = YamlMap::parse("duration_s: 1e20\nmu: 0.9\nmass_kg: 1e308\nrate_hz: 0\n", "q.yaml");
  try {
    m.number("duration_s", Quantity::kDuration_s, Range::positive());
    FAIL() << "1e20 s accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "duration_s");
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("(0, 100000] s"), std::string::npos) << e.what();
  }
  EXPECT_DOUBLE_EQ(m.number("mu", Quantity::kFriction, Range::positive()), 0.9);
  EXPECT_THROW(m.number("mass_kg", Quantity::kMass_kg), ConfigError);
  EXPECT_THROW(m.number("rate_hz", Quantity::kRate_Hz), ConfigError);
}

}  // namespace
}  // namespace deckhand::config
