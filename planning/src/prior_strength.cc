#include "oasis/planning/prior_strength.h"

#include <algorithm>
#include <cmath>

namespace oasis {
namespace {

double LogBeta(double a, double b) { return std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b); }

double SummedEvidence(const std::vector<BinOutcomes>& bins, double strength) {
  double sum = 0.0;
  for (const BinOutcomes& bin : bins) sum += BetaBinomialLogEvidence(bin, strength);
  return sum;
}

}  // namespace

double BetaBinomialLogEvidence(const BinOutcomes& bin, double strength) {
  if (bin.attempts == 0) return 0.0;
  const double m = std::clamp(bin.prior_mean, 1e-6, 1.0 - 1e-6);
  const double a = strength * m;
  const double b = strength * (1.0 - m);
  return LogBeta(bin.successes + a, bin.attempts - bin.successes + b) - LogBeta(a, b);
}

double MostLikelyPriorStrength(const std::vector<BinOutcomes>& bins,
                               const std::vector<double>& candidates, double fallback) {
  double best = fallback;
  double best_evidence = SummedEvidence(bins, fallback);
  for (const double strength : candidates) {
    const double evidence = SummedEvidence(bins, strength);
    if (evidence > best_evidence + 1e-9) {
      best = strength;
      best_evidence = evidence;
    }
  }
  return best;
}

const std::vector<double>& DefaultPriorStrengthCandidates() {
  static const std::vector<double> candidates = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0};
  return candidates;
}

}  // namespace oasis
