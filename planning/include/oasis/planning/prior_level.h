// How high a tabulated success-rate prior should sit: its level and contrast fitted to the
// outcomes (empirical Bayes, our addition to METHOD §4).
//
// A prior table p_k (the link model's g before any attempt) has a shape that is right by
// construction (monotone, 0 where an image is featureless) and a level that is a guess. Where the
// guess is low, the table's monotone projection pulls the bins the robot has filled down toward
// their empty, prior-held neighbours. So the prior in use is the logit-linear transform
//
//   p_k(a, b) = σ(a + b · logit p_k),   b > 0   (a monotone map: the table stays monotone),
//
// with (a, b) the penalized maximum-likelihood fit of the recorded outcomes, each bin's attempts
// Bernoulli(p_k(a, b)):
//
//   max  Σ_k [ s_k log p_k(a, b) + (n_k − s_k) log(1 − p_k(a, b)) ] − λ/2 (a² + (b − 1)²),
//
// the penalty (λ pseudo-observations of curvature) keeping the prior itself, a = 0 and b = 1, until
// the outcomes say otherwise. It is concave in (a, b); Newton's method with step halving solves it.
#pragma once

#include <vector>

#include "oasis/planning/prior_strength.h"

namespace oasis {

struct PriorLevel {
  double level = 0.0;  // a
  double slope = 1.0;  // b, ≥ kMinPriorSlope

  // σ(a + b logit p), p clamped to [1e-6, 1 − 1e-6]; a prior of 0 or 1 stays as it is (as does
  // any p at a = 0, b = 1, up to rounding).
  double Apply(double prior_mean) const;
};

// b is kept at least this: the transform stays increasing.
inline constexpr double kMinPriorSlope = 0.05;

// The penalized log likelihood above; `bins` hold n_k, s_k and p_k (bins whose p_k is 0 or 1 are
// left out: Apply keeps them).
double PriorLevelLogLikelihood(const std::vector<BinOutcomes>& bins, const PriorLevel& level,
                               double penalty);

// Its maximizer, from `start` (a warm start; converged when a Newton step moves (a, b) by less
// than 1e-10). With no attempts it is {0, 1}. penalty must be > 0 (not checked).
PriorLevel FitPriorLevel(const std::vector<BinOutcomes>& bins, double penalty,
                         PriorLevel start = PriorLevel{});

}  // namespace oasis
