// Rotation-group helpers on unit quaternions, in radians (see docs/conventions.md).
//
//   Exp(φ)  : rotation by angle |φ| about φ/|φ|  (φ ∈ R³)
//   Log(q)  : the inverse of Exp, with |Log(q)| ≤ π
//   Jr(φ)   : right Jacobian, Exp(φ + δ) ≈ Exp(φ) Exp(Jr(φ) δ)
//   Jr⁻¹(φ) : its inverse, Log(Exp(φ) Exp(δ)) ≈ φ + Jr⁻¹(φ) δ
//   Jl(φ) = Jr(−φ), Jl⁻¹(φ) = Jr⁻¹(−φ):  Log(Exp(δ) Exp(φ)) ≈ φ + Jl⁻¹(φ) δ
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace oasis {

// [v]×: the skew-symmetric matrix with [v]× w = v × w.
Eigen::Matrix3d Hat(const Eigen::Vector3d& v);

Eigen::Quaterniond ExpQuaternion(const Eigen::Vector3d& phi);
Eigen::Vector3d LogQuaternion(const Eigen::Quaterniond& q);

Eigen::Matrix3d RightJacobianSO3(const Eigen::Vector3d& phi);
Eigen::Matrix3d RightJacobianInverseSO3(const Eigen::Vector3d& phi);
inline Eigen::Matrix3d LeftJacobianInverseSO3(const Eigen::Vector3d& phi) {
  return RightJacobianInverseSO3(-phi);
}

// ZYX Euler angles (roll, pitch, yaw) of R = Rz(yaw) Ry(pitch) Rx(roll), the convention of the
// attitude factor; pitch ∈ [−π/2, π/2].
Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& R);

}  // namespace oasis
