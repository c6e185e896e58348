#include "oasis/core/pose3_manifold.h"

#include <Eigen/Geometry>

#include "oasis/base/so3.h"

namespace oasis {
namespace {
Eigen::Quaterniond ReadQuaternion(const double* x) {
  return Eigen::Quaterniond(x[3], x[0], x[1], x[2]);
}
void WriteQuaternion(const Eigen::Quaterniond& q, double* x) {
  x[0] = q.x();
  x[1] = q.y();
  x[2] = q.z();
  x[3] = q.w();
}
}  // namespace

bool SO3QuaternionManifold::Plus(const double* x, const double* delta,
                                 double* x_plus_delta) const {
  const Eigen::Quaterniond q =
      ExpQuaternion(Eigen::Map<const Eigen::Vector3d>(delta)) * ReadQuaternion(x);
  WriteQuaternion(q.normalized(), x_plus_delta);
  return true;
}

bool SO3QuaternionManifold::PlusJacobian(const double* x, double* jacobian) const {
  // d(Exp(δ) ⊗ q)/dδ at 0 = ½ (0, δ) ⊗ q: rows xyz = ½ (w I − [u]×), row w = −½ uᵀ.
  const double w = x[3];
  const Eigen::Vector3d u(x[0], x[1], x[2]);
  Eigen::Map<Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> J(jacobian);
  J.topRows<3>() = 0.5 * (w * Eigen::Matrix3d::Identity() - Hat(u));
  J.row(3) = -0.5 * u.transpose();
  return true;
}

bool SO3QuaternionManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  Eigen::Map<Eigen::Vector3d> difference(y_minus_x);
  difference = LogQuaternion(ReadQuaternion(y) * ReadQuaternion(x).conjugate());
  return true;
}

bool SO3QuaternionManifold::MinusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> J(jacobian);
  J = TangentFromAmbient(x);
  return true;
}

Eigen::Matrix<double, 3, 4, Eigen::RowMajor> SO3QuaternionManifold::TangentFromAmbient(
    const double* x) {
  // Log((q + dq) ⊗ q⁻¹) ≈ 2 vec(dq ⊗ q̄) = 2 [(w I + [u]×) dv − u dw].
  const double w = x[3];
  const Eigen::Vector3d u(x[0], x[1], x[2]);
  Eigen::Matrix<double, 3, 4, Eigen::RowMajor> M;
  M.leftCols<3>() = 2.0 * (w * Eigen::Matrix3d::Identity() + Hat(u));
  M.col(3) = -2.0 * u;
  return M;
}

}  // namespace oasis
