// The expected uncertainty of a path over the outcomes of its registrations (our addition to
// METHOD §5).
//
// METHOD §5 weights each proposed registration's information by its success probability,
// Λ_path = Λ_slam + Λ_odo + Σ P_L Λ_cam, and scores U(Λ_path). But the robot will measure each
// registration or not: the uncertainty it will carry is U(Λ_slam + Λ_odo + Σ b_i Λ_cam,i) with
// independent b_i ~ Bernoulli(P_L,i), and its expectation is what a prediction should be. U is a
// convex function of the weights (U = det(Λ)^(−1/6), −log det is convex), so by Jensen U of the
// weighted information is never above the expectation: it understates what will come (by 6 % at
// the median planning event on basin-band, up to 43 %).
//
//   E[U] = Σ_b Π_i P_i^b_i (1 − P_i)^(1−b_i) U(b)
//
// is computed exactly by enumerating the outcomes when there are at most log2(max_samples)
// uncertain registrations (0 < P_L < 1), and otherwise estimated from max_samples outcome samples
// drawn by Latin hypercube sampling: for registration i a random permutation π_i of the samples
// and b_si = [(π_i(s) + u_si)/S < P_i], so that each registration succeeds in a fraction of the
// samples within 1/S of P_i (exact for its marginal, which removes most of the variance of a sum
// of nearly additive effects). Each outcome is evaluated exactly by the given evaluator on the
// path's edges re-assembled with the outcome (EdgeWithOutcomes). Deterministic for a seed.
#pragma once

#include <cstdint>
#include <vector>

#include "oasis/base/status.h"
#include "oasis/planning/edge_information.h"
#include "oasis/planning/horizon_utility.h"
#include "oasis/planning/path_evaluator.h"
#include "oasis/planning/planning_problem.h"

namespace oasis {

struct ExpectedUncertaintyOptions {
  // Outcome samples when enumeration would take more evaluations. Default 64, range [1, 1e6].
  int max_samples = 64;
  // Seed of the sampler.
  std::uint32_t seed = 1;
  // When set, E[Ū_H] over the same outcomes too (HorizonUtility, docs/objective.md); the
  // registrations the horizon expects are sampled with the path's. Not owned.
  const HorizonUtility* horizon = nullptr;

  Status Validate() const;  // names the field and its value
};

struct ExpectedUncertaintyResult {
  double expected = 0.0;     // E[U] (exact or estimated)
  double expected_horizon = 0.0;  // E[Ū_H] with options.horizon, else 0
  int uncertain_links = 0;   // the path's registrations with 0 < P_L < 1
  int horizon_uncertain_links = 0;  // the horizon's own (a horizon along the policy)
  int evaluations = 0;       // outcomes evaluated, for E[U] and E[Ū_H]
  bool exact = false;        // E[U] enumerated
  bool horizon_exact = false;  // E[Ū_H] enumerated
};

// E[U] of the path (its edges, in order, from the current keyframe) for `problem`, the problem the
// edges were computed for, and E[Ū_H] with a horizon. E[U] is over the path's registrations
// only: when the horizon expects registrations of its own, E[Ū_H] is a second expectation, over
// the path's and the horizon's together. Errors of the evaluator and of re-assembling the edges
// are passed on.
StatusOr<ExpectedUncertaintyResult> ExpectedPathUncertainty(
    const PathEvaluator& evaluator, const std::vector<const EdgeInformation*>& path,
    const PlanningProblem& problem, const ExpectedUncertaintyOptions& options = {});

}  // namespace oasis
