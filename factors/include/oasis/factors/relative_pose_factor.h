// RelativePoseFactor: a measured relative pose T_a_b between two poses (odometry, 6-DOF links,
// g2o EDGE_SE3:QUAT).
//
//   E = T_ab_measured⁻¹ · T_a⁻¹ · T_b     (the error transform, identity when consistent)
//   r = [ p_E ; Log(R_E) ]  ∈ R⁶          translation first, rotation in radians
//
// This is g2o's EDGE_SE3 error with the rotation part in radians (g2o itself uses the quaternion
// vector part, ≈ half the angle); the information is in this (translation, rotation) order.
#pragma once

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/factors/pose_factor.h"

namespace oasis {

class RelativePoseFactor final : public PoseFactor {
 public:
  // Fails when the information is not symmetric positive definite or the measurement's
  // quaternion is not unit (within 1e-6).
  static StatusOr<RelativePoseFactor> Create(const Pose3& T_a_b_measured,
                                             const Matrix6d& information);

  const char* type_name() const override { return "relative_pose"; }
  int num_poses() const override { return 2; }
  int residual_dimension() const override { return 6; }
  bool Evaluate(const Pose3* const* poses, double* residual,
                double* const* jacobians) const override;

  const Pose3& measurement() const { return T_a_b_measured_; }
  const Matrix6d& information() const { return information_; }
  const Matrix6d& sqrt_information() const { return sqrt_information_; }

 private:
  RelativePoseFactor(const Pose3& T_a_b_measured, const Matrix6d& information,
                     const Matrix6d& sqrt_information);

  Pose3 T_a_b_measured_;
  Pose3 T_b_a_measured_;  // inverse, cached
  Matrix6d information_;
  Matrix6d sqrt_information_;
};

}  // namespace oasis
