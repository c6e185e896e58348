// PosePriorFactor: a full 6-DOF prior on one pose (anchors the gauge, absolute fixes).
//
//   r = T ⊟ T_measured = [ p − p_measured ; Log(R R_measuredᵀ) ] ∈ R⁶   (docs/conventions.md)
//   ∂r/∂δ = [ I 0 ; 0 Jl⁻¹(φ) ],  φ = Log(R R_measuredᵀ)    (Log(Exp(δθ) Exp(φ)) ≈ φ + Jl⁻¹(φ) δθ)
//
// The information is 6×6 in the tangent order (x, y, z, θx, θy, θz), world frame, radians: it is
// the inverse of the covariance Σ in T_true ≈ T_measured ⊞ ε, ε ~ N(0, Σ).
#pragma once

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/factors/pose_factor.h"

namespace oasis {

class PosePriorFactor final : public PoseFactor {
 public:
  // Fails when the measurement is not finite, its quaternion is not unit (within 1e-6), or the
  // information is not symmetric positive definite.
  static StatusOr<PosePriorFactor> Create(const Pose3& T_measured, const Matrix6d& information);

  const char* type_name() const override { return "pose_prior"; }
  int num_poses() const override { return 1; }
  int residual_dimension() const override { return 6; }
  bool Evaluate(const Pose3* const* poses, double* residual,
                double* const* jacobians) const override;

  const Pose3& measurement() const { return T_measured_; }
  const Matrix6d& information() const { return information_; }
  const Matrix6d& sqrt_information() const { return sqrt_information_; }

 private:
  PosePriorFactor(const Pose3& T_measured, const Matrix6d& information,
                  const Matrix6d& sqrt_information);

  Pose3 T_measured_;
  Matrix6d information_;
  Matrix6d sqrt_information_;
};

}  // namespace oasis
