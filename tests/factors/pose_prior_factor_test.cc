#include "oasis/factors/pose_prior_factor.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::JacobiansMatchNumeric;
using testing::PassesGradientChecker;
using testing::RandomInformation;
using testing::RandomPose;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PosePriorFactor MakeFactor(const Pose3& measured, const Matrix6d& information) {
  return testing::ValueOrDie(PosePriorFactor::Create(measured, information));
}

TEST(PosePriorFactorTest, ResidualIsZeroAtTheMeasurement) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    const Pose3 measured = RandomPose(seed, 10.0);
    EXPECT_LT(
        testing::Residual(MakeFactor(measured, RandomInformation(seed, 6)), {measured}).norm(),
        1e-12);
  }
}

TEST(PosePriorFactorTest, RawResidualIsTheTangentDifference) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    const Pose3 measured = RandomPose(seed), pose = RandomPose(seed + 100);
    const Eigen::VectorXd r = testing::Residual(MakeFactor(measured, Matrix6d::Identity()), {pose});
    EXPECT_LT((r - pose.Minus(measured)).norm(), 1e-14);
    // And so it undoes the perturbation in T = T_measured ⊞ δ.
    Vector6d delta;
    delta << 0.3, -0.2, 0.1, 0.4, -0.5, 0.2;
    const Eigen::VectorXd r_delta =
        testing::Residual(MakeFactor(measured, Matrix6d::Identity()), {measured.Plus(delta)});
    EXPECT_LT((r_delta - delta).norm(), 1e-12);
  }
}

TEST(PosePriorFactorTest, WhitenedCostIsTheInformationWeightedError) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    const Pose3 measured = RandomPose(seed), pose = RandomPose(seed + 100);
    const Matrix6d information = RandomInformation(seed, 6);
    const Eigen::VectorXd e = testing::Residual(MakeFactor(measured, Matrix6d::Identity()), {pose});
    const Eigen::VectorXd r = testing::Residual(MakeFactor(measured, information), {pose});
    EXPECT_NEAR(r.squaredNorm(), e.dot(information * e), 1e-10 * r.squaredNorm());
  }
}

TEST(PosePriorFactorTest, JacobiansMatchNumericDifferentiation) {
  for (unsigned seed = 0; seed < 40; ++seed) {
    const auto factor = MakeFactor(RandomPose(seed + 200), RandomInformation(seed, 6));
    EXPECT_TRUE(JacobiansMatchNumeric(factor, {RandomPose(seed)})) << "seed " << seed;
  }
  // Small and large rotation errors.
  const Pose3 measured = RandomPose(7);
  const auto factor = MakeFactor(measured, RandomInformation(7, 6));
  for (double angle : {0.0, 1e-8, 1e-5, 1e-3, 1.0, 3.0}) {
    Vector6d delta;
    delta << 0.1, 0.2, -0.3, angle * Eigen::Vector3d(2.0, -1.0, 2.0) / 3.0;
    EXPECT_TRUE(JacobiansMatchNumeric(factor, {measured.Plus(delta)})) << "angle " << angle;
  }
}

TEST(PosePriorFactorTest, PassesCeresGradientChecker) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto factor = std::make_shared<PosePriorFactor>(
        MakeFactor(RandomPose(seed + 200), RandomInformation(seed, 6)));
    EXPECT_TRUE(PassesGradientChecker(factor, {RandomPose(seed)})) << "seed " << seed;
  }
}

TEST(PosePriorFactorTest, RefusesBadInputNamingTheField) {
  const Matrix6d information = RandomInformation(1, 6);
  auto expect_refused = [](const StatusOr<PosePriorFactor>& factor, const std::string& field) {
    ASSERT_FALSE(factor.ok()) << field;
    EXPECT_EQ(factor.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(factor.status().message().find(field), std::string::npos)
        << factor.status().message();
  };
  expect_refused(
      PosePriorFactor::Create(Pose3(Eigen::Vector3d(0, kNaN, 0), Eigen::Quaterniond::Identity()),
                              information),
      "measurement");
  expect_refused(
      PosePriorFactor::Create(
          Pose3(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1.0, 0.0, 0.01, 0.0)), information),
      "unit quaternion");
  expect_refused(
      PosePriorFactor::Create(
          Pose3(Eigen::Vector3d::Zero(), Eigen::Quaterniond(kNaN, 0.0, 0.0, 0.0)), information),
      "unit quaternion");
  Matrix6d indefinite = information;
  indefinite(5, 5) = -2.0;
  expect_refused(PosePriorFactor::Create(Pose3(), indefinite), "positive definite");
  Matrix6d asymmetric = information;
  asymmetric(1, 4) += 0.5;
  expect_refused(PosePriorFactor::Create(Pose3(), asymmetric), "symmetric");
  EXPECT_TRUE(PosePriorFactor::Create(Pose3(), information).ok());
}

}  // namespace
}  // namespace oasis
