#include "oasis/planning/expected_uncertainty.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

namespace oasis {
namespace {

constexpr int kMaxSamples = 1000000;

// An uncertain registration of the path: link `link` of edge `edge`, and its P_L.
struct LinkSlot {
  int edge;
  int link;
  double probability;
};

// U of one outcome, and Ū_H after it when there is a horizon. `edges` is the path's edges, then
// (when the horizon expects registrations, whose outcomes are sampled with the path's) the
// horizon's steps; the edges with links get their outcome re-assembled, the others are used as
// they are.
struct OutcomeScores {
  double uncertainty = 0.0;
  double horizon = 0.0;
};

StatusOr<OutcomeScores> OutcomeUncertainty(const HorizonUtility* horizon,
                                           const PathEvaluator& evaluator,
                                           const std::vector<const EdgeInformation*>& edges,
                                           size_t path_size, const std::vector<LinkSlot>& slots,
                                           const std::vector<bool>& outcome,
                                           const PlanningProblem& problem) {
  std::vector<EdgeInformation> assembled;
  assembled.reserve(edges.size());
  std::vector<const EdgeInformation*> sampled(edges.begin(), edges.end());
  std::vector<std::vector<bool>> succeeded(edges.size());
  for (size_t e = 0; e < edges.size(); ++e) {
    succeeded[e].resize(edges[e]->links.size());
    for (size_t j = 0; j < edges[e]->links.size(); ++j) {
      succeeded[e][j] = edges[e]->links[j].link.probability >= 1.0;  // certain links always
    }
  }
  for (size_t i = 0; i < slots.size(); ++i) succeeded[slots[i].edge][slots[i].link] = outcome[i];
  for (size_t e = 0; e < edges.size(); ++e) {
    if (edges[e]->links.empty()) continue;
    OASIS_ASSIGN_OR_RETURN(EdgeInformation edge, EdgeWithOutcomes(*edges[e], succeeded[e], problem));
    assembled.push_back(std::move(edge));
    sampled[e] = &assembled.back();
  }
  OutcomeScores scores;
  if (horizon != nullptr && horizon->has_registrations()) {
    OASIS_ASSIGN_OR_RETURN(const std::vector<PathUncertainty> along,
                           evaluator.EvaluatePrefixes(sampled, path_size));
    scores.uncertainty = along.front().uncertainty;
    std::vector<double> steps;
    for (size_t k = 1; k < along.size(); ++k) steps.push_back(along[k].uncertainty);
    OASIS_ASSIGN_OR_RETURN(scores.horizon, horizon->Mean(steps));
    return scores;
  }
  OASIS_ASSIGN_OR_RETURN(const PathUncertainty uncertainty, evaluator.Evaluate(sampled));
  scores.uncertainty = uncertainty.uncertainty;
  if (horizon != nullptr) {
    OASIS_ASSIGN_OR_RETURN(scores.horizon, horizon->MeanUncertainty(uncertainty.covariance));
  }
  return scores;
}

}  // namespace

Status ExpectedUncertaintyOptions::Validate() const {
  if (max_samples < 1 || max_samples > kMaxSamples) {
    std::ostringstream message;
    message << "ExpectedUncertaintyOptions.max_samples must be in [1, " << kMaxSamples
            << "], got " << max_samples;
    return InvalidArgumentError(message.str());
  }
  return Status::Ok();
}

namespace {

// E[U] and E[Ū_H] over the outcomes of the path's registrations and, when the horizon expects
// registrations of its own, of the horizon's too.
StatusOr<ExpectedUncertaintyResult> Expectation(const PathEvaluator& evaluator,
                                                const std::vector<const EdgeInformation*>& path,
                                                const PlanningProblem& problem,
                                                const ExpectedUncertaintyOptions& options) {
  std::vector<const EdgeInformation*> edges = path;
  if (options.horizon != nullptr && options.horizon->has_registrations()) {
    for (const EdgeInformation& step : options.horizon->steps()) edges.push_back(&step);
  }
  std::vector<LinkSlot> slots;
  for (size_t e = 0; e < edges.size(); ++e) {
    for (size_t j = 0; j < edges[e]->links.size(); ++j) {
      const double p = edges[e]->links[j].link.probability;
      if (p > 0.0 && p < 1.0) slots.push_back({static_cast<int>(e), static_cast<int>(j), p});
    }
  }
  ExpectedUncertaintyResult result;
  result.uncertain_links = static_cast<int>(slots.size());
  const int n = result.uncertain_links;
  std::vector<bool> outcome(n);

  // Exact: every outcome, weighted by its probability.
  if (n < 31 && (std::int64_t{1} << n) <= options.max_samples) {
    result.exact = true;
    for (std::int64_t mask = 0; mask < (std::int64_t{1} << n); ++mask) {
      double weight = 1.0;
      for (int i = 0; i < n; ++i) {
        outcome[i] = (mask >> i) & 1;
        weight *= outcome[i] ? slots[i].probability : 1.0 - slots[i].probability;
      }
      OASIS_ASSIGN_OR_RETURN(
          const OutcomeScores u,
          OutcomeUncertainty(options.horizon, evaluator, edges, path.size(), slots, outcome, problem));
      result.expected += weight * u.uncertainty;
      result.expected_horizon += weight * u.horizon;
      ++result.evaluations;
    }
    return result;
  }

  // Latin hypercube: registration i succeeds in sample s when (π_i(s) + u)/S < P_i.
  const int samples = options.max_samples;
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<std::vector<int>> strata(n, std::vector<int>(samples));
  for (std::vector<int>& permutation : strata) {
    std::iota(permutation.begin(), permutation.end(), 0);
    std::shuffle(permutation.begin(), permutation.end(), rng);
  }
  double sum = 0.0, horizon_sum = 0.0;
  for (int s = 0; s < samples; ++s) {
    for (int i = 0; i < n; ++i) {
      outcome[i] = (strata[i][s] + uniform(rng)) / samples < slots[i].probability;
    }
    OASIS_ASSIGN_OR_RETURN(
        const OutcomeScores u,
        OutcomeUncertainty(options.horizon, evaluator, edges, path.size(), slots, outcome, problem));
    sum += u.uncertainty;
    horizon_sum += u.horizon;
    ++result.evaluations;
  }
  result.expected = sum / samples;
  result.expected_horizon = horizon_sum / samples;
  return result;
}

}  // namespace

StatusOr<ExpectedUncertaintyResult> ExpectedPathUncertainty(
    const PathEvaluator& evaluator, const std::vector<const EdgeInformation*>& path,
    const PlanningProblem& problem, const ExpectedUncertaintyOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  if (options.horizon == nullptr || !options.horizon->has_registrations()) {
    OASIS_ASSIGN_OR_RETURN(ExpectedUncertaintyResult result,
                           Expectation(evaluator, path, problem, options));
    result.horizon_exact = result.exact;
    return result;
  }
  // U at the path's end does not depend on the horizon's registrations: E[U] is taken over the
  // path's outcomes alone (exact whenever they are few enough), E[Ū_H] over both together.
  ExpectedUncertaintyOptions path_only = options;
  path_only.horizon = nullptr;
  OASIS_ASSIGN_OR_RETURN(ExpectedUncertaintyResult result,
                         Expectation(evaluator, path, problem, path_only));
  OASIS_ASSIGN_OR_RETURN(const ExpectedUncertaintyResult joint,
                         Expectation(evaluator, path, problem, options));
  result.expected_horizon = joint.expected_horizon;
  result.horizon_uncertain_links = joint.uncertain_links - result.uncertain_links;
  result.horizon_exact = joint.exact;
  result.evaluations += joint.evaluations;
  return result;
}

}  // namespace oasis
