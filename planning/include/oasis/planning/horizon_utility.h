// HorizonUtility: the uncertainty the robot will carry over the exploration that follows a path
// (docs/objective.md), the objective's U when RrgPlannerOptions::horizon_length > 0.
//
// The mission is scored by U along the exploration path, not at one pose. A candidate that ends
// at the last look-ahead pose x_n with covariance Σ_n hands that covariance on to the exploration
// after it. Over new ground there are no loop closures to predict, so the exploration is a chain
// of m odometry steps with depth and attitude at every pose, and its poses' covariances follow
// from Σ_n alone (the Kalman recursion of ReducedPathEvaluator on a state of one pose):
//   Σ_k = F Σ_{k−1} Fᵀ + Q,   then   Σ_k ← Σ_k − Σ_k V (I + Vᵀ Σ_k V)⁻¹ Vᵀ Σ_k,
// with F, Q the odometry's prediction and V Vᵀ the information of depth and attitude (EdgeStep).
// The horizon's U is their mean,
//   Ū_H(Σ_n) = (1/m) Σ_{k=1..m} U(Σ_k).
// A revisit that removes heading error is worth more than one that removes the same U of position
// error: heading error grows into position error along the way, which U(Σ_n) does not see.
//
// The exploration is taken as a straight line of `length` metres from the last look-ahead pose,
// continuing its last step, at the problem's odometry step; the turn onto the next trackline is
// not modelled (the direction matters only through how drift lines up with Σ_n).
#pragma once

#include <utility>
#include <vector>

#include "oasis/core/pose3.h"
#include "oasis/core/status.h"
#include "oasis/planning/edge_information.h"
#include "oasis/planning/path_evaluator.h"
#include "oasis/planning/planning_problem.h"

namespace oasis {

class HorizonUtility {
 public:
  // InvalidArgument for a length that is not positive and finite; errors of the problem's noise
  // models are passed on.
  static StatusOr<HorizonUtility> Create(const PlanningProblem& problem, double length,
                                         UtilityCriterion criterion);

  // Ū_H after a path ending with covariance `terminal`. NumericalFailure when a pose's covariance
  // along the horizon is not positive definite.
  StatusOr<double> MeanUncertainty(const Matrix6d& terminal) const;

  // The horizon's poses (x_1 … x_m after the last look-ahead pose) and its steps.
  const EdgeInformation& edge() const { return edge_; }

 private:
  HorizonUtility(EdgeInformation edge, UtilityCriterion criterion)
      : edge_(std::move(edge)), criterion_(criterion) {}

  EdgeInformation edge_;
  UtilityCriterion criterion_;
};

}  // namespace oasis
