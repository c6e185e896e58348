// Whitening: from an information matrix Λ (symmetric positive definite) to Lᵀ with Λ = L Lᵀ, so
// that a residual r is whitened as Lᵀ r and ‖Lᵀ r‖² = rᵀ Λ r. (Using L instead of Lᵀ is only
// right when Λ is diagonal — a classic pose-graph bug.)
#pragma once

#include <Eigen/Core>

#include "oasis/base/status.h"

namespace oasis {

// Symmetry is accepted within `symmetry_tolerance` relative to the largest |entry|. Errors name
// the offending entry or the smallest eigenvalue.
StatusOr<Eigen::MatrixXd> SqrtInformation(const Eigen::MatrixXd& information,
                                          double symmetry_tolerance = 1e-9);

// The nearest symmetric positive-definite matrix in the Frobenius norm: eigenvalues clamped below
// at `min_eigenvalue_ratio` × the largest |eigenvalue| (for repairing defective datasets).
Eigen::MatrixXd NearestPositiveDefinite(const Eigen::MatrixXd& information,
                                        double min_eigenvalue_ratio = 1e-9);

}  // namespace oasis
