#include "testing/numeric_jacobian.h"

#include <gtest/gtest.h>

#include <ceres/gradient_checker.h>

#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "oasis/core/pose3_manifold.h"
#include "oasis/core/pose_factor_cost_function.h"

namespace oasis::testing {
namespace {
std::vector<const Pose3*> Pointers(const std::vector<Pose3>& poses) {
  std::vector<const Pose3*> pointers;
  for (const Pose3& pose : poses) pointers.push_back(&pose);
  return pointers;
}
}  // namespace

Eigen::VectorXd Residual(const PoseFactor& factor, const std::vector<Pose3>& poses) {
  Eigen::VectorXd r(factor.residual_dimension());
  const bool ok = factor.Evaluate(Pointers(poses).data(), r.data(), nullptr);
  EXPECT_TRUE(ok) << factor.type_name() << " failed to evaluate";
  return r;
}

std::vector<Eigen::MatrixXd> AnalyticJacobians(const PoseFactor& factor,
                                               const std::vector<Pose3>& poses) {
  const int rows = factor.residual_dimension();
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
  std::vector<RowMajor> buffers(poses.size(), RowMajor(rows, 6));
  std::vector<double*> pointers;
  for (auto& buffer : buffers) pointers.push_back(buffer.data());
  Eigen::VectorXd r(rows);
  const bool ok = factor.Evaluate(Pointers(poses).data(), r.data(), pointers.data());
  EXPECT_TRUE(ok) << factor.type_name() << " failed to evaluate";
  std::vector<Eigen::MatrixXd> jacobians;
  for (auto& buffer : buffers) jacobians.push_back(buffer);
  return jacobians;
}

std::vector<Eigen::MatrixXd> NumericJacobians(const PoseFactor& factor,
                                              const std::vector<Pose3>& poses, double h) {
  std::vector<Eigen::MatrixXd> jacobians;
  for (size_t k = 0; k < poses.size(); ++k) {
    Eigen::MatrixXd J(factor.residual_dimension(), 6);
    for (int i = 0; i < 6; ++i) {
      std::vector<Pose3> plus = poses, minus = poses;
      const Vector6d step = h * Vector6d::Unit(i);
      plus[k] = poses[k].Plus(step);
      minus[k] = poses[k].Plus(-step);
      J.col(i) = (Residual(factor, plus) - Residual(factor, minus)) / (2.0 * h);
    }
    jacobians.push_back(J);
  }
  return jacobians;
}

::testing::AssertionResult JacobiansMatchNumeric(const PoseFactor& factor,
                                                 const std::vector<Pose3>& poses,
                                                 double tolerance) {
  const auto analytic = AnalyticJacobians(factor, poses);
  const auto numeric = NumericJacobians(factor, poses);
  for (size_t k = 0; k < poses.size(); ++k) {
    const double error = (analytic[k] - numeric[k]).norm();
    if (!(error < tolerance * (1.0 + numeric[k].norm()))) {
      return ::testing::AssertionFailure()
             << factor.type_name() << " pose " << k << ": |analytic - numeric| = " << error
             << "\nanalytic\n" << analytic[k] << "\nnumeric\n" << numeric[k];
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult PassesGradientChecker(std::shared_ptr<const PoseFactor> factor,
                                                 const std::vector<Pose3>& poses,
                                                 double relative_precision) {
  const PoseFactorCostFunction cost_function(factor);
  Pose3Manifold manifold;
  const std::vector<const ceres::Manifold*> manifolds(poses.size(), &manifold);
  // Ceres' Ridders tableau starts at 32 × max(s, s |x|) with s the relative initial step: the
  // default s = 1e-2 gives a 3 m first step at 10 m depth, across a whole camera baseline.
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-4;
  const ceres::GradientChecker checker(&cost_function, &manifolds, options);
  std::vector<std::array<double, kPoseAmbientSize>> blocks(poses.size());
  std::vector<const double*> parameters;
  for (size_t k = 0; k < poses.size(); ++k) {
    poses[k].ToParameters(blocks[k].data());
    parameters.push_back(blocks[k].data());
  }
  ceres::GradientChecker::ProbeResults results;
  if (checker.Probe(parameters.data(), relative_precision, &results)) {
    return ::testing::AssertionSuccess();
  }
  auto failure = [&] {
    return ::testing::AssertionFailure() << factor->type_name() << ": " << results.error_log;
  };
  // Probe also fails on a structural zero: Ceres' ambient-times-PlusJacobian product leaves
  // ~1e-16 where the tangent Jacobian is exactly 0 (e.g. an attitude factor's yaw column), and
  // Ceres compares two non-zero entries relatively. Accept only such entries, and only when the
  // residuals with and without Jacobians agree (Probe's other check).
  if (!results.return_value || results.local_jacobians.size() != poses.size() ||
      results.local_numeric_jacobians.size() != poses.size()) {
    return failure();
  }
  const Eigen::VectorXd residual = Residual(*factor, poses);
  if (!((residual - results.residuals).norm() <= relative_precision * (1.0 + residual.norm()))) {
    return failure();
  }
  for (size_t k = 0; k < poses.size(); ++k) {
    const Eigen::MatrixXd& user = results.local_jacobians[k];
    const Eigen::MatrixXd& numeric = results.local_numeric_jacobians[k];
    const double zero = 1e-9 * (1.0 + numeric.cwiseAbs().maxCoeff());
    for (Eigen::Index i = 0; i < user.rows(); ++i) {
      for (Eigen::Index j = 0; j < user.cols(); ++j) {
        const double a = user(i, j), n = numeric(i, j);
        const double error = std::abs(a - n);
        const bool close = error <= relative_precision * std::max(std::abs(a), std::abs(n)) ||
                           (std::abs(a) <= zero && std::abs(n) <= zero);
        if (!close) return failure();
      }
    }
  }
  return ::testing::AssertionSuccess();
}

Pose3 RandomPose(unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::Quaterniond q(uniform(rng), uniform(rng), uniform(rng), uniform(rng));
  q.normalize();
  return Pose3(scale * Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)), q);
}

Eigen::MatrixXd RandomInformation(unsigned seed, int n, double min_eig, double max_eig) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = uniform(rng);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) {
    eig(i) = min_eig + (max_eig - min_eig) * (n == 1 ? 1.0 : double(i) / (n - 1));
  }
  return Q * eig.asDiagonal() * Q.transpose();
}

}  // namespace oasis::testing
