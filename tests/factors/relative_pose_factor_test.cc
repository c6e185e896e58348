#include "oasis/factors/relative_pose_factor.h"

#include <gtest/gtest.h>

#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::AnalyticJacobians;
using testing::NumericJacobians;
using testing::RandomInformation;
using testing::RandomPose;

TEST(RelativePoseFactorTest, JacobiansMatchNumericDifferentiation) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Pose3 a = RandomPose(seed), b = RandomPose(seed + 100);
    const Pose3 measured = RandomPose(seed + 200, 0.5);
    auto factor = RelativePoseFactor::Create(measured, RandomInformation(seed, 6));
    ASSERT_TRUE(factor.ok()) << factor.status().ToString();
    const auto analytic = AnalyticJacobians(*factor, {a, b});
    const auto numeric = NumericJacobians(*factor, {a, b});
    for (int k = 0; k < 2; ++k) {
      EXPECT_LT((analytic[k] - numeric[k]).norm(), 1e-6 * (1.0 + numeric[k].norm()))
          << "seed " << seed << " pose " << k << "\nanalytic\n" << analytic[k] << "\nnumeric\n"
          << numeric[k];
    }
  }
}

TEST(RelativePoseFactorTest, ResidualIsZeroAtTheMeasurement) {
  const Pose3 a = RandomPose(1);
  const Pose3 measured = RandomPose(2, 0.5);
  auto factor = RelativePoseFactor::Create(measured, Matrix6d::Identity());
  ASSERT_TRUE(factor.ok());
  EXPECT_LT(testing::Residual(*factor, {a, a * measured}).norm(), 1e-12);
}

TEST(RelativePoseFactorTest, RefusesIndefiniteInformation) {
  Matrix6d information = Matrix6d::Identity();
  information(0, 0) = -1.0;
  auto factor = RelativePoseFactor::Create(Pose3(), information);
  ASSERT_FALSE(factor.ok());
  EXPECT_NE(factor.status().message().find("positive definite"), std::string::npos);
}

}  // namespace
}  // namespace oasis
