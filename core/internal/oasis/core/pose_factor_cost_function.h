// PoseFactorCostFunction: runs a PoseFactor inside Ceres, on parameter blocks of Pose3Manifold.
//
// The factor computes tangent Jacobians J; Ceres wants ambient ones (w.r.t. the 7 stored numbers)
// and multiplies them by the manifold's PlusJacobian P. Reporting J·M, with M the manifold's
// MinusJacobian (M·P = I), gives Ceres exactly J: no autodiff and no extra approximation.
#pragma once

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>

#include <memory>

#include "oasis/factors/pose_factor.h"
#include "oasis/factors/robust_loss.h"

namespace oasis {

class PoseFactorCostFunction final : public ceres::CostFunction {
 public:
  explicit PoseFactorCostFunction(std::shared_ptr<const PoseFactor> factor);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  const PoseFactor& factor() const { return *factor_; }

 private:
  std::shared_ptr<const PoseFactor> factor_;
};

// The Ceres loss for `loss`, or nullptr for RobustLoss::Type::kNone. Caller owns it.
ceres::LossFunction* MakeCeresLoss(const RobustLoss& loss);

}  // namespace oasis
