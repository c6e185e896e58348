#include "oasis/base/so3.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

namespace oasis {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d RandomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

// Rotation vectors of many sizes: zero, inside and on both sides of the series switch (1e-5),
// generic, and close to π.
std::vector<Eigen::Vector3d> TestVectors() {
  std::mt19937 rng(42);
  std::vector<Eigen::Vector3d> phis = {Eigen::Vector3d::Zero()};
  for (double angle : {1e-12, 1e-8, 1e-6, 0.99e-5, 1.01e-5, 1e-4, 1e-2, 0.3, 1.0, 2.0, 3.0,
                       kPi - 1e-3, kPi - 1e-6}) {
    for (int i = 0; i < 5; ++i) phis.push_back(angle * RandomUnitVector(rng));
  }
  return phis;
}

// The rotation distance between two unit quaternions (q and −q are the same rotation).
double RotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

TEST(SO3Test, HatIsTheCrossProduct) {
  const Eigen::Vector3d v(0.3, -1.2, 2.0), w(-0.7, 0.4, 1.1);
  EXPECT_LT((Hat(v) * w - v.cross(w)).norm(), 1e-15);
  EXPECT_LT((Hat(v) + Hat(v).transpose()).norm(), 1e-300);
}

TEST(SO3Test, ExpIsTheRotationByTheAngleAboutTheAxis) {
  for (const Eigen::Vector3d& phi : TestVectors()) {
    const double angle = phi.norm();
    if (angle == 0.0) continue;
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(angle, phi / angle));
    const Eigen::Quaterniond q = ExpQuaternion(phi);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15) << phi.transpose();
    EXPECT_LT(RotationDistance(q, expected), 1e-14) << phi.transpose();
  }
  EXPECT_TRUE(ExpQuaternion(Eigen::Vector3d::Zero())
                  .coeffs()
                  .isApprox(Eigen::Quaterniond::Identity().coeffs()));
}

TEST(SO3Test, LogInvertsExp) {
  for (const Eigen::Vector3d& phi : TestVectors()) {
    const Eigen::Vector3d log = LogQuaternion(ExpQuaternion(phi));
    EXPECT_LT((log - phi).norm(), 1e-13 * (1.0 + phi.norm()) + 1e-12 * phi.norm())
        << phi.transpose() << " -> " << log.transpose();
    // Relative accuracy for tiny angles.
    if (phi.norm() > 0.0 && phi.norm() < 1e-4) {
      EXPECT_LT((log - phi).norm(), 1e-14 * phi.norm()) << phi.transpose();
    }
  }
}

TEST(SO3Test, ExpInvertsLogOnBothHemispheresAndAtPi) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    Eigen::Quaterniond q(uniform(rng), uniform(rng), uniform(rng), uniform(rng));
    q.normalize();
    const Eigen::Vector3d phi = LogQuaternion(q);
    EXPECT_LE(phi.norm(), kPi + 1e-15);
    EXPECT_LT(RotationDistance(ExpQuaternion(phi), q), 1e-14);
    // −q is the same rotation and has the same logarithm.
    EXPECT_LT((LogQuaternion(Eigen::Quaterniond(-q.coeffs())) - phi).norm(), 1e-14);
  }
  // Exactly π, and just past it (wraps to the opposite axis).
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -2.0) / 3.0;
  const Eigen::Vector3d at_pi = LogQuaternion(ExpQuaternion(kPi * axis));
  EXPECT_NEAR(at_pi.norm(), kPi, 1e-12);
  EXPECT_NEAR(std::abs(at_pi.normalized().dot(axis)), 1.0, 1e-12);
  const Eigen::Vector3d past_pi = LogQuaternion(ExpQuaternion((kPi + 0.1) * axis));
  EXPECT_LT((past_pi - (-(kPi - 0.1)) * axis).norm(), 1e-12);
}

TEST(SO3Test, RightJacobianAndItsInverseAreInverses) {
  for (const Eigen::Vector3d& phi : TestVectors()) {
    const Eigen::Matrix3d product = RightJacobianSO3(phi) * RightJacobianInverseSO3(phi);
    // The closed forms cancel in 1 − cos θ just above the series switch (~3e-12) and in
    // 1 + cos θ at π − 1e-6 (~6e-11); a wrong coefficient gives errors of order θ.
    EXPECT_LT((product - Eigen::Matrix3d::Identity()).norm(), 1e-10) << phi.transpose();
    EXPECT_LT(
        (RightJacobianInverseSO3(phi) * RightJacobianSO3(phi) - Eigen::Matrix3d::Identity()).norm(),
        1e-10)
        << phi.transpose();
  }
}

TEST(SO3Test, RightJacobianMatchesNumericDifferentiation) {
  // Exp(φ + δ) ≈ Exp(φ) Exp(Jr(φ) δ): column i is Log(Exp(φ)⁻¹ Exp(φ + h eᵢ))/h (central).
  const double h = 1e-6;
  for (const Eigen::Vector3d& phi : TestVectors()) {
    if (phi.norm() > 3.0) continue;  // φ ± h would cross π
    Eigen::Matrix3d numeric;
    const Eigen::Quaterniond inverse = ExpQuaternion(phi).conjugate();
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(i);
      numeric.col(i) = (LogQuaternion(inverse * ExpQuaternion(phi + step)) -
                        LogQuaternion(inverse * ExpQuaternion(phi - step))) /
                       (2.0 * h);
    }
    EXPECT_LT((RightJacobianSO3(phi) - numeric).norm(), 1e-8) << phi.transpose();
  }
}

TEST(SO3Test, InverseJacobiansMatchNumericDifferentiation) {
  // Log(Exp(φ) Exp(δ)) ≈ φ + Jr⁻¹(φ) δ and Log(Exp(δ) Exp(φ)) ≈ φ + Jl⁻¹(φ) δ.
  const double h = 1e-6;
  for (const Eigen::Vector3d& phi : TestVectors()) {
    if (phi.norm() > 3.0) continue;
    Eigen::Matrix3d right, left;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Quaterniond plus = ExpQuaternion(h * Eigen::Vector3d::Unit(i));
      const Eigen::Quaterniond minus = plus.conjugate();
      const Eigen::Quaterniond q = ExpQuaternion(phi);
      right.col(i) = (LogQuaternion(q * plus) - LogQuaternion(q * minus)) / (2.0 * h);
      left.col(i) = (LogQuaternion(plus * q) - LogQuaternion(minus * q)) / (2.0 * h);
    }
    EXPECT_LT((RightJacobianInverseSO3(phi) - right).norm(), 1e-8) << phi.transpose();
    EXPECT_LT((LeftJacobianInverseSO3(phi) - left).norm(), 1e-8) << phi.transpose();
  }
}

TEST(SO3Test, JacobiansAreContinuousAtTheSeriesSwitch) {
  const Eigen::Vector3d axis = Eigen::Vector3d(2.0, -1.0, 2.0) / 3.0;
  const Eigen::Vector3d below = 0.9999999e-5 * axis, above = 1.0000001e-5 * axis;
  EXPECT_LT((RightJacobianSO3(below) - RightJacobianSO3(above)).norm(), 1e-11);
  EXPECT_LT((RightJacobianInverseSO3(below) - RightJacobianInverseSO3(above)).norm(), 1e-11);
  EXPECT_LT((LogQuaternion(ExpQuaternion(below)) - below).norm(), 1e-20);
  EXPECT_LT((LogQuaternion(ExpQuaternion(above)) - above).norm(), 1e-20);
}

TEST(SO3Test, RollPitchYawInvertsTheZyxComposition) {
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(-3.0, 1.5, 2.9),
                                    Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(2.0, -1.2, -3.1)}) {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    EXPECT_LT((RollPitchYaw(R) - rpy).norm(), 1e-12) << rpy.transpose();
  }
}

}  // namespace
}  // namespace oasis
