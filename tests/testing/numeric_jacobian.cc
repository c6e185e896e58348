#include "testing/numeric_jacobian.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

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
