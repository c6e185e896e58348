// Numeric differentiation in the project's tangent convention, the reference every analytic
// Jacobian is checked against: central differences of a factor's residual along T ⊞ (h e_i).
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>
#include <utility>
#include <vector>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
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

// Whether the analytic Jacobians match NumericJacobians within `tolerance` relative to
// 1 + ‖numeric‖ (Frobenius, per pose); the failure message shows both.
::testing::AssertionResult JacobiansMatchNumeric(const PoseFactor& factor,
                                                 const std::vector<Pose3>& poses,
                                                 double tolerance = 1e-6);
// Runs ceres::GradientChecker on PoseFactorCostFunction(factor) with a Pose3Manifold per pose,
// i.e. the adapter's ambient Jacobians against Ceres' own numeric differentiation in the
// manifold's tangent space. Succeeds when Probe returns true, or when Probe's only mismatches are
// entries both sides give as zero within 1e-9 (1 + max |numeric|) — Ceres compares two tiny
// non-zero entries relatively, and its ambient × PlusJacobian product turns an exact tangent zero
// into ~1e-16. The failure message is Probe's log.
::testing::AssertionResult PassesGradientChecker(std::shared_ptr<const PoseFactor> factor,
                                                 const std::vector<Pose3>& poses,
                                                 double relative_precision = 1e-6);

// The value of a StatusOr the test needs to be OK; records the error and aborts otherwise.
template <typename T>
T ValueOrDie(StatusOr<T> result) {
  if (!result.ok()) {
    ADD_FAILURE() << result.status().ToString();
    std::abort();
  }
  return std::move(result).value();
}

// A pose with a random unit quaternion and translation in [-scale, scale]³ (seeded by rng).
Pose3 RandomPose(unsigned seed, double scale = 2.0);
// A random symmetric positive-definite n×n matrix with eigenvalues in [min_eig, max_eig] and
// non-zero off-diagonal entries.
Eigen::MatrixXd RandomInformation(unsigned seed, int n, double min_eig = 1.0,
                                  double max_eig = 100.0);

}  // namespace oasis::testing
