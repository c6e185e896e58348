#include "oasis/factors/depth_factor.h"

#include <cmath>
#include <sstream>

namespace oasis {

StatusOr<DepthFactor> DepthFactor::Create(double z_measured, double information) {
  if (!std::isfinite(z_measured)) {
    std::ostringstream message;
    message << "depth z_measured must be finite, got " << z_measured;
    return InvalidArgumentError(message.str());
  }
  if (!(information > 0.0 && std::isfinite(information))) {
    std::ostringstream message;
    message << "depth information must be positive and finite, got " << information;
    return InvalidArgumentError(message.str());
  }
  return DepthFactor(z_measured, information);
}

DepthFactor::DepthFactor(double z_measured, double information)
    : z_measured_(z_measured),
      information_(information),
      sqrt_information_(std::sqrt(information)) {}

bool DepthFactor::Evaluate(const Pose3* const* poses, double* residual,
                           double* const* jacobians) const {
  residual[0] = sqrt_information_ * (poses[0]->translation.z() - z_measured_);
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  Eigen::Map<Eigen::Matrix<double, 1, 6>> J_r(jacobians[0]);
  J_r.setZero();
  J_r(2) = sqrt_information_;
  return true;
}

}  // namespace oasis
