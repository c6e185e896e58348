#include "oasis/planning/horizon_utility.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <string>

namespace oasis {

StatusOr<HorizonUtility> HorizonUtility::Create(const PlanningProblem& problem, double length,
                                                UtilityCriterion criterion) {
  if (!(length > 0.0 && std::isfinite(length))) {
    std::ostringstream message;
    message << "horizon length must be positive and finite, got " << length;
    return InvalidArgumentError(message.str());
  }
  if (problem.lookahead.empty() || problem.snapshot == nullptr) {
    return InvalidArgumentError("horizon: the problem needs a snapshot and a look-ahead");
  }
  OASIS_ASSIGN_OR_RETURN(const int current, problem.snapshot->IndexOf(problem.current_node));
  const Pose3& last = problem.lookahead.back();
  const Eigen::Vector3d before = problem.lookahead.size() > 1
                                     ? problem.lookahead[problem.lookahead.size() - 2].translation
                                     : problem.snapshot->position(current);
  const Eigen::Vector3d direction = (last.translation - before).normalized();
  const Pose3 end(last.translation + length * direction, last.rotation);
  OASIS_ASSIGN_OR_RETURN(EdgeInformation edge,
                         ComputeEdgeWithoutRegistrations(last, end, problem.odometry_step_length,
                                                         problem));
  // MeanUncertainty keeps V in fixed-capacity storage of 6 columns (one per residual row: depth
  // and attitude give 3).
  for (const EdgeStep& step : edge.steps) {
    if (step.measurement_root.cols() > kPoseTangentSize) {
      return InvalidArgumentError("horizon: the measurements on a pose have " +
                                  std::to_string(step.measurement_root.cols()) +
                                  " residual rows, at most 6 are supported");
    }
  }
  return HorizonUtility(std::move(edge), criterion);
}

StatusOr<double> HorizonUtility::MeanUncertainty(const Matrix6d& terminal) const {
  Matrix6d covariance = terminal;
  double sum = 0.0;
  for (const EdgeStep& step : edge_.steps) {
    covariance = step.transition * covariance * step.transition.transpose() +
                 step.process_covariance;
    // V has 6 rows (x_k alone, no registrations) and at most 6 columns (checked by Create): no
    // heap in this loop.
    using Root = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
    using Inner = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
    const Root V = step.measurement_root;
    if (V.cols() > 0) {
      const Root G = covariance * V;
      Inner inner = V.transpose() * G;
      inner.diagonal().array() += 1.0;
      covariance -= G * Eigen::LLT<Inner>(inner).solve(G.transpose());
    }
    covariance = 0.5 * (covariance + covariance.transpose()).eval();
    const double uncertainty = Utility(covariance, criterion_);
    if (!(uncertainty > 0.0)) {
      return NumericalFailureError("a pose's covariance along the horizon is not positive definite");
    }
    sum += uncertainty;
  }
  return sum / static_cast<double>(edge_.steps.size());
}

}  // namespace oasis
