#include "deckhand/config/plausible.hpp"

#include "deckhand/config/decimal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace deckhand::config {
namespace {

constexpr auto kAll = static_cast<int>(Quantity::kCount_);

TEST(Plausible, EveryQuantityHasANamedNonEmptyRange) {
  for (int i = 0; i < kAll; ++i) {
    const QuantityInfo& r = info(static_cast<Quantity>(i));
    EXPECT_FALSE(r.name.empty()) << i;
    EXPECT_FALSE(r.basis.empty()) << r.name;
    EXPECT_TRUE(std::isfinite(r.min) && std::isfinite(r.max)) << r.name;
    EXPECT_LT(r.min, r.max) << r.name;
  }
}

TEST(Plausible, RefusesNonFiniteValuesOfEveryQuantity) {
  for (int i = 0; i < kAll; ++i) {
    const auto q = static_cast<Quantity>(i);
    for (double v : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
      const auto bad = check(q, v);
      ASSERT_TRUE(bad.has_value()) << info(q).name << " accepted " << v;
      EXPECT_EQ(bad->kind, Implausible::Kind::kNotFinite);
    }
  }
}

TEST(Plausible, RefusesTheLargestFiniteDoubleEverywhere) {
  // The value of issue 9 that passed the NaN/inf checks.
  for (int i = 0; i < kAll; ++i) {
    const auto q = static_cast<Quantity>(i);
    EXPECT_TRUE(check(q, 1e308).has_value()) << info(q).name;
    EXPECT_TRUE(check(q, -1e308).has_value()) << info(q).name;
  }
}

TEST(Plausible, BoundsAreInclusiveUnlessTheMinimumIsExclusive) {
  for (int i = 0; i < kAll; ++i) {
    const auto q = static_cast<Quantity>(i);
    const QuantityInfo& r = info(q);
    EXPECT_FALSE(check(q, r.max).has_value()) << r.name;
    EXPECT_TRUE(check(q, std::nextafter(r.max, 2.0 * r.max + 1.0)).has_value()) << r.name;
    EXPECT_EQ(check(q, r.min).has_value(), r.min_exclusive) << r.name;
    EXPECT_TRUE(check(q, std::nextafter(r.min, r.min - 1.0)).has_value()) << r.name;
  }
}

TEST(Plausible, TypicalSeahawkValuesPass) {
  EXPECT_FALSE(check(Quantity::kMass_kg, 9900.0));
  EXPECT_FALSE(check(Quantity::kLoad_N, 38000.0));
  EXPECT_FALSE(check(Quantity::kFriction, 0.9));
  EXPECT_FALSE(check(Quantity::kDuration_s, 60.0));
  EXPECT_FALSE(check(Quantity::kRate_Hz, 1000.0));
  EXPECT_FALSE(check(Quantity::kNoiseForce_N, 60.0));
  EXPECT_FALSE(check(Quantity::kTolerance, 1e-6));
}

TEST(Plausible, NoiseSigmasAndDurationsMustBePositive) {
  EXPECT_TRUE(check(Quantity::kNoiseForce_N, 0.0));
  EXPECT_TRUE(check(Quantity::kNoiseAngle_deg, -0.05));
  EXPECT_TRUE(check(Quantity::kDuration_s, 0.0));
  EXPECT_TRUE(check(Quantity::kRate_Hz, 0.0));
  EXPECT_TRUE(check(Quantity::kFriction, -1.0));
}

TEST(Plausible, MessageNamesTheQuantityTheValueAndTheRange) {
  const auto bad = check(Quantity::kForce_N, 1e308);
  ASSERT_TRUE(bad);
  const std::string msg = describe(*bad);
  EXPECT_NE(msg.find("1e+308"), std::string::npos) << msg;
  EXPECT_NE(msg.find("force"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[-1e+07, 1e+07] N"), std::string::npos) << msg;
  EXPECT_EQ(range_text(Quantity::kDuration_s), "(0, 100000] s");
}

TEST(Decimal, AcceptsPlainDecimalsOnly) {
  double v = 0.0;
  for (const char* ok : {"0", "-1", "+2.5", ".5", "5.", "1e3", "-6.148E-4", "1E+2"}) {
    EXPECT_EQ(parse_decimal(ok, v), DecimalStatus::kOk) << ok;
  }
  EXPECT_EQ(parse_decimal("+2.5", v), DecimalStatus::kOk);
  EXPECT_DOUBLE_EQ(v, 2.5);
  for (const char* bad : {"", "+", "-", ".", "e5", "1e", "1e+", "nan", "NaN", "inf", "-inf", "infinity", "0x1p3",
                          "1.5abc", "1,5", " 1", "1 ", "--1", "1.2.3"}) {
    EXPECT_EQ(parse_decimal(bad, v), DecimalStatus::kNotANumber) << bad;
  }
  EXPECT_EQ(parse_decimal("1e999", v), DecimalStatus::kOutOfRange);
  EXPECT_EQ(parse_decimal("-1e999", v), DecimalStatus::kOutOfRange);
}

}  // namespace
}  // namespace deckhand::config
