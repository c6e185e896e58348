// PoseFactor: a measurement on one or two 6-DOF poses, evaluated in Eigen only.
//
// A factor returns its whitened residual r_w = Lᵀ r (Λ = L Lᵀ is the measurement information)
// and the whitened Jacobians of r_w with respect to each pose's tangent δ (docs/conventions.md),
// so that ½‖r_w‖² is the factor's cost and Jᵀ J its contribution to the information matrix.
// The same evaluation serves the Ceres optimizer (through PoseFactorCostFunction), the
// information snapshot and the planner's delta information, so they can never disagree.
#pragma once

#include <string>

#include "oasis/base/pose3.h"

namespace oasis {

class PoseFactor {
 public:
  static constexpr int kMaxResidualDimension = 6;

  virtual ~PoseFactor() = default;

  // "relative_pose", "camera_registration", "depth", "attitude", "pose_prior".
  virtual const char* type_name() const = 0;
  // 1 or 2.
  virtual int num_poses() const = 0;
  // In [1, kMaxResidualDimension].
  virtual int residual_dimension() const = 0;

  // poses[k] is the k-th pose the factor connects. residual has residual_dimension() entries.
  // When jacobians is non-null, each non-null jacobians[k] receives the row-major
  // residual_dimension() × 6 whitened Jacobian d r_w / d δ_k. Returns false when the residual is
  // undefined at these poses (e.g. a camera registration with a zero baseline).
  virtual bool Evaluate(const Pose3* const* poses, double* residual,
                        double* const* jacobians) const = 0;
};

}  // namespace oasis
