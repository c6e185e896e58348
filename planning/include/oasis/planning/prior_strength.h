// How much a binned success-rate estimate should trust its prior: the prior strength chosen from
// the outcomes themselves (empirical Bayes, our addition to METHOD §4).
//
// The link model and the link calibration each estimate a success rate per bin as
//   (s + w m) / (n + w),
// n attempts, s successes and the prior mean m of the bin, w pseudo-attempts of prior. That is the
// posterior mean of a Beta(w m, w (1 − m)) prior. A fixed w learns slowly exactly where the prior is
// wrong, and too fast where it is right. The evidence of the outcomes under the prior,
//
//   log p(s | n, m, w) = log B(s + w m, n − s + w (1 − m)) − log B(w m, w (1 − m)) + log C(n, s),
//
// summed over the bins, says which w the outcomes support: w large where they agree with the prior
// means, small where they do not. (C(n, s) does not depend on w and is left out.)
#pragma once

#include <vector>

namespace oasis {

// One bin's outcomes and the prior mean of its success rate.
struct BinOutcomes {
  int attempts = 0;
  int successes = 0;
  double prior_mean = 0.5;  // clamped to [1e-6, 1 − 1e-6]: a prior of exactly 0 or 1 is degenerate
};

// log B(s + w m, n − s + w (1 − m)) − log B(w m, w (1 − m)); 0 for a bin without attempts.
// strength must be > 0 and 0 ≤ successes ≤ attempts (not checked: callers hold valid tallies).
double BetaBinomialLogEvidence(const BinOutcomes& bin, double strength);

// The w among `candidates` with the largest summed evidence over `bins`. Ties, as when every bin
// holds at most one attempt (whose evidence is its prior mean, whatever w), keep `fallback`,
// which is also the answer when `candidates` is empty; a candidate must beat it by more than
// 1e-9 in log evidence.
double MostLikelyPriorStrength(const std::vector<BinOutcomes>& bins,
                               const std::vector<double>& candidates, double fallback);

// The candidates the link model and the calibration search: 1/4, 1/2, 1, …, 64 pseudo-attempts.
const std::vector<double>& DefaultPriorStrengthCandidates();

}  // namespace oasis
