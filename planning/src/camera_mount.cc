#include "oasis/planning/camera_mount.h"

#include <cmath>

namespace oasis {

StatusOr<CameraMount> ParseCameraMount(const std::string& name) {
  if (name == "down") return CameraMount::kDown;
  if (name == "forward") return CameraMount::kForward;
  return InvalidArgumentError("camera must be down or forward, got '" + name + "'");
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
