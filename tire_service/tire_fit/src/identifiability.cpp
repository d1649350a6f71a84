#include "identifiability.hpp"

#include <algorithm>
#include <cmath>

namespace deckhand::tire_fit::detail {

namespace {

// On the Jacobian with unit-norm columns (each column the residual change per unit of its
// parameter, normalised): a direction with a singular value below this changes the residuals
// 1e5 times less than any single parameter does, i.e. its variance is inflated 1e10 times; such a
// combination is not determined by the data (well above the central-difference Jacobian's
// relative error, ~1e-9, and below the strongest genuine MF correlations, PCY1-PEY1 ~1e-2).
constexpr double kUndeterminedSingular = 1e-5;
// A parameter with more than this fraction of its squared weight in undetermined directions is
// "poorly determined": its standard error is not meaningful.
constexpr double kPoorlyDeterminedWeight = 0.01;
// Among the parameters of an undetermined direction, those with a component within this factor of
// the largest are its members; the last of them in the free list (the higher-order term) is dropped.
constexpr double kNullMemberFraction = 0.5;

}  // namespace

// Jacobian d(residual)/d(x) of a one-block problem at its current parameter values (dense).
Eigen::MatrixXd evaluate_jacobian(ceres::Problem& problem) {
  ceres::CRSMatrix crs;
  ceres::Problem::EvaluateOptions eo;
  eo.num_threads = 1;
  if (!problem.Evaluate(eo, nullptr, nullptr, nullptr, &crs)) return Eigen::MatrixXd();
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[static_cast<std::size_t>(r)]; k < crs.rows[static_cast<std::size_t>(r) + 1]; ++k) {
      j(r, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
    }
  }
  return j;
}

// SVD of the Jacobian with unit-norm columns (the rank decision then does not depend on the
// parameters' units): J = J_s diag(1 / scale), J_s = U diag(singular) V^T. A zero column has
// scale 0 (and a zero singular value with V's column e_i).

JacobianSvd analyse_jacobian(const Eigen::MatrixXd& j) {
  JacobianSvd a;
  a.scale = Eigen::VectorXd::Zero(j.cols());
  for (Eigen::Index c = 0; c < j.cols(); ++c) {
    const double norm = j.col(c).norm();
    if (norm > 0.0 && std::isfinite(norm)) a.scale(c) = 1.0 / norm;
  }
  const Eigen::MatrixXd js = j * a.scale.asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinV);
  a.singular = svd.singularValues();
  a.v = svd.matrixV();
  return a;
}

// Covariance (J^T J)^+ by the pseudo-inverse of the column-scaled Jacobian: directions with a
// singular value below kUndeterminedSingular are left out, and the parameters with more than
// kPoorlyDeterminedWeight of their (scaled) weight in those directions are marked. Computed here
// rather than by ceres::Covariance, which logs through glog on a rank-deficient Jacobian.

Covariance pseudo_inverse_covariance(const Eigen::MatrixXd& j) {
  Covariance c;
  const Eigen::Index np = j.cols();
  if (j.rows() < np || np == 0) return c;
  const JacobianSvd a = analyse_jacobian(j);
  Eigen::MatrixXd inner = Eigen::MatrixXd::Zero(np, np);
  c.poorly_determined.assign(static_cast<std::size_t>(np), false);
  Eigen::VectorXd left_out = Eigen::VectorXd::Zero(np);
  for (Eigen::Index k = 0; k < np; ++k) {
    const double sk = a.singular(k);
    if (sk >= kUndeterminedSingular) {
      inner += a.v.col(k) * a.v.col(k).transpose() / (sk * sk);
    } else {
      left_out += a.v.col(k).cwiseAbs2();
    }
  }
  c.full_rank = true;
  for (Eigen::Index i = 0; i < np; ++i) {
    // A zero column (scale 0) is undetermined whatever its singular vector weight.
    const bool poor = left_out(i) > kPoorlyDeterminedWeight || a.scale(i) == 0.0;
    c.poorly_determined[static_cast<std::size_t>(i)] = poor;
    if (poor) c.full_rank = false;
  }
  const Eigen::MatrixXd cov = a.scale.asDiagonal() * inner * a.scale.asDiagonal();
  c.matrix.resize(static_cast<std::size_t>(np * np));
  for (Eigen::Index r = 0; r < np; ++r)
    for (Eigen::Index q = 0; q < np; ++q) c.matrix[static_cast<std::size_t>(r * np + q)] = cov(r, q);
  c.ok = true;
  return c;
}

// Full-rank covariance of a one-block problem at its solution into out (p x p, row-major);
// false if the Jacobian is rank deficient.
bool full_rank_covariance(ceres::Problem& problem, int p, double* out) {
  const Eigen::MatrixXd j = evaluate_jacobian(problem);
  if (j.cols() != p) return false;
  const Covariance c = pseudo_inverse_covariance(j);
  if (!c.ok || !c.full_rank) return false;
  std::copy(c.matrix.begin(), c.matrix.end(), out);
  return true;
}

// The most undetermined direction of j (smallest singular value of the column-scaled Jacobian,
// if below kUndeterminedSingular): its members (components within kNullMemberFraction of the
// largest), and the index of the one to drop (the last member), or -1 when none.
int undetermined_parameter(const Eigen::MatrixXd& j, std::vector<int>& members) {
  members.clear();
  const Eigen::Index np = j.cols();
  if (np == 0 || j.rows() < np) return -1;
  const JacobianSvd a = analyse_jacobian(j);
  for (Eigen::Index i = 0; i < np; ++i) {
    if (a.scale(i) == 0.0) {   // a zero column: the parameter alone
      members.push_back(static_cast<int>(i));
      return static_cast<int>(i);
    }
  }
  if (a.singular(np - 1) >= kUndeterminedSingular) return -1;
  const Eigen::VectorXd v = a.v.col(np - 1).cwiseAbs();
  const double vmax = v.maxCoeff();
  for (Eigen::Index i = 0; i < np; ++i) {
    if (v(i) >= kNullMemberFraction * vmax) members.push_back(static_cast<int>(i));
  }
  return members.back();
}

}  // namespace deckhand::tire_fit::detail
