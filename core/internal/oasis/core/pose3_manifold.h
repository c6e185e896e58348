// The Ceres manifold of a pose parameter block [x y z qx qy qz qw], with the project's tangent
// convention (docs/conventions.md): a ProductManifold of R³ and SO3QuaternionManifold, so that
// Plus(x, δ) = (p + δp, Exp(δθ) q) with δθ in radians. (Ceres' own EigenQuaternionManifold uses
// half-angle tangents, which would scale every rotational information by 4.)
#pragma once

#include <ceres/manifold.h>
#include <ceres/product_manifold.h>

#include <Eigen/Core>

namespace oasis {

// Unit quaternion stored [qx qy qz qw]; Plus(q, δ) = Exp(δ) ⊗ q, Minus(y, x) = Log(y ⊗ x⁻¹).
class SO3QuaternionManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 4; }
  int TangentSize() const override { return 3; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;

  // M = d Minus(y, x)/dy at y = x, 3×4 row-major. A cost function with tangent Jacobian J reports
  // the ambient Jacobian J·M; Ceres multiplies it by PlusJacobian, and M·PlusJacobian = I.
  static Eigen::Matrix<double, 3, 4, Eigen::RowMajor> TangentFromAmbient(const double* x);
};

using Pose3Manifold = ceres::ProductManifold<ceres::EuclideanManifold<3>, SO3QuaternionManifold>;

}  // namespace oasis
