#include "oasis/factors/camera_registration_factor.h"

#include <cmath>
#include <sstream>

#include "oasis/base/so3.h"
#include "oasis/factors/whitening.h"

namespace oasis {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Below these the bearing of the baseline is undefined.
constexpr double kMinBaseline = 1e-9;
constexpr double kMinLateralRatio = 1e-9;

using Vector5d = Eigen::Matrix<double, 5, 1>;
using Matrix56d = Eigen::Matrix<double, 5, 6>;

Status CheckUnitQuaternion(const char* field, const Eigen::Quaterniond& q) {
  const double norm = q.norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6) {
    std::ostringstream message;
    message << "camera registration " << field << " must be a unit quaternion (norm " << norm
            << ")";
    return InvalidArgumentError(message.str());
  }
  return Status::Ok();
}

Status CheckFinite(const char* field, double value) {
  if (!std::isfinite(value)) {
    std::ostringstream message;
    message << "camera registration " << field << " must be finite, got " << value;
    return InvalidArgumentError(message.str());
  }
  return Status::Ok();
}

// Into (−π, π].
double WrapAngle(double angle) {
  const double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  return wrapped <= -kPi ? wrapped + 2.0 * kPi : wrapped;
}

bool BearingIsDefined(const Eigen::Vector3d& t) {
  const double norm = t.norm();
  return norm >= kMinBaseline && std::hypot(t.x(), t.y()) >= kMinLateralRatio * norm;
}

// (azimuth, elevation) of the baseline t.
Eigen::Vector2d Bearing(const Eigen::Vector3d& t) {
  return Eigen::Vector2d(std::atan2(t.y(), t.x()), std::atan2(t.z(), std::hypot(t.x(), t.y())));
}

// The cameras of vehicle poses a and b, and camera b in camera a.
struct CameraPair {
  Pose3 T_w_ca;
  Pose3 T_w_cb;
  Pose3 T_ca_cb;
};

CameraPair Cameras(const Pose3& T_w_a, const Pose3& T_w_b, const Pose3& T_v_c) {
  CameraPair pair;
  pair.T_w_ca = T_w_a * T_v_c;
  pair.T_w_cb = T_w_b * T_v_c;
  pair.T_ca_cb = pair.T_w_ca.Inverse() * pair.T_w_cb;
  return pair;
}

}  // namespace

Status CameraRegistrationMeasurement::Validate() const {
  OASIS_RETURN_IF_ERROR(CheckFinite("azimuth", azimuth));
  OASIS_RETURN_IF_ERROR(CheckFinite("elevation", elevation));
  if (std::abs(elevation) > 0.5 * kPi) {
    std::ostringstream message;
    message << "camera registration elevation must be in [-pi/2, pi/2], got " << elevation;
    return InvalidArgumentError(message.str());
  }
  return CheckUnitQuaternion("rotation R_ca_cb", R_ca_cb);
}

StatusOr<CameraRegistrationFactor> CameraRegistrationFactor::Create(
    const CameraRegistrationMeasurement& measured, const Matrix5d& information,
    const Pose3& T_v_c) {
  OASIS_RETURN_IF_ERROR(measured.Validate());
  OASIS_RETURN_IF_ERROR(CheckUnitQuaternion("extrinsic T_v_c rotation", T_v_c.rotation));
  if (!T_v_c.translation.allFinite()) {
    return InvalidArgumentError("camera registration extrinsic T_v_c translation must be finite");
  }
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd sqrt_information, SqrtInformation(information));
  return CameraRegistrationFactor(measured, information, sqrt_information, T_v_c);
}

StatusOr<CameraRegistrationMeasurement> CameraRegistrationFactor::Predict(const Pose3& T_w_a,
                                                                          const Pose3& T_w_b,
                                                                          const Pose3& T_v_c) {
  const Pose3 T_ca_cb = Cameras(T_w_a, T_w_b, T_v_c).T_ca_cb;
  const Eigen::Vector3d& t = T_ca_cb.translation;
  if (!BearingIsDefined(t)) {
    std::ostringstream message;
    message << "camera registration bearing is undefined: baseline (" << t.transpose()
            << ") in camera a is zero or along the optical axis";
    return InvalidArgumentError(message.str());
  }
  const Eigen::Vector2d bearing = Bearing(t);
  CameraRegistrationMeasurement predicted;
  predicted.azimuth = bearing(0);
  predicted.elevation = bearing(1);
  predicted.R_ca_cb = T_ca_cb.rotation;
  return predicted;
}

CameraRegistrationFactor::CameraRegistrationFactor(const CameraRegistrationMeasurement& measured,
                                                   const Matrix5d& information,
                                                   const Matrix5d& sqrt_information,
                                                   const Pose3& T_v_c)
    : measured_(measured),
      R_cb_ca_measured_(measured.R_ca_cb.conjugate()),
      T_v_c_(T_v_c),
      information_(information),
      sqrt_information_(sqrt_information) {}

bool CameraRegistrationFactor::Evaluate(const Pose3* const* poses, double* residual,
                                        double* const* jacobians) const {
  const Pose3& T_w_a = *poses[0];
  const Pose3& T_w_b = *poses[1];
  const CameraPair cameras = Cameras(T_w_a, T_w_b, T_v_c_);
  const Eigen::Vector3d& t = cameras.T_ca_cb.translation;
  if (!BearingIsDefined(t)) return false;

  const Eigen::Vector2d bearing = Bearing(t);
  Vector5d error;
  error(0) = WrapAngle(bearing(0) - measured_.azimuth);
  error(1) = bearing(1) - measured_.elevation;
  const Eigen::Vector3d phi = LogQuaternion(R_cb_ca_measured_ * cameras.T_ca_cb.rotation);
  error.tail<3>() = phi;
  Eigen::Map<Vector5d> whitened(residual);
  whitened = sqrt_information_ * error;

  if (jacobians == nullptr) return true;
  using RowMajor56 = Eigen::Matrix<double, 5, 6, Eigen::RowMajor>;
  const double rho2 = t.x() * t.x() + t.y() * t.y();
  const double rho = std::sqrt(rho2);
  const double norm2 = rho2 + t.z() * t.z();
  // ∂(azimuth, elevation)/∂t.
  Eigen::Matrix<double, 2, 3> J_bearing_t;
  J_bearing_t << -t.y() / rho2, t.x() / rho2, 0.0,  //
      -t.x() * t.z() / (rho * norm2), -t.y() * t.z() / (rho * norm2), rho / norm2;
  // ∂(azimuth, elevation) per world-frame change of p_cb − p_ca.
  const Eigen::Matrix<double, 2, 3> J_bearing =
      J_bearing_t * cameras.T_w_ca.rotation_matrix().transpose();
  const Eigen::Vector3d& p_cb = cameras.T_w_cb.translation;
  const Eigen::Matrix3d J_rot =
      RightJacobianInverseSO3(phi) * cameras.T_w_cb.rotation_matrix().transpose();
  if (jacobians[0] != nullptr) {
    Matrix56d J;
    J.topLeftCorner<2, 3>() = -J_bearing;
    J.topRightCorner<2, 3>() = J_bearing * Hat(p_cb - T_w_a.translation);
    J.bottomLeftCorner<3, 3>().setZero();
    J.bottomRightCorner<3, 3>() = -J_rot;
    Eigen::Map<RowMajor56> J_r_a(jacobians[0]);
    J_r_a = sqrt_information_ * J;
  }
  if (jacobians[1] != nullptr) {
    Matrix56d J;
    J.topLeftCorner<2, 3>() = J_bearing;
    J.topRightCorner<2, 3>() = -J_bearing * Hat(p_cb - T_w_b.translation);
    J.bottomLeftCorner<3, 3>().setZero();
    J.bottomRightCorner<3, 3>() = J_rot;
    Eigen::Map<RowMajor56> J_r_b(jacobians[1]);
    J_r_b = sqrt_information_ * J;
  }
  return true;
}

}  // namespace oasis
