// Identifiability of a least-squares fit from its Jacobian: the SVD of the Jacobian with
// unit-norm columns (so the rank decision does not depend on the parameters' units), the
// covariance (J^T J)^+ by its pseudo-inverse with the undetermined directions left out, and the
// parameter to drop from the most undetermined direction. Internal to tire_fit.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <vector>

namespace deckhand::tire_fit::detail {

// Jacobian d(residual)/d(x) of a one-block problem at its current parameter values (dense);
// empty when Ceres cannot evaluate it.
Eigen::MatrixXd evaluate_jacobian(ceres::Problem& problem);

// J = J_s diag(1 / scale), J_s = U diag(singular) V^T. A zero column has scale 0 (and a zero
// singular value with V's column e_i).
struct JacobianSvd {
  Eigen::VectorXd scale;      // 1 / column norm of J, 0 for a zero column
  Eigen::VectorXd singular;   // descending
  Eigen::MatrixXd v;          // right singular vectors (columns), scaled coordinates
};
JacobianSvd analyse_jacobian(const Eigen::MatrixXd& j);

struct Covariance {
  bool ok = false;                      // computed (a Jacobian could be evaluated)
  std::vector<double> matrix;           // row-major p x p
  std::vector<bool> poorly_determined;  // per parameter
  bool full_rank = false;               // no direction left out
};
// (J^T J)^+ by the pseudo-inverse of the column-scaled Jacobian (not ceres::Covariance, which
// logs through glog on a rank-deficient Jacobian).
Covariance pseudo_inverse_covariance(const Eigen::MatrixXd& j);

// Full-rank covariance of a one-block problem at its solution into out (p x p, row-major);
// false if the Jacobian is rank deficient.
bool full_rank_covariance(ceres::Problem& problem, int p, double* out);

// The most undetermined direction of j: its members, and the index of the one to drop (the
// last member, the higher-order term), or -1 when every direction is determined.
int undetermined_parameter(const Eigen::MatrixXd& j, std::vector<int>& members);

}  // namespace deckhand::tire_fit::detail
