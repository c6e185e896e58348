#include "oasis/factors/attitude_factor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "oasis/base/so3.h"
#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::JacobiansMatchNumeric;
using testing::PassesGradientChecker;
using testing::RandomInformation;
using testing::RandomPose;

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// R = Rz(yaw) Ry(pitch) Rx(roll).
Pose3 PoseFromEuler(double yaw, double pitch, double roll,
                    const Eigen::Vector3d& translation = Eigen::Vector3d(1.0, -2.0, -7.0)) {
  return Pose3(translation, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())));
}

AttitudeFactor MakeFactor(double roll, double pitch,
                          const Eigen::Matrix2d& information = Eigen::Matrix2d::Identity()) {
  return testing::ValueOrDie(AttitudeFactor::Create(roll, pitch, information));
}

// The angle between the up directions in the body frames of two poses.
double TiltBetween(const Pose3& x, const Pose3& y) {
  const Eigen::Vector3d up_x = x.rotation.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_y = y.rotation.conjugate() * Eigen::Vector3d::UnitZ();
  return std::atan2(up_x.cross(up_y).norm(), up_x.dot(up_y));
}

TEST(AttitudeFactorTest, BasisIsOrthonormalAndOrthogonalToTheMeasuredUp) {
  const AttitudeFactor factor = MakeFactor(0.3, -1.1);
  const Pose3 measured = PoseFromEuler(0.0, -1.1, 0.3);
  EXPECT_TRUE(factor.measured_up().isApprox(
      measured.rotation.conjugate() * Eigen::Vector3d::UnitZ(), 1e-14));
  EXPECT_TRUE(
      (factor.basis().transpose() * factor.basis()).isApprox(Eigen::Matrix2d::Identity(), 1e-14));
  EXPECT_LT((factor.basis().transpose() * factor.measured_up()).norm(), 1e-15);
}

TEST(AttitudeFactorTest, ResidualIsZeroAtTheMeasurementForAnyYawAndPosition) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const double roll = kPi * uniform(rng), pitch = 0.5 * kPi * uniform(rng);
    const AttitudeFactor factor = MakeFactor(roll, pitch, RandomInformation(seed, 2));
    const Pose3 pose = PoseFromEuler(kPi * uniform(rng), pitch, roll, RandomPose(seed).translation);
    EXPECT_LT(testing::Residual(factor, {pose}).norm(), 1e-14) << "seed " << seed;
  }
}

TEST(AttitudeFactorTest, YawDoesNotAffectTheResidual) {
  const AttitudeFactor factor = MakeFactor(0.2, -0.4, RandomInformation(3, 2));
  const Eigen::VectorXd reference = testing::Residual(factor, {PoseFromEuler(0.0, 0.1, 0.5)});
  EXPECT_GT(reference.norm(), 0.1);
  for (double yaw : {-3.0, -1.0, 0.7, 2.5}) {
    const Pose3 pose = PoseFromEuler(yaw, 0.1, 0.5);
    EXPECT_LT((testing::Residual(factor, {pose}) - reference).norm(), 1e-14) << "yaw " << yaw;
    // A world-frame rotation about z is a change of yaw.
    const Eigen::MatrixXd J = testing::AnalyticJacobians(factor, {pose})[0];
    EXPECT_LT(J.col(5).norm(), 1e-14) << "yaw " << yaw;
    EXPECT_EQ(J.leftCols<3>().norm(), 0.0);
  }
}

TEST(AttitudeFactorTest, ResidualNormIsTheTiltAngle) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const double roll = kPi * uniform(rng), pitch = 0.5 * kPi * uniform(rng);
    const AttitudeFactor factor = MakeFactor(roll, pitch);
    const Pose3 pose = RandomPose(seed + 50);
    const double tilt = TiltBetween(PoseFromEuler(0.0, pitch, roll), pose);
    EXPECT_NEAR(testing::Residual(factor, {pose}).norm(), tilt, 1e-13) << "seed " << seed;
  }
}

TEST(AttitudeFactorTest, SmallErrorsAreRollAndPitchErrors) {
  // To first order r = (cos(pitch) δroll, δpitch).
  const double roll = 0.4, pitch = -0.9, small = 1e-7;
  const AttitudeFactor factor = MakeFactor(roll, pitch);
  const Eigen::VectorXd r_roll =
      testing::Residual(factor, {PoseFromEuler(1.0, pitch, roll + small)});
  EXPECT_NEAR(r_roll(0), std::cos(pitch) * small, 1e-13);
  EXPECT_NEAR(r_roll(1), 0.0, 1e-13);
  const Eigen::VectorXd r_pitch =
      testing::Residual(factor, {PoseFromEuler(-2.0, pitch + small, roll)});
  EXPECT_NEAR(r_pitch(0), 0.0, 1e-13);
  EXPECT_NEAR(r_pitch(1), small, 1e-13);
}

TEST(AttitudeFactorTest, WhitenedCostIsTheInformationWeightedError) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    const Eigen::Matrix2d information = RandomInformation(seed, 2);
    const Pose3 pose = RandomPose(seed);
    const Eigen::VectorXd e = testing::Residual(MakeFactor(0.1, 0.2), {pose});
    const Eigen::VectorXd r = testing::Residual(MakeFactor(0.1, 0.2, information), {pose});
    EXPECT_NEAR(r.squaredNorm(), e.dot(information * e), 1e-10 * r.squaredNorm());
  }
}

TEST(AttitudeFactorTest, JacobiansMatchNumericDifferentiation) {
  for (unsigned seed = 0; seed < 40; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const AttitudeFactor factor =
        MakeFactor(kPi * uniform(rng), 0.5 * kPi * uniform(rng), RandomInformation(seed, 2));
    EXPECT_TRUE(JacobiansMatchNumeric(factor, {RandomPose(seed + 100)})) << "seed " << seed;
  }
}

TEST(AttitudeFactorTest, JacobiansAreSmoothAtSmallErrors) {
  // Tilt errors around the series switch (1e-5) and down to zero.
  const double roll = 0.3, pitch = 0.2;
  const AttitudeFactor factor = MakeFactor(roll, pitch, RandomInformation(5, 2));
  const Eigen::Vector3d axis = Eigen::Vector3d(0.6, -0.8, 0.0);
  const Pose3 measured = PoseFromEuler(0.5, pitch, roll);
  Eigen::MatrixXd previous;
  for (double angle : {0.0, 1e-9, 1e-6, 0.999999e-5, 1.000001e-5, 1e-4, 1e-2}) {
    const Pose3 pose =
        measured.Plus((Vector6d() << Eigen::Vector3d::Zero(), angle * axis).finished());
    EXPECT_TRUE(JacobiansMatchNumeric(factor, {pose})) << "angle " << angle;
    const Eigen::MatrixXd J = testing::AnalyticJacobians(factor, {pose})[0];
    if (angle == 1.000001e-5) {
      EXPECT_LT((J - previous).norm(), 1e-9 * J.norm()) << "jump at the series switch";
    }
    previous = J;
  }
}

TEST(AttitudeFactorTest, PassesCeresGradientChecker) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    auto factor = std::make_shared<AttitudeFactor>(
        MakeFactor(kPi * uniform(rng), 0.5 * kPi * uniform(rng), RandomInformation(seed, 2)));
    EXPECT_TRUE(PassesGradientChecker(factor, {RandomPose(seed + 100)})) << "seed " << seed;
  }
}

TEST(AttitudeFactorTest, EvaluateFailsWhenUpsideDownRelativeToTheMeasurement) {
  const AttitudeFactor factor = MakeFactor(0.0, 0.0);
  const Pose3 upside_down = PoseFromEuler(0.3, 0.0, kPi);
  const Pose3* poses[] = {&upside_down};
  double residual[2];
  EXPECT_FALSE(factor.Evaluate(poses, residual, nullptr));
}

TEST(AttitudeFactorTest, RefusesBadInputNamingTheField) {
  auto nan_roll = AttitudeFactor::Create(kNaN, 0.0, Eigen::Matrix2d::Identity());
  ASSERT_FALSE(nan_roll.ok());
  EXPECT_EQ(nan_roll.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(nan_roll.status().message().find("roll"), std::string::npos);
  auto nan_pitch = AttitudeFactor::Create(0.0, kNaN, Eigen::Matrix2d::Identity());
  ASSERT_FALSE(nan_pitch.ok());
  EXPECT_NE(nan_pitch.status().message().find("pitch"), std::string::npos);
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  auto bad_information = AttitudeFactor::Create(0.0, 0.0, indefinite);
  ASSERT_FALSE(bad_information.ok());
  EXPECT_NE(bad_information.status().message().find("positive definite"), std::string::npos);
  Eigen::Matrix2d asymmetric;
  asymmetric << 2.0, 0.5, 0.0, 2.0;
  auto bad_symmetry = AttitudeFactor::Create(0.0, 0.0, asymmetric);
  ASSERT_FALSE(bad_symmetry.ok());
  EXPECT_NE(bad_symmetry.status().message().find("symmetric"), std::string::npos);
}

}  // namespace
}  // namespace oasis
