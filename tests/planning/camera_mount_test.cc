#include "oasis/planning/camera_mount.h"

#include <gtest/gtest.h>

namespace oasis {
namespace {

// The optical axis (camera z) and image axes in the vehicle frame.
TEST(CameraMountTest, AxesPointWhereTheHeaderSays) {
  const Eigen::Matrix3d down = CameraExtrinsic(CameraMount::kDown).rotation_matrix();
  EXPECT_LT((down.col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  const Eigen::Matrix3d forward = CameraExtrinsic(CameraMount::kForward).rotation_matrix();
  EXPECT_LT((forward.col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((forward.col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((forward.col(1) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_NEAR(forward.determinant(), 1.0, 1e-12);
}

TEST(CameraMountTest, ParsesNamesAndRefusesOthers) {
  EXPECT_EQ(*ParseCameraMount("down"), CameraMount::kDown);
  EXPECT_EQ(*ParseCameraMount("forward"), CameraMount::kForward);
  const auto sideways = ParseCameraMount("sideways");
  ASSERT_FALSE(sideways.ok());
  EXPECT_NE(sideways.status().message().find("sideways"), std::string::npos);
}

}  // namespace
}  // namespace oasis
