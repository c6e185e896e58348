#include "oasis/factors/attitude_factor.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "oasis/base/so3.h"
#include "oasis/factors/whitening.h"

namespace oasis {
namespace {
// Below this |g_meas × g| the closed forms of θ/s and (c − θ/s)/s² lose precision.
constexpr double kSmallSine = 1e-5;
// Below this |g_meas × g| with g_meas · g < 0, g is antipodal to g_meas.
constexpr double kAntipodalSine = 1e-9;

Status CheckFinite(const char* field, double value) {
  if (!std::isfinite(value)) {
    std::ostringstream message;
    message << "attitude " << field << " must be finite, got " << value;
    return InvalidArgumentError(message.str());
  }
  return Status::Ok();
}
}  // namespace

StatusOr<AttitudeFactor> AttitudeFactor::Create(double roll, double pitch,
                                                const Eigen::Matrix2d& information) {
  OASIS_RETURN_IF_ERROR(CheckFinite("roll", roll));
  OASIS_RETURN_IF_ERROR(CheckFinite("pitch", pitch));
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd sqrt_information, SqrtInformation(information));
  return AttitudeFactor(roll, pitch, information, sqrt_information);
}

AttitudeFactor::AttitudeFactor(double roll, double pitch, const Eigen::Matrix2d& information,
                               const Eigen::Matrix2d& sqrt_information)
    : roll_(roll), pitch_(pitch), information_(information), sqrt_information_(sqrt_information) {
  const Eigen::Matrix3d R_m = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  up_measured_ = R_m.row(2).transpose();
  basis_ = -R_m.topRows<2>().transpose();
}

bool AttitudeFactor::Evaluate(const Pose3* const* poses, double* residual,
                              double* const* jacobians) const {
  const Eigen::Matrix3d R_v_w = poses[0]->rotation_matrix().transpose();
  const Eigen::Vector3d g = R_v_w.col(2);
  const Eigen::Vector3d v = up_measured_.cross(g);
  const double s = v.norm();
  const double c = up_measured_.dot(g);
  if (c < 0.0 && s < kAntipodalSine) return false;
  const double theta = std::atan2(s, c);
  double k;  // θ/s
  double m;  // (c − θ/s)/s²
  if (c > 0.0 && s < kSmallSine) {
    const double theta2 = theta * theta;
    k = 1.0 + theta2 / 6.0;
    m = -2.0 / 3.0 - theta2 / 5.0;
  } else {
    k = theta / s;
    m = (c - k) / (s * s);
  }
  Eigen::Map<Eigen::Vector2d> whitened(residual);
  whitened = sqrt_information_ * (basis_.transpose() * (k * v));

  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  const Eigen::Matrix3d J_omega_g =
      (k * Eigen::Matrix3d::Identity() + m * v * v.transpose()) * Hat(up_measured_) -
      v * up_measured_.transpose();
  Eigen::Map<Eigen::Matrix<double, 2, 6, Eigen::RowMajor>> J_r(jacobians[0]);
  J_r.leftCols<3>().setZero();
  // ∂g/∂δθ = Rᵀ [e_z]×, whose last column (yaw) is exactly zero.
  Eigen::Matrix3d J_g;
  J_g << R_v_w.col(1), -R_v_w.col(0), Eigen::Vector3d::Zero();
  J_r.rightCols<3>() = sqrt_information_ * basis_.transpose() * J_omega_g * J_g;
  return true;
}

}  // namespace oasis
