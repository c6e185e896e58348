#include "oasis/planning/camera_mount.h"

#include <cmath>

#include "oasis/base/enum_text.h"

namespace oasis {

namespace {
constexpr EnumName<CameraMount> kCameraMountNames[] = {{CameraMount::kDown, "down"},
                                                      {CameraMount::kForward, "forward"}};
}  // namespace

const char* ToString(CameraMount mount) { return NameOf(kCameraMountNames, mount); }
StatusOr<CameraMount> ParseCameraMount(std::string_view text) {
  return ParseEnum(kCameraMountNames, text, "camera");
}

Pose3 CameraExtrinsic(CameraMount mount) {
  if (mount == CameraMount::kDown) {
    return Pose3(Eigen::Vector3d::Zero(),
                 Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())));
  }
  Eigen::Matrix3d R_v_c;
  R_v_c << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return Pose3(Eigen::Vector3d::Zero(), Eigen::Quaterniond(R_v_c));
}

}  // namespace oasis
