#include "oasis/factors/depth_factor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::JacobiansMatchNumeric;
using testing::PassesGradientChecker;
using testing::RandomPose;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(DepthFactorTest, ResidualIsTheWhitenedDepthError) {
  // 5 m below the surface is z = −5; measured −4.5 with σ = 0.1 m.
  auto factor = DepthFactor::Create(-4.5, 100.0);
  ASSERT_TRUE(factor.ok()) << factor.status().ToString();
  const Pose3 pose(Eigen::Vector3d(3.0, -2.0, -5.0), RandomPose(1).rotation);
  EXPECT_NEAR(testing::Residual(*factor, {pose})(0), -5.0, 1e-12);
  // The attitude does not move the vehicle origin.
  EXPECT_NEAR(testing::Residual(*factor, {Pose3(pose.translation, RandomPose(2).rotation)})(0),
              -5.0, 1e-12);
}

TEST(DepthFactorTest, ResidualIsZeroAtTheMeasurement) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    Pose3 pose = RandomPose(seed, 20.0);
    auto factor = DepthFactor::Create(pose.translation.z(), 1.0 + seed);
    ASSERT_TRUE(factor.ok());
    EXPECT_EQ(testing::Residual(*factor, {pose})(0), 0.0);
  }
}

TEST(DepthFactorTest, JacobiansMatchNumericDifferentiation) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Pose3 pose = RandomPose(seed, 20.0);
    auto factor = DepthFactor::Create(RandomPose(seed + 100, 20.0).translation.z(), 0.5 + seed);
    ASSERT_TRUE(factor.ok());
    EXPECT_TRUE(JacobiansMatchNumeric(*factor, {pose})) << "seed " << seed;
    // Only the world z of the origin matters.
    const Eigen::MatrixXd J = testing::AnalyticJacobians(*factor, {pose})[0];
    EXPECT_EQ(J(0, 2), std::sqrt(0.5 + seed));
    EXPECT_EQ(J.norm(), std::abs(J(0, 2)));
  }
}

TEST(DepthFactorTest, PassesCeresGradientChecker) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto factor = DepthFactor::Create(-3.0 - seed, 4.0);
    ASSERT_TRUE(factor.ok());
    EXPECT_TRUE(
        PassesGradientChecker(std::make_shared<DepthFactor>(*factor), {RandomPose(seed, 10.0)}))
        << "seed " << seed;
  }
}

TEST(DepthFactorTest, RefusesBadInputNamingTheField) {
  for (double z : {kNaN, kInf, -kInf}) {
    auto factor = DepthFactor::Create(z, 1.0);
    ASSERT_FALSE(factor.ok()) << z;
    EXPECT_EQ(factor.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(factor.status().message().find("z_measured"), std::string::npos)
        << factor.status().message();
  }
  for (double information : {0.0, -1.0, kNaN, kInf}) {
    auto factor = DepthFactor::Create(-5.0, information);
    ASSERT_FALSE(factor.ok()) << information;
    EXPECT_NE(factor.status().message().find("information"), std::string::npos)
        << factor.status().message();
  }
  EXPECT_TRUE(DepthFactor::Create(-5.0, 1e-6).ok());
}

}  // namespace
}  // namespace oasis
