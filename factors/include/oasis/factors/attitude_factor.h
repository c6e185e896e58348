// AttitudeFactor: roll and pitch from gravity (IMU), blind to yaw.
//
// Euler angles are ZYX, R_w_v = Rz(yaw) Ry(pitch) Rx(roll). With e_z the world's up direction,
//
//   g_meas = R_mᵀ e_z,  R_m = Ry(pitch_meas) Rx(roll_meas)    (measured up, in the body frame)
//   g      = Rᵀ e_z                                           (predicted up, in the body frame)
//   ω = θ · (g_meas × g)/|g_meas × g|,  θ = atan2(|g_meas × g|, g_meas · g)
//       (the rotation vector taking g_meas to g; ω/|g_meas × g| uses a series when that is tiny)
//   r = Bᵀ ω ∈ R²,  B = −R_mᵀ [e_x e_y]
//
// ω is orthogonal to g_meas, so r keeps all of it and |r| = θ exactly, in radians. The basis B is
// fixed at construction: the level world x and y axes seen from the measured body frame, negated
// so that to first order r ≈ (cos(pitch) δroll, δpitch) — (δroll, δpitch) near level. The 2×2
// information weighs r in this order. Yaw (a rotation about e_z) leaves g and r unchanged.
//
// Jacobian: g changes by Rᵀ [e_z]× δθ under R → Exp(δθ) R (zero for δθ ∥ e_z); with v = g_meas × g,
// s = |v|, c = g_meas · g, k = θ/s, m = (c − k)/s²:
//   ∂ω/∂g = (k I + m v vᵀ) [g_meas]× − v g_measᵀ,   ∂r/∂δp = 0
// Evaluate returns false when g is within 1e-9 rad of −g_meas (the axis is undefined).
#pragma once

#include <Eigen/Core>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/factors/pose_factor.h"

namespace oasis {

class AttitudeFactor final : public PoseFactor {
 public:
  // Fails when roll or pitch is not finite or the information is not symmetric positive definite.
  static StatusOr<AttitudeFactor> Create(double roll, double pitch,
                                         const Eigen::Matrix2d& information);

  const char* type_name() const override { return "attitude"; }
  int num_poses() const override { return 1; }
  int residual_dimension() const override { return 2; }
  bool Evaluate(const Pose3* const* poses, double* residual,
                double* const* jacobians) const override;

  double roll() const { return roll_; }
  double pitch() const { return pitch_; }
  // g_meas and B above.
  const Eigen::Vector3d& measured_up() const { return up_measured_; }
  const Eigen::Matrix<double, 3, 2>& basis() const { return basis_; }
  const Eigen::Matrix2d& information() const { return information_; }
  const Eigen::Matrix2d& sqrt_information() const { return sqrt_information_; }

 private:
  AttitudeFactor(double roll, double pitch, const Eigen::Matrix2d& information,
                 const Eigen::Matrix2d& sqrt_information);

  double roll_;
  double pitch_;
  Eigen::Vector3d up_measured_;
  Eigen::Matrix<double, 3, 2> basis_;
  Eigen::Matrix2d information_;
  Eigen::Matrix2d sqrt_information_;
};

}  // namespace oasis
