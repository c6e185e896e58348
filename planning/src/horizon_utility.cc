#include "oasis/planning/horizon_utility.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "oasis/planning/link_proposal.h"

namespace oasis {
namespace {

double PathLength(const Eigen::Vector3d& start, const std::vector<Pose3>& poses) {
  double length = 0.0;
  Eigen::Vector3d previous = start;
  for (const Pose3& pose : poses) {
    length += (pose.translation - previous).norm();
    previous = pose.translation;
  }
  return length;
}

// The poses every `step` metres or less along the polyline from `start` through `corners`, up to
// `length` metres (each corner kept, so that a step never cuts one).
std::vector<Pose3> CutPolyline(const Pose3& start, const std::vector<Pose3>& corners,
                               double length, double step) {
  std::vector<Pose3> poses;
  Pose3 tail = start;
  double travelled = 0.0;
  for (const Pose3& corner : corners) {
    const double leg = (corner.translation - tail.translation).norm();
    if (leg < 1e-9) continue;  // a repeated corner (PlanningProblem::Validate refuses them)
    if (travelled + leg >= length) {
      const double s = (length - travelled) / leg;
      if (length - travelled > 1e-6) {  // no step shorter than PlanningProblem::Validate allows
        const Pose3 end(tail.translation + s * (corner.translation - tail.translation),
                        tail.rotation.slerp(s, corner.rotation).normalized());
        for (const Pose3& pose : InterpolatePoses(tail, end, step)) poses.push_back(pose);
      }
      return poses;
    }
    for (const Pose3& pose : InterpolatePoses(tail, corner, step)) poses.push_back(pose);
    travelled += leg;
    tail = corner;
  }
  return poses;
}

}  // namespace

StatusOr<HorizonUtility> HorizonUtility::Create(const PlanningProblem& problem, double length,
                                                UtilityCriterion criterion,
                                                const LinkProposer* proposer) {
  if (!(length > 0.0 && std::isfinite(length))) {
    std::ostringstream message;
    message << "horizon length must be positive and finite, got " << length;
    return InvalidArgumentError(message.str());
  }
  if (problem.lookahead.empty() || problem.snapshot == nullptr) {
    return InvalidArgumentError("horizon: the problem needs a snapshot and a look-ahead");
  }
  OASIS_ASSIGN_OR_RETURN(const int current, problem.snapshot->IndexOf(problem.current_node));
  const Eigen::Vector3d current_position = problem.snapshot->position(current);
  const Pose3& last = problem.lookahead.back();
  std::vector<Pose3> poses;
  const bool along_policy = problem.after_lookahead.has_value();
  if (along_policy) {
    for (size_t k = 0; k < problem.after_lookahead->size(); ++k) {
      const Pose3& pose = (*problem.after_lookahead)[k];
      if (!pose.translation.allFinite() || !pose.rotation.coeffs().allFinite()) {
        return InvalidArgumentError("horizon: PlanningProblem.after_lookahead[" +
                                    std::to_string(k) + "] is not finite");
      }
    }
    poses = CutPolyline(last, *problem.after_lookahead, length, problem.odometry_step_length);
  } else {
    const Eigen::Vector3d before = problem.lookahead.size() > 1
                                       ? problem.lookahead[problem.lookahead.size() - 2].translation
                                       : current_position;
    const Eigen::Vector3d direction = (last.translation - before).normalized();
    const Pose3 end(last.translation + length * direction, last.rotation);
    poses = InterpolatePoses(last, end, problem.odometry_step_length);
  }
  // Ages of the targets are taken when the robot gets to each step along the nominal path.
  double travelled = PathLength(current_position, problem.lookahead);
  std::vector<EdgeInformation> steps;
  steps.reserve(poses.size());
  Pose3 tail = last;
  for (const Pose3& head : poses) {
    // One pose per step: the spacing is at least the step's length.
    const double spacing = std::max(problem.odometry_step_length,
                                    (head.translation - tail.translation).norm());
    StatusOr<EdgeInformation> step =
        along_policy && proposer != nullptr
            ? ComputeEdgeInformation(tail, head, spacing, problem, *proposer, travelled)
            : ComputeEdgeWithoutRegistrations(tail, head, spacing, problem);
    OASIS_RETURN_IF_ERROR(step.status().WithContext("horizon step " +
                                                    std::to_string(steps.size())));
    // MeanUncertainty keeps V in fixed-capacity storage of 6 columns (one per residual row:
    // depth and attitude give 3).
    const EdgeStep& only = step->steps.front();
    if (only.registration_targets.empty() && only.measurement_root.cols() > kPoseTangentSize) {
      return InvalidArgumentError("horizon: the measurements on a pose have " +
                                  std::to_string(only.measurement_root.cols()) +
                                  " residual rows, at most 6 are supported");
    }
    travelled += step->length;
    tail = head;
    steps.push_back(*std::move(step));
  }
  return HorizonUtility(std::move(steps), length, criterion);
}

HorizonUtility::HorizonUtility(std::vector<EdgeInformation> steps, double length,
                               UtilityCriterion criterion)
    : steps_(std::move(steps)), length_(length), criterion_(criterion) {
  for (const EdgeInformation& step : steps_) has_registrations_ |= !step.links.empty();
}

std::vector<const EdgeInformation*> HorizonUtility::step_pointers() const {
  std::vector<const EdgeInformation*> pointers;
  pointers.reserve(steps_.size());
  for (const EdgeInformation& step : steps_) pointers.push_back(&step);
  return pointers;
}

StatusOr<double> HorizonUtility::Mean(const std::vector<double>& uncertainties) const {
  if (uncertainties.size() != steps_.size()) {
    return InvalidArgumentError("horizon: " + std::to_string(uncertainties.size()) +
                                " uncertainties given for " + std::to_string(steps_.size()) +
                                " steps");
  }
  double sum = 0.0;
  for (size_t k = 0; k < steps_.size(); ++k) sum += steps_[k].length * uncertainties[k];
  return sum / length_;
}

StatusOr<double> HorizonUtility::MeanUncertainty(const Matrix6d& terminal) const {
  if (has_registrations_) {
    return FailedPreconditionError(
        "the horizon expects registrations: its uncertainty needs the path's joint state");
  }
  Matrix6d covariance = terminal;
  std::vector<double> uncertainties;
  uncertainties.reserve(steps_.size());
  for (const EdgeInformation& edge : steps_) {
    const EdgeStep& step = edge.steps.front();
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
    uncertainties.push_back(uncertainty);
  }
  return Mean(uncertainties);
}

StatusOr<double> HorizonUtility::MeanAfter(const ReducedPathEvaluator& evaluator,
                                           const ReducedPathState& terminal) const {
  std::vector<double> uncertainties;
  uncertainties.reserve(steps_.size());
  const ReducedPathState* state = &terminal;
  std::shared_ptr<const ReducedPathState> next;
  for (const EdgeInformation& step : steps_) {
    OASIS_ASSIGN_OR_RETURN(next, evaluator.Extend(*state, step));
    state = next.get();
    OASIS_ASSIGN_OR_RETURN(const PathUncertainty at_step, evaluator.Uncertainty(*state));
    uncertainties.push_back(at_step.uncertainty);
  }
  return Mean(uncertainties);
}

StatusOr<double> HorizonUtility::MeanAlong(const PathEvaluator& evaluator,
                                           const std::vector<const EdgeInformation*>& path,
                                           const std::vector<const EdgeInformation*>& steps) const {
  if (steps.size() != steps_.size()) {
    return InvalidArgumentError("horizon: " + std::to_string(steps.size()) + " steps given for " +
                                std::to_string(steps_.size()));
  }
  if (steps.empty()) return 0.0;
  std::vector<const EdgeInformation*> whole = path;
  whole.insert(whole.end(), steps.begin(), steps.end());
  OASIS_ASSIGN_OR_RETURN(const std::vector<PathUncertainty> along,
                         evaluator.EvaluatePrefixes(whole, path.size() + 1));
  std::vector<double> uncertainties;
  uncertainties.reserve(along.size());
  for (const PathUncertainty& at_step : along) uncertainties.push_back(at_step.uncertainty);
  return Mean(uncertainties);
}

}  // namespace oasis
