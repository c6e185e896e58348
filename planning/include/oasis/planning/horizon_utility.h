// HorizonUtility: the uncertainty the robot will carry over the exploration that follows a path
// (docs/objective.md), the objective's U when RrgPlannerOptions::horizon_length > 0.
//
// The mission is scored by U along the exploration path, not at one pose. A candidate that ends
// at the last look-ahead pose x_n hands its state on to the exploration after it. The horizon is
// that exploration, H metres of it cut into steps s_1 … s_m of at most the odometry step Δd, and
// its U is the mean over those metres of the U the robot carries at each step's end:
//   Ū_H = (1/H) Σ_k ℓ_k U(Σ_k),
// with ℓ_k the step's length. Where the survey ends before H metres (the host gives a shorter
// nominal path), the sum stops there: after the survey's end there is no exploration left to
// carry uncertainty, so a revisit made near the end is worth less, as it is to the mission.
//
// Two kinds of horizon:
//   • along the nominal path (PlanningProblem::after_lookahead, given by a host that knows its
//     policy), with the registrations it will attempt with the map's keyframes (LinkProposer, as
//     on a roadmap edge). A revisit made just before exploration closes a loop by itself is then
//     worth little: the closure would have removed most of that uncertainty anyway. Σ_k needs
//     the joint state of the path, so the steps are traversed by the path evaluator
//     (MeanAfter, MeanAlong), exactly.
//   • a straight line over new ground, continuing the look-ahead's last step, when the host does
//     not give its policy. With no registrations the steps touch x_k alone, so Σ_k follows from Σ_n
//     by the filter's recursion on 6 × 6 matrices (MeanUncertainty):
//       Σ_k = F Σ_{k−1} Fᵀ + Q,   then   Σ_k ← Σ_k − Σ_k V (I + Vᵀ Σ_k V)⁻¹ Vᵀ Σ_k,
//     with F, Q the odometry's prediction and V Vᵀ the information of depth and attitude.
// A revisit that removes heading error is worth more than one that removes the same U of position
// error: heading error grows into position error along the way, which U(Σ_n) does not see.
#pragma once

#include <utility>
#include <vector>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/planning/edge_information.h"
#include "oasis/planning/path_evaluator.h"
#include "oasis/planning/planning_problem.h"
#include "oasis/planning/reduced_path_evaluator.h"

namespace oasis {

class LinkProposer;

class HorizonUtility {
 public:
  // The horizon of `length` metres after the problem's look-ahead: along
  // problem.after_lookahead when it is given, with the registrations `proposer` proposes there
  // (null: none), else a straight line without registrations. InvalidArgument for a length that
  // is not positive and finite or a pose after the look-ahead that is not finite; errors of the
  // problem's noise models and of the proposer are passed on. The targets' ages are taken at the
  // distance along the nominal path: a revisit reaches the horizon later, when its targets are
  // older (an approximation on the side of fewer registrations; docs/objective.md).
  static StatusOr<HorizonUtility> Create(const PlanningProblem& problem, double length,
                                         UtilityCriterion criterion,
                                         const LinkProposer* proposer = nullptr);

  // Whether any step expects a registration; when none does, MeanUncertainty applies.
  bool has_registrations() const { return has_registrations_; }

  // Ū_H after a path ending with covariance `terminal`, by the 6 × 6 recursion.
  // FailedPrecondition when the horizon has registrations (their effect depends on the path's
  // joint state: use MeanAfter); NumericalFailure when a pose's covariance along the horizon is
  // not positive definite.
  StatusOr<double> MeanUncertainty(const Matrix6d& terminal) const;
  // Ū_H after a path whose reduced state is `terminal`: the steps traversed by `evaluator`.
  StatusOr<double> MeanAfter(const ReducedPathEvaluator& evaluator,
                             const ReducedPathState& terminal) const;
  // Ū_H after `path` (its edges from the current keyframe), with the horizon's steps as given
  // (`steps`: these steps, or the same with their registrations' outcomes decided), by any
  // evaluator. InvalidArgument unless there is one step per horizon step.
  StatusOr<double> MeanAlong(const PathEvaluator& evaluator,
                             const std::vector<const EdgeInformation*>& path,
                             const std::vector<const EdgeInformation*>& steps) const;
  // Ū_H from the U at the end of each step, in order. InvalidArgument unless there is one per
  // step.
  StatusOr<double> Mean(const std::vector<double>& uncertainties) const;

  // The horizon's steps, one pose each, from the last look-ahead pose.
  const std::vector<EdgeInformation>& steps() const { return steps_; }
  std::vector<const EdgeInformation*> step_pointers() const;
  double length() const { return length_; }

 private:
  HorizonUtility(std::vector<EdgeInformation> steps, double length, UtilityCriterion criterion);

  std::vector<EdgeInformation> steps_;
  double length_;  // H: the mean's denominator, even where the steps stop short of it
  UtilityCriterion criterion_;
  bool has_registrations_ = false;
};

}  // namespace oasis
