#include "oasis/factors/pose_prior_factor.h"

#include <cmath>
#include <sstream>

#include "oasis/base/so3.h"
#include "oasis/factors/whitening.h"

namespace oasis {

StatusOr<PosePriorFactor> PosePriorFactor::Create(const Pose3& T_measured,
                                                  const Matrix6d& information) {
  OASIS_RETURN_IF_ERROR(CheckPose(T_measured, "pose prior measurement"));
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd sqrt_information, SqrtInformation(information));
  return PosePriorFactor(T_measured, information, sqrt_information);
}

PosePriorFactor::PosePriorFactor(const Pose3& T_measured, const Matrix6d& information,
                                 const Matrix6d& sqrt_information)
    : T_measured_(T_measured), information_(information), sqrt_information_(sqrt_information) {}

bool PosePriorFactor::Evaluate(const Pose3* const* poses, double* residual,
                               double* const* jacobians) const {
  const Vector6d error = poses[0]->Minus(T_measured_);
  Eigen::Map<Vector6d> whitened(residual);
  whitened = sqrt_information_ * error;

  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  using RowMajor6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>().setIdentity();
  J.bottomRightCorner<3, 3>() = LeftJacobianInverseSO3(error.tail<3>());
  Eigen::Map<RowMajor6> J_r(jacobians[0]);
  J_r = sqrt_information_ * J;
  return true;
}

}  // namespace oasis
