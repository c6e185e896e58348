#include "oasis/base/so3.h"

#include <algorithm>
#include <cmath>

namespace oasis {
namespace {
// Below this angle the closed forms lose precision; their Taylor series are used instead.
constexpr double kSmallAngle = 1e-5;
}  // namespace

Eigen::Matrix3d Hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Quaterniond ExpQuaternion(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const double half = 0.5 * theta;
  // sin(θ/2)/θ, with its series 1/2 − θ²/48 near zero.
  const double sinc_half =
      theta < kSmallAngle ? 0.5 - theta * theta / 48.0 : std::sin(half) / theta;
  const Eigen::Vector3d v = sinc_half * phi;
  return Eigen::Quaterniond(std::cos(half), v.x(), v.y(), v.z());
}

Eigen::Vector3d LogQuaternion(const Eigen::Quaterniond& q_in) {
  // q and −q are the same rotation; take w ≥ 0 so that the angle is in [0, π].
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const Eigen::Vector3d v = q.vec();
  const double n = v.norm();
  const double w = q.w();
  // θ = 2 atan2(n, w); φ = θ v / n.  Near n = 0: 2 atan2(n, w)/n ≈ 2/w − 2n²/(3w³).
  const double scale = n < kSmallAngle ? 2.0 / w - 2.0 * n * n / (3.0 * w * w * w)
                                       : 2.0 * std::atan2(n, w) / n;
  return scale * v;
}

Eigen::Matrix3d RightJacobianSO3(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  const Eigen::Matrix3d K = Hat(phi);
  double a;  // (1 − cos θ)/θ²
  double b;  // (θ − sin θ)/θ³
  if (theta < kSmallAngle) {
    a = 0.5 - theta2 / 24.0;
    b = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    const double sin_half = std::sin(0.5 * theta);
    a = 2.0 * sin_half * sin_half / theta2;  // = (1 − cos θ)/θ², without the cancellation
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  return Eigen::Matrix3d::Identity() - a * K + b * K * K;
}

Eigen::Matrix3d RightJacobianInverseSO3(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  const Eigen::Matrix3d K = Hat(phi);
  // 1/θ² − (1 + cos θ)/(2 θ sin θ) = 1/θ² − cot(θ/2)/(2θ) (no cancellation near π), with its
  // series 1/12 + θ²/720 near zero.
  const double c = theta < kSmallAngle
                       ? 1.0 / 12.0 + theta2 / 720.0
                       : 1.0 / theta2 - 1.0 / (2.0 * theta * std::tan(0.5 * theta));
  return Eigen::Matrix3d::Identity() + 0.5 * K + c * K * K;
}

Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                         std::atan2(R(1, 0), R(0, 0)));
}

}  // namespace oasis
