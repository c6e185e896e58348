// Pose3 across the binding: a rotation as [qx, qy, qz, qw], checked where it enters.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "oasis/base/pose3.h"
#include "status_errors.h"

namespace oasis::python {

inline Eigen::Vector4d QuaternionXyzw(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

inline Eigen::Quaterniond QuaternionFromXyzw(const Eigen::Vector4d& xyzw) {
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

// ValueError (CheckPose's message, naming `what`) unless finite with a unit quaternion.
inline Pose3 CheckedPose(const Eigen::Vector3d& translation, const Eigen::Vector4d& xyzw, const std::string& what) {
  Pose3 pose(translation, QuaternionFromXyzw(xyzw));
  ThrowIfError(CheckPose(pose, what));
  return pose;
}

}  // namespace oasis::python
