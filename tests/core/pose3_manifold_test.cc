#include "oasis/core/pose3_manifold.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "oasis/base/pose3.h"
#include "oasis/base/so3.h"
#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::RandomPose;

constexpr double kStep = 1e-6;

Eigen::Vector4d RandomQuaternion(unsigned seed) {
  Eigen::Vector4d q = RandomPose(seed).rotation.coeffs();  // [x y z w]
  if (seed % 2 == 1) q = -q;                               // both hemispheres
  return q;
}

Eigen::VectorXd RandomPoseBlock(unsigned seed) {
  Eigen::VectorXd x(kPoseAmbientSize);
  RandomPose(seed, 5.0).ToParameters(x.data());
  if (seed % 2 == 1) x.tail<4>() = -x.tail<4>();
  return x;
}

Eigen::VectorXd RandomTangent(unsigned seed, int size, double max_norm) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd delta(size);
  for (int i = 0; i < size; ++i) delta(i) = uniform(rng);
  return max_norm * std::abs(uniform(rng)) * delta / delta.norm();
}

// Same rotation: q and −q are equal.
double QuaternionDistance(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return std::min((a - b).norm(), (a + b).norm());
}

// The invariants every manifold must satisfy (ceres::Manifold's contract), at x.
void ExpectManifoldInvariants(const ceres::Manifold& manifold, const Eigen::VectorXd& x,
                              unsigned seed) {
  const int ambient = manifold.AmbientSize(), tangent = manifold.TangentSize();
  ASSERT_EQ(x.size(), ambient);
  SCOPED_TRACE(::testing::Message() << "seed " << seed << " x " << x.transpose());

  // Plus(x, 0) = x and Minus(x, x) = 0.
  Eigen::VectorXd y(ambient), difference(tangent);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(tangent);
  ASSERT_TRUE(manifold.Plus(x.data(), zero.data(), y.data()));
  EXPECT_LT((y - x).norm(), 1e-15);
  ASSERT_TRUE(manifold.Minus(x.data(), x.data(), difference.data()));
  EXPECT_LT(difference.norm(), 1e-15);

  // Minus(Plus(x, δ), x) = δ for |δθ| < π.
  for (unsigned trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd delta = RandomTangent(seed * 100 + trial, tangent, 3.0);
    ASSERT_TRUE(manifold.Plus(x.data(), delta.data(), y.data()));
    ASSERT_TRUE(manifold.Minus(y.data(), x.data(), difference.data()));
    EXPECT_LT((difference - delta).norm(), 1e-12) << "delta " << delta.transpose();
  }

  // PlusJacobian = d Plus(x, δ)/dδ at 0 (central differences).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> plus_jacobian(ambient,
                                                                                       tangent);
  ASSERT_TRUE(manifold.PlusJacobian(x.data(), plus_jacobian.data()));
  Eigen::MatrixXd numeric_plus(ambient, tangent);
  for (int i = 0; i < tangent; ++i) {
    Eigen::VectorXd y_plus(ambient), y_minus(ambient);
    const Eigen::VectorXd step = kStep * Eigen::VectorXd::Unit(tangent, i);
    ASSERT_TRUE(manifold.Plus(x.data(), step.data(), y_plus.data()));
    ASSERT_TRUE(manifold.Plus(x.data(), Eigen::VectorXd(-step).data(), y_minus.data()));
    numeric_plus.col(i) = (y_plus - y_minus) / (2.0 * kStep);
  }
  EXPECT_LT((Eigen::MatrixXd(plus_jacobian) - numeric_plus).norm(), 1e-8)
      << "analytic\n"
      << plus_jacobian << "\nnumeric\n"
      << numeric_plus;

  // MinusJacobian = d Minus(y, x)/dy at y = x, in ambient coordinates (central differences).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> minus_jacobian(tangent,
                                                                                        ambient);
  ASSERT_TRUE(manifold.MinusJacobian(x.data(), minus_jacobian.data()));
  Eigen::MatrixXd numeric_minus(tangent, ambient);
  for (int i = 0; i < ambient; ++i) {
    Eigen::VectorXd d_plus(tangent), d_minus(tangent);
    const Eigen::VectorXd x_plus = x + kStep * Eigen::VectorXd::Unit(ambient, i);
    const Eigen::VectorXd x_minus = x - kStep * Eigen::VectorXd::Unit(ambient, i);
    ASSERT_TRUE(manifold.Minus(x_plus.data(), x.data(), d_plus.data()));
    ASSERT_TRUE(manifold.Minus(x_minus.data(), x.data(), d_minus.data()));
    numeric_minus.col(i) = (d_plus - d_minus) / (2.0 * kStep);
  }
  EXPECT_LT((Eigen::MatrixXd(minus_jacobian) - numeric_minus).norm(), 1e-8)
      << "analytic\n"
      << minus_jacobian << "\nnumeric\n"
      << numeric_minus;

  // MinusJacobian · PlusJacobian = I.
  EXPECT_LT((minus_jacobian * plus_jacobian - Eigen::MatrixXd::Identity(tangent, tangent)).norm(),
            1e-14);
}

TEST(SO3QuaternionManifoldTest, Sizes) {
  const SO3QuaternionManifold manifold;
  EXPECT_EQ(manifold.AmbientSize(), 4);
  EXPECT_EQ(manifold.TangentSize(), 3);
}

TEST(SO3QuaternionManifoldTest, SatisfiesTheManifoldInvariants) {
  const SO3QuaternionManifold manifold;
  ExpectManifoldInvariants(manifold, Eigen::Vector4d(0, 0, 0, 1), 0);
  for (unsigned seed = 1; seed < 20; ++seed) {
    ExpectManifoldInvariants(manifold, RandomQuaternion(seed), seed);
  }
}

TEST(SO3QuaternionManifoldTest, TangentIsARotationVectorInRadiansOnTheLeft) {
  // Plus(q, δ) = Exp(δ) ⊗ q, with Exp(δ) the rotation by |δ| radians (not |δ|/2 or 2|δ|).
  const SO3QuaternionManifold manifold;
  const Eigen::Vector3d delta(0.0, 0.0, 0.5);
  const Eigen::Vector4d identity(0, 0, 0, 1);
  Eigen::Vector4d y;
  ASSERT_TRUE(manifold.Plus(identity.data(), delta.data(), y.data()));
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(QuaternionDistance(y, expected.coeffs()), 1e-15);

  const Eigen::Vector4d x = RandomQuaternion(4);
  ASSERT_TRUE(manifold.Plus(x.data(), delta.data(), y.data()));
  const Eigen::Quaterniond left = expected * Eigen::Quaterniond(x(3), x(0), x(1), x(2));
  EXPECT_LT(QuaternionDistance(y, left.coeffs()), 1e-15);
  EXPECT_NEAR(y.norm(), 1.0, 1e-15);
}

TEST(Pose3ManifoldTest, ProductSizes) {
  const Pose3Manifold manifold;
  EXPECT_EQ(manifold.AmbientSize(), 7);
  EXPECT_EQ(manifold.TangentSize(), 6);
  EXPECT_EQ(kPoseAmbientSize, 7);
  EXPECT_EQ(kPoseTangentSize, 6);
}

TEST(Pose3ManifoldTest, SatisfiesTheManifoldInvariants) {
  const Pose3Manifold manifold;
  for (unsigned seed = 0; seed < 20; ++seed) {
    ExpectManifoldInvariants(manifold, RandomPoseBlock(seed), seed);
  }
}

TEST(Pose3ManifoldTest, PlusAndMinusArePose3PlusAndMinus) {
  const Pose3Manifold manifold;
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Pose3 x = RandomPose(seed, 5.0), y = RandomPose(seed + 100, 5.0);
    const Vector6d delta = RandomTangent(seed, 6, 3.0);
    double x_block[7], y_block[7], plus_block[7];
    x.ToParameters(x_block);
    y.ToParameters(y_block);
    ASSERT_TRUE(manifold.Plus(x_block, delta.data(), plus_block));
    const Pose3 plus = Pose3::FromParameters(plus_block);
    const Pose3 expected = x.Plus(delta);
    EXPECT_LT((plus.translation - expected.translation).norm(), 1e-14);
    EXPECT_LT(QuaternionDistance(plus.rotation.coeffs(), expected.rotation.coeffs()), 1e-14);
    // Translation first, world frame: T ⊞ δ = (p + δp, Exp(δθ) R).
    EXPECT_LT((plus.translation - (x.translation + delta.head<3>())).norm(), 1e-14);
    Vector6d difference;
    ASSERT_TRUE(manifold.Minus(y_block, x_block, difference.data()));
    EXPECT_LT((difference - y.Minus(x)).norm(), 1e-14);
  }
}

}  // namespace
}  // namespace oasis
