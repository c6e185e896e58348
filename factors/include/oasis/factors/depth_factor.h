// DepthFactor: a pressure-sensor depth, the world z of the vehicle origin (z up, so a vehicle 5 m
// below the surface has z = −5; docs/conventions.md).
//
//   r = z − z_measured ∈ R¹,   whitened √λ r,   ∂r/∂δ = [0 0 1 0 0 0]
#pragma once

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/factors/pose_factor.h"

namespace oasis {

class DepthFactor final : public PoseFactor {
 public:
  // Fails when z_measured is not finite or the information λ (1/σ², m⁻²) is not positive and
  // finite.
  static StatusOr<DepthFactor> Create(double z_measured, double information);

  const char* type_name() const override { return "depth"; }
  int num_poses() const override { return 1; }
  int residual_dimension() const override { return 1; }
  bool Evaluate(const Pose3* const* poses, double* residual,
                double* const* jacobians) const override;

  double measurement() const { return z_measured_; }
  double information() const { return information_; }
  double sqrt_information() const { return sqrt_information_; }

 private:
  DepthFactor(double z_measured, double information);

  double z_measured_;
  double information_;
  double sqrt_information_;
};

}  // namespace oasis
