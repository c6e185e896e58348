// The information a factor contributes at a linearization point: Λ_f = w · Jᵀ J with J the
// factor's whitened tangent Jacobian (docs/conventions.md) and w a weight (a robust loss's ρ'(s),
// or a registration's success probability). The one place where a factor becomes information:
// the snapshot and the planner's per-edge delta information both use it.
#pragma once

#include <array>

#include "oasis/base/pose3.h"
#include "oasis/factors/pose_factor.h"

namespace oasis {

struct FactorInformation {
  // blocks[k][l] = w J_kᵀ J_l for the factor's poses k, l (only k, l < num_poses are set).
  std::array<std::array<Matrix6d, 2>, 2> blocks;
  int num_poses = 0;
  // ‖r_w‖² at the linearization point.
  double squared_residual = 0.0;
  // √w J in its first `rows` rows (the residual's dimension) and 6 columns per pose, zero
  // elsewhere: blocks[k][l] = root_kᵀ root_l (to roundoff). A square root of the information
  // with no decomposition.
  Eigen::Matrix<double, PoseFactor::kMaxResidualDimension, 12> root;
  int rows = 0;
};

// Evaluates `factor` at `poses` (factor.num_poses() of them). The weight is w(‖r_w‖²), so a
// robust loss can pass RobustLoss::Weight; returns false when the factor cannot be evaluated.
template <typename WeightFunction>
bool ComputeFactorInformation(const PoseFactor& factor, const Pose3* const* poses,
                              const WeightFunction& weight, FactorInformation* information);

// Same, with a constant weight.
bool ComputeFactorInformation(const PoseFactor& factor, const Pose3* const* poses, double weight,
                              FactorInformation* information);

// ---- implementation ----

namespace internal {
// Whitened residual and Jacobians; returns false when the factor cannot be evaluated.
bool EvaluateWhitened(const PoseFactor& factor, const Pose3* const* poses,
                      Eigen::Matrix<double, PoseFactor::kMaxResidualDimension, 12>* jacobian,
                      double* squared_residual);
void FillBlocks(const Eigen::Matrix<double, PoseFactor::kMaxResidualDimension, 12>& jacobian,
                int rows, int num_poses, double weight, FactorInformation* information);
}  // namespace internal

template <typename WeightFunction>
bool ComputeFactorInformation(const PoseFactor& factor, const Pose3* const* poses,
                              const WeightFunction& weight, FactorInformation* information) {
  Eigen::Matrix<double, PoseFactor::kMaxResidualDimension, 12> jacobian;
  double squared_residual = 0.0;
  if (!internal::EvaluateWhitened(factor, poses, &jacobian, &squared_residual)) return false;
  information->squared_residual = squared_residual;
  internal::FillBlocks(jacobian, factor.residual_dimension(), factor.num_poses(),
                       weight(squared_residual), information);
  return true;
}

}  // namespace oasis
