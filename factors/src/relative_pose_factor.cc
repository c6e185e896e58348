#include "oasis/factors/relative_pose_factor.h"

#include <cmath>
#include <sstream>

#include "oasis/base/so3.h"
#include "oasis/factors/whitening.h"

namespace oasis {

StatusOr<RelativePoseFactor> RelativePoseFactor::Create(const Pose3& T_a_b_measured,
                                                        const Matrix6d& information) {
  OASIS_RETURN_IF_ERROR(CheckPose(T_a_b_measured, "relative pose measurement"));
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd sqrt_information, SqrtInformation(information));
  return RelativePoseFactor(T_a_b_measured, information, sqrt_information);
}

RelativePoseFactor::RelativePoseFactor(const Pose3& T_a_b_measured, const Matrix6d& information,
                                       const Matrix6d& sqrt_information)
    : T_a_b_measured_(T_a_b_measured),
      T_b_a_measured_(T_a_b_measured.Inverse()),
      information_(information),
      sqrt_information_(sqrt_information) {}

bool RelativePoseFactor::Evaluate(const Pose3* const* poses, double* residual,
                                  double* const* jacobians) const {
  const Pose3& T_w_a = *poses[0];
  const Pose3& T_w_b = *poses[1];
  const Eigen::Quaterniond q_a_w = T_w_a.rotation.conjugate();
  const Eigen::Quaterniond q_m_w = T_b_a_measured_.rotation * q_a_w;  // R_mᵀ R_aᵀ
  const Eigen::Vector3d d = T_w_b.translation - T_w_a.translation;

  Vector6d error;
  error.head<3>() = q_m_w * d + T_b_a_measured_.translation;  // R_mᵀ (R_aᵀ d − p_m)
  const Eigen::Quaterniond q_error = q_m_w * T_w_b.rotation;
  const Eigen::Vector3d phi = LogQuaternion(q_error);
  error.tail<3>() = phi;
  Eigen::Map<Vector6d> whitened(residual);
  whitened = sqrt_information_ * error;

  if (jacobians == nullptr) return true;
  using RowMajor6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
  const Eigen::Matrix3d R_m_w = q_m_w.toRotationMatrix();
  // Left perturbations: R_E(δθ_b) = R_E Exp(R_bᵀ δθ_b), R_E(δθ_a) = R_E Exp(−R_bᵀ δθ_a).
  const Eigen::Matrix3d J_rot = RightJacobianInverseSO3(phi) * T_w_b.rotation_matrix().transpose();
  if (jacobians[0] != nullptr) {
    Matrix6d J;
    J.topLeftCorner<3, 3>() = -R_m_w;
    J.topRightCorner<3, 3>() = R_m_w * Hat(d);
    J.bottomLeftCorner<3, 3>().setZero();
    J.bottomRightCorner<3, 3>() = -J_rot;
    Eigen::Map<RowMajor6> J_r_a(jacobians[0]);
    J_r_a = sqrt_information_ * J;
  }
  if (jacobians[1] != nullptr) {
    Matrix6d J;
    J.topLeftCorner<3, 3>() = R_m_w;
    J.topRightCorner<3, 3>().setZero();
    J.bottomLeftCorner<3, 3>().setZero();
    J.bottomRightCorner<3, 3>() = J_rot;
    Eigen::Map<RowMajor6> J_r_b(jacobians[1]);
    J_r_b = sqrt_information_ * J;
  }
  return true;
}

}  // namespace oasis
