#include "oasis/planning/sensor_model.h"

#include <cmath>
#include <string>

#include "oasis/base/number_text.h"

namespace oasis {
namespace {

Status CheckSigma(const std::string& field, double sigma, bool zero_allowed) {
  const bool valid = std::isfinite(sigma) && (sigma > 0.0 || (zero_allowed && sigma == 0.0));
  if (valid) return Status::Ok();
  return InvalidArgumentError("SensorModel." + field + " must be finite and " +
                              (zero_allowed ? ">= 0" : "> 0") + ", got " + ExactNumber(sigma));
}

double InverseSquare(double sigma) { return sigma > 0.0 ? 1.0 / (sigma * sigma) : 0.0; }

}  // namespace

Status SensorModel::Validate() const {
  for (int k = 0; k < 6; ++k) {
    OASIS_RETURN_IF_ERROR(
        CheckSigma("odometry_sigma[" + std::to_string(k) + "]", odometry_sigma[k], false));
  }
  for (int k = 0; k < 3; ++k) {
    OASIS_RETURN_IF_ERROR(
        CheckSigma("registration_sigma[" + std::to_string(k) + "]", registration_sigma[k], false));
  }
  OASIS_RETURN_IF_ERROR(CheckSigma("depth_sigma", depth_sigma, true));
  return CheckSigma("attitude_sigma", attitude_sigma, true);
}

Matrix6d SensorModel::OdometryInformation() const {
  Matrix6d information = Matrix6d::Zero();
  for (int k = 0; k < 6; ++k) information(k, k) = InverseSquare(odometry_sigma[k]);
  return information;
}

Eigen::Matrix<double, 5, 5> SensorModel::RegistrationInformation() const {
  Eigen::Matrix<double, 5, 5> information = Eigen::Matrix<double, 5, 5>::Zero();
  const double sigmas[5] = {registration_sigma[0], registration_sigma[1], registration_sigma[2],
                            registration_sigma[2], registration_sigma[2]};
  for (int k = 0; k < 5; ++k) information(k, k) = InverseSquare(sigmas[k]);
  return information;
}

double SensorModel::DepthInformation() const { return InverseSquare(depth_sigma); }

Eigen::Matrix2d SensorModel::AttitudeInformation() const {
  return Eigen::Matrix2d::Identity() * InverseSquare(attitude_sigma);
}

}  // namespace oasis
