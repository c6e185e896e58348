#include "oasis/planning/prior_level.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace oasis {
namespace {

constexpr int kMaxNewtonIterations = 50;
constexpr double kStepTolerance = 1e-10;

double Logit(double p) {
  const double q = std::clamp(p, 1e-6, 1.0 - 1e-6);
  return std::log(q / (1.0 - q));
}

// log σ(η) and log(1 − σ(η)) without overflow.
double LogSigmoid(double eta) {
  return eta >= 0.0 ? -std::log1p(std::exp(-eta)) : eta - std::log1p(std::exp(eta));
}

// A prior of exactly 0 or 1 is kept as it is (Apply), so its bin says nothing of (a, b).
bool Transformed(const BinOutcomes& bin) { return bin.prior_mean > 0.0 && bin.prior_mean < 1.0; }

}  // namespace

double PriorLevel::Apply(double prior_mean) const {
  if (!(prior_mean > 0.0)) return 0.0;  // certain priors stay certain (NaN too: none)
  if (prior_mean >= 1.0) return 1.0;
  return 1.0 / (1.0 + std::exp(-(level + slope * Logit(prior_mean))));
}

double PriorLevelLogLikelihood(const std::vector<BinOutcomes>& bins, const PriorLevel& level,
                               double penalty) {
  double sum = -0.5 * penalty * (level.level * level.level + (level.slope - 1.0) * (level.slope - 1.0));
  for (const BinOutcomes& bin : bins) {
    if (!Transformed(bin)) continue;
    const double eta = level.level + level.slope * Logit(bin.prior_mean);
    sum += bin.successes * LogSigmoid(eta) + (bin.attempts - bin.successes) * LogSigmoid(-eta);
  }
  return sum;
}

PriorLevel FitPriorLevel(const std::vector<BinOutcomes>& bins, double penalty, PriorLevel start) {
  PriorLevel current{start.level, std::max(start.slope, kMinPriorSlope)};
  double objective = PriorLevelLogLikelihood(bins, current, penalty);
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    // Gradient and (negative definite) Hessian of the objective in θ = (a, b).
    Eigen::Vector2d gradient(-penalty * current.level, -penalty * (current.slope - 1.0));
    Eigen::Matrix2d hessian = -penalty * Eigen::Matrix2d::Identity();
    for (const BinOutcomes& bin : bins) {
      if (bin.attempts == 0 || !Transformed(bin)) continue;
      const double x = Logit(bin.prior_mean);
      const double p = 1.0 / (1.0 + std::exp(-(current.level + current.slope * x)));
      const Eigen::Vector2d feature(1.0, x);
      gradient += (bin.successes - bin.attempts * p) * feature;
      hessian -= bin.attempts * p * (1.0 - p) * feature * feature.transpose();
    }
    Eigen::Vector2d step = -hessian.inverse() * gradient;
    // Step halving: the objective must not fall (it is concave, so a short enough step rises).
    PriorLevel next = current;
    double next_objective = objective;
    bool improved = false;
    for (int halving = 0; halving < 40; ++halving) {
      next = PriorLevel{current.level + step.x(), std::max(current.slope + step.y(), kMinPriorSlope)};
      next_objective = PriorLevelLogLikelihood(bins, next, penalty);
      if (next_objective >= objective) {
        improved = true;
        break;
      }
      step *= 0.5;
    }
    if (!improved) break;
    const double moved = std::max(std::abs(next.level - current.level), std::abs(next.slope - current.slope));
    current = next;
    objective = next_objective;
    if (moved < kStepTolerance) break;
  }
  return current;
}

}  // namespace oasis
