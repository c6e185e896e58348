// SlamSession and ChoosePdnTarget refuse inconsistent keyframe ids instead of indexing past the
// simulator's per-keyframe records.
#include "oasis/survey/slam_session.h"

#include <gtest/gtest.h>

#include "oasis/planning/link_model.h"
#include "oasis/survey/pdn_planner.h"
#include "oasis/survey/world.h"
#include "testing/numeric_jacobian.h"

namespace oasis::survey {
namespace {

KeyframeMeasurement Step(double length) {
  KeyframeMeasurement measurement;
  measurement.odometry = Pose3(Eigen::Vector3d(length, 0.0, 0.0), Eigen::Quaterniond::Identity());
  measurement.step_length = length;
  measurement.depth = -5.0;
  measurement.saliency = 0.9;
  return measurement;
}

TEST(SlamSessionTest, KeyframeIdsMustCountFromZero) {
  const Scenario scenario = testing::ValueOrDie(BuiltinScenario("basin-band"));
  const World world(scenario);
  SlamSession slam(world, Pose3(world.PositionAt(0, 0), world.NominalRotation()));
  const Status skipped = slam.AddKeyframe(3, Step(0.5));
  EXPECT_EQ(skipped.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(skipped.message().find("expected 0, got 3"), std::string::npos) << skipped.message();
  ASSERT_TRUE(slam.AddKeyframe(0, Step(0.0)).ok());
  ASSERT_TRUE(slam.AddKeyframe(1, Step(0.5)).ok());
  EXPECT_FALSE(slam.AddKeyframe(1, Step(0.5)).ok());
  EXPECT_FALSE(slam.ProposeLinks(1, {0.0}).ok());  // one path length for two keyframes
  EXPECT_EQ(slam.Estimate(7).status().code(), StatusCode::kNotFound);

  const CovarianceRecovery* covariance = testing::ValueOrDie(slam.Covariance());
  PdnInputs inputs;
  inputs.T_v_c = world.CameraExtrinsic();
  const auto choice = ChoosePdnTarget(*covariance, 1, {0.0}, LinkModel(), inputs);
  EXPECT_EQ(choice.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(choice.status().message().find("node 1"), std::string::npos) << choice.status().message();
}

}  // namespace
}  // namespace oasis::survey
