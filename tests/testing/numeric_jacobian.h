// Numeric differentiation in the project's tangent convention, the reference every analytic
// Jacobian is checked against: central differences of a factor's residual along T ⊞ (h e_i).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "oasis/core/pose3.h"
#include "oasis/factors/pose_factor.h"

namespace oasis::testing {

// The factor's analytic whitened Jacobians (residual_dimension × 6 per pose).
std::vector<Eigen::MatrixXd> AnalyticJacobians(const PoseFactor& factor,
                                               const std::vector<Pose3>& poses);
// Central differences with step h of the whitened residual w.r.t. each pose's tangent.
std::vector<Eigen::MatrixXd> NumericJacobians(const PoseFactor& factor,
                                              const std::vector<Pose3>& poses, double h = 1e-6);
// The whitened residual.
Eigen::VectorXd Residual(const PoseFactor& factor, const std::vector<Pose3>& poses);

// A pose with a random unit quaternion and translation in [-scale, scale]³ (seeded by rng).
Pose3 RandomPose(unsigned seed, double scale = 2.0);
// A random symmetric positive-definite n×n matrix with eigenvalues in [min_eig, max_eig] and
// non-zero off-diagonal entries.
Eigen::MatrixXd RandomInformation(unsigned seed, int n, double min_eig = 1.0,
                                  double max_eig = 100.0);

}  // namespace oasis::testing
