#include "oasis/base/pose3.h"

#include <cmath>
#include <sstream>

#include "oasis/base/so3.h"

namespace oasis {

Pose3 Pose3::FromParameters(const double* parameters) {
  return Pose3(Eigen::Vector3d(parameters[0], parameters[1], parameters[2]),
               Eigen::Quaterniond(parameters[6], parameters[3], parameters[4], parameters[5]));
}

void Pose3::ToParameters(double* parameters) const {
  parameters[0] = translation.x();
  parameters[1] = translation.y();
  parameters[2] = translation.z();
  parameters[3] = rotation.x();
  parameters[4] = rotation.y();
  parameters[5] = rotation.z();
  parameters[6] = rotation.w();
}

Pose3 Pose3::Inverse() const {
  const Eigen::Quaterniond inverse_rotation = rotation.conjugate();
  return Pose3(-(inverse_rotation * translation), inverse_rotation);
}

Pose3 Pose3::operator*(const Pose3& other) const {
  return Pose3(translation + rotation * other.translation, rotation * other.rotation);
}

Eigen::Vector3d Pose3::operator*(const Eigen::Vector3d& point) const {
  return rotation * point + translation;
}

Pose3 Pose3::Plus(const Vector6d& delta) const {
  return Pose3(translation + delta.head<3>(),
               (ExpQuaternion(delta.tail<3>()) * rotation).normalized());
}

Vector6d Pose3::Minus(const Pose3& x) const {
  Vector6d delta;
  delta.head<3>() = translation - x.translation;
  delta.tail<3>() = LogQuaternion(rotation * x.rotation.conjugate());
  return delta;
}

Status CheckPose(const Pose3& pose, const std::string& what, double tolerance) {
  const double norm = pose.rotation.norm();
  if (pose.translation.allFinite() && std::isfinite(norm) && std::abs(norm - 1.0) <= tolerance) {
    return Status::Ok();
  }
  std::ostringstream message;
  message << what << " must be finite with a unit quaternion (translation "
          << pose.translation.transpose() << ", quaternion norm " << norm << ")";
  return InvalidArgumentError(message.str());
}

}  // namespace oasis
