// A rigid-body pose in SE(3): T = (p, R), mapping points of its own frame into its parent frame,
// x_parent = R x + p. `T_a_b` is frame b expressed in frame a.
//
// Tangent convention (docs/conventions.md), used by every factor, the manifold, the information
// snapshot and the planner: δ = (δp, δθ) ∈ R⁶, translation first, both in the parent (world)
// frame, rotation in radians:
//
//   T ⊞ δ = (p + δp, Exp(δθ) R)          T_y ⊟ T_x = (p_y − p_x, Log(R_y R_xᵀ))
//
// Parameter-block layout (Ceres, g2o order): [x y z qx qy qz qw], Hamilton quaternion, scalar last.
#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "oasis/base/status.h"

namespace oasis {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

inline constexpr int kPoseAmbientSize = 7;
inline constexpr int kPoseTangentSize = 6;

struct Pose3 {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  Pose3() = default;
  Pose3(const Eigen::Vector3d& translation_in, const Eigen::Quaterniond& rotation_in)
      : translation(translation_in), rotation(rotation_in) {}

  static Pose3 Identity() { return Pose3(); }
  // Reads [x y z qx qy qz qw]; the quaternion is used as stored (normalize it first if needed).
  static Pose3 FromParameters(const double* parameters);
  void ToParameters(double* parameters) const;

  Eigen::Matrix3d rotation_matrix() const { return rotation.toRotationMatrix(); }

  Pose3 Inverse() const;
  Pose3 operator*(const Pose3& other) const;                 // composition T_a_b * T_b_c = T_a_c
  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const;  // R x + p

  Pose3 Plus(const Vector6d& delta) const;   // T ⊞ δ
  Vector6d Minus(const Pose3& x) const;      // T ⊟ x  (this is T_y)
};

// OK when the translation is finite and the quaternion has unit norm within `tolerance`;
// otherwise InvalidArgument "<what> must be finite with a unit quaternion (translation …,
// quaternion norm …)".
Status CheckPose(const Pose3& pose, const std::string& what, double tolerance = 1e-6);

}  // namespace oasis
