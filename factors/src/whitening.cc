#include "oasis/factors/whitening.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

namespace oasis {

StatusOr<Eigen::MatrixXd> SqrtInformation(const Eigen::MatrixXd& information,
                                          double symmetry_tolerance) {
  const Eigen::Index n = information.rows();
  if (n == 0 || information.cols() != n) {
    std::ostringstream message;
    message << "information matrix must be square and non-empty, got " << information.rows()
            << "x" << information.cols();
    return InvalidArgumentError(message.str());
  }
  if (!information.allFinite()) {
    return InvalidArgumentError("information matrix has a non-finite entry");
  }
  const double scale = information.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      if (std::abs(information(i, j) - information(j, i)) > symmetry_tolerance * scale) {
        std::ostringstream message;
        message << "information matrix is not symmetric: entry (" << i << "," << j
                << ") = " << information(i, j) << " but (" << j << "," << i
                << ") = " << information(j, i);
        return InvalidArgumentError(message.str());
      }
    }
  }
  const Eigen::MatrixXd symmetric = 0.5 * (information + information.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(symmetric);
  if (llt.info() != Eigen::Success) {
    const double min_eigenvalue =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .minCoeff();
    std::ostringstream message;
    message << "information matrix is not positive definite (smallest eigenvalue "
            << min_eigenvalue << ")";
    return InvalidArgumentError(message.str());
  }
  return Eigen::MatrixXd(llt.matrixU());  // U = Lᵀ
}

Eigen::MatrixXd NearestPositiveDefinite(const Eigen::MatrixXd& information,
                                        double min_eigenvalue_ratio) {
  const Eigen::MatrixXd symmetric = 0.5 * (information + information.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(symmetric);
  Eigen::VectorXd values = eigen.eigenvalues();
  const double floor = min_eigenvalue_ratio * values.cwiseAbs().maxCoeff();
  values = values.cwiseMax(floor);
  return eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace oasis
