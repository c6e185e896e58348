#include "oasis/planning/nelder_mead.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace oasis {

StatusOr<NelderMeadResult> MinimizeNelderMead(
    const std::function<StatusOr<double>(const Eigen::VectorXd&)>& cost,
    const Eigen::VectorXd& start, double start_cost, const Eigen::VectorXd& step,
    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const NelderMeadOptions& options) {
  const Eigen::Index n = start.size();
  if (step.size() != n || lower.size() != n || upper.size() != n) {
    return InvalidArgumentError("Nelder-Mead: start, step, lower and upper must have one size");
  }
  if ((lower.array() > upper.array()).any()) {
    return InvalidArgumentError("Nelder-Mead: a lower bound exceeds its upper bound");
  }
  std::vector<Eigen::Index> free_dimensions;
  for (Eigen::Index d = 0; d < n; ++d) {
    if (step[d] > 0.0) free_dimensions.push_back(d);
  }
  const int dimension = static_cast<int>(free_dimensions.size());
  const auto clamp = [&](Eigen::VectorXd x) -> Eigen::VectorXd {
    return x.cwiseMax(lower).cwiseMin(upper);
  };
  const auto combine = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double t) {
    Eigen::VectorXd result = a;  // a + t (b − a) in the moving dimensions
    for (Eigen::Index d : free_dimensions) result[d] = a[d] + t * (b[d] - a[d]);
    return clamp(result);
  };
  NelderMeadResult result{start, start_cost, 0};
  int budget = options.max_evaluations;
  const auto evaluate = [&](const Eigen::VectorXd& x, double* value) -> Status {
    --budget;
    ++result.evaluations;
    OASIS_ASSIGN_OR_RETURN(*value, cost(x));
    if (*value < result.best_cost) {
      result.best_cost = *value;
      result.best = x;
    }
    return Status::Ok();
  };

  std::vector<std::pair<double, Eigen::VectorXd>> simplex{{start_cost, start}};
  if (dimension > 0 && budget >= dimension) {
    for (Eigen::Index d : free_dimensions) {
      Eigen::VectorXd vertex = start;
      vertex[d] += vertex[d] + step[d] <= upper[d] ? step[d] : -step[d];
      vertex = clamp(vertex);
      double value = 0.0;
      OASIS_RETURN_IF_ERROR(evaluate(vertex, &value));
      simplex.emplace_back(value, vertex);
    }
  }
  const auto by_cost = [](const auto& a, const auto& b) { return a.first < b.first; };
  while (dimension > 0 && static_cast<int>(simplex.size()) == dimension + 1 && budget > 0) {
    std::stable_sort(simplex.begin(), simplex.end(), by_cost);
    double span = 0.0;
    for (const auto& vertex : simplex) {
      for (Eigen::Index d : free_dimensions) {
        span = std::max(span, std::abs(vertex.second[d] - simplex[0].second[d]));
      }
    }
    if (span < options.tolerance) break;
    Eigen::VectorXd centroid = simplex[0].second;
    for (Eigen::Index d : free_dimensions) {
      centroid[d] = 0.0;
      for (int v = 0; v < dimension; ++v) centroid[d] += simplex[v].second[d] / dimension;
    }
    std::pair<double, Eigen::VectorXd>& worst = simplex.back();
    const double best_vertex_cost = simplex[0].first;
    const double second_worst_cost = simplex[dimension - 1].first;
    const Eigen::VectorXd reflected = combine(centroid, worst.second, -1.0);
    double reflected_cost = 0.0;
    OASIS_RETURN_IF_ERROR(evaluate(reflected, &reflected_cost));
    if (reflected_cost < best_vertex_cost) {
      worst = {reflected_cost, reflected};
      if (budget <= 0) break;
      const Eigen::VectorXd expanded = combine(centroid, reflected, 2.0);
      double expanded_cost = 0.0;
      OASIS_RETURN_IF_ERROR(evaluate(expanded, &expanded_cost));
      if (expanded_cost < reflected_cost) worst = {expanded_cost, expanded};
    } else if (reflected_cost < second_worst_cost) {
      worst = {reflected_cost, reflected};
    } else {
      if (budget <= 0) break;
      const bool outside = reflected_cost < worst.first;
      const Eigen::VectorXd contracted = combine(centroid, outside ? reflected : worst.second, 0.5);
      double contracted_cost = 0.0;
      OASIS_RETURN_IF_ERROR(evaluate(contracted, &contracted_cost));
      if (contracted_cost < std::min(reflected_cost, worst.first)) {
        worst = {contracted_cost, contracted};
      } else {
        if (budget < dimension) break;
        for (size_t v = 1; v < simplex.size(); ++v) {  // shrink towards the best vertex
          simplex[v].second = combine(simplex[0].second, simplex[v].second, 0.5);
          OASIS_RETURN_IF_ERROR(evaluate(simplex[v].second, &simplex[v].first));
        }
      }
    }
  }
  return result;
}

}  // namespace oasis
