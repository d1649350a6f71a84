#include "deckhand/numeric/require.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace {

using deckhand::numeric::require_positive;

TEST(RequirePositive, AcceptsPositiveFiniteValues) {
  EXPECT_NO_THROW(require_positive(1e-300, "ctx", "x"));
  EXPECT_NO_THROW(require_positive(5.0, "ctx", "x"));
}

TEST(RequirePositive, RejectsZeroNegativeNanAndInfinity) {
  for (double v : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(require_positive(v, "ctx", "x"), std::invalid_argument) << v;
  }
}

TEST(RequirePositive, MessageNamesContextAndField) {
  try {
    require_positive(-2.0, "brush model", "width_m");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("brush model"), std::string::npos) << what;
    EXPECT_NE(what.find("width_m"), std::string::npos) << what;
    EXPECT_NE(what.find("-2"), std::string::npos) << what;
  }
}

}  // namespace
