// The fit's identifiability pieces against linear least squares, where everything is known in
// closed form: for residuals r = y - X b with unit weights the covariance is (X^T X)^-1; a column
// that is a multiple of another makes one direction undetermined and the later of the two is the
// one to drop; the pure-slip small-slip slope of a straight line is its slope.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <vector>

#include "identifiability.hpp"
#include "similarity_stiffness_fit.hpp"

namespace {

using namespace deckhand::tire_fit::detail;

Eigen::MatrixXd design(int rows) {
  Eigen::MatrixXd x(rows, 3);
  for (int i = 0; i < rows; ++i) {
    const double t = -1.0 + 2.0 * i / (rows - 1);
    x(i, 0) = 1.0;
    x(i, 1) = 1000.0 * t;      // very different units: the rank decision must not care
    x(i, 2) = t * t;
  }
  return x;
}

TEST(Identifiability, CovarianceOfAFullRankJacobianIsTheInverseNormalMatrix) {
  const Eigen::MatrixXd j = design(25);
  const Covariance c = pseudo_inverse_covariance(j);
  ASSERT_TRUE(c.ok);
  EXPECT_TRUE(c.full_rank);
  const Eigen::MatrixXd expected = (j.transpose() * j).inverse();
  for (int r = 0; r < 3; ++r) {
    EXPECT_FALSE(c.poorly_determined[static_cast<std::size_t>(r)]);
    for (int q = 0; q < 3; ++q) {
      EXPECT_NEAR(c.matrix[static_cast<std::size_t>(r * 3 + q)], expected(r, q), 1e-9 * std::abs(expected(r, r)));
    }
  }
  std::vector<int> members;
  EXPECT_EQ(undetermined_parameter(j, members), -1);
  EXPECT_TRUE(members.empty());
}

TEST(Identifiability, ACollinearPairIsUndeterminedAndTheLaterOneIsDropped) {
  Eigen::MatrixXd j(25, 4);
  j.leftCols(3) = design(25);
  j.col(3) = -0.5 * j.col(1);  // collinear with column 1
  const Covariance c = pseudo_inverse_covariance(j);
  ASSERT_TRUE(c.ok);
  EXPECT_FALSE(c.full_rank);
  EXPECT_TRUE(c.poorly_determined[1]);
  EXPECT_TRUE(c.poorly_determined[3]);
  EXPECT_FALSE(c.poorly_determined[0]);
  EXPECT_FALSE(c.poorly_determined[2]);
  std::vector<int> members;
  EXPECT_EQ(undetermined_parameter(j, members), 3);
  EXPECT_EQ(members, (std::vector<int>{1, 3}));
}

TEST(Identifiability, AZeroColumnIsUndeterminedOnItsOwn) {
  Eigen::MatrixXd j = design(25);
  j.col(2).setZero();
  std::vector<int> members;
  EXPECT_EQ(undetermined_parameter(j, members), 2);
  EXPECT_EQ(members, (std::vector<int>{2}));
  EXPECT_TRUE(pseudo_inverse_covariance(j).poorly_determined[2]);
}

TEST(SimilarityStiffnessFit, SmallSlipSlopeOfAStraightLineIsItsSlope) {
  std::vector<double> x, y;
  for (int i = -20; i <= 20; ++i) {
    x.push_back(0.01 * i);
    y.push_back(-3.0e5 * 0.01 * i + 40.0);
  }
  EXPECT_NEAR(small_slip_slope(x, y), -3.0e5, 1e-6);
}

}  // namespace
