#include "oasis/planning/planning_problem.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

namespace oasis {
namespace {
bool IsPositiveDefinite(const Eigen::MatrixXd& matrix) {
  if (!matrix.allFinite() || !matrix.isApprox(matrix.transpose(), 1e-9)) return false;
  return Eigen::LLT<Eigen::MatrixXd>(matrix).info() == Eigen::Success;
}
}  // namespace

Status SurveyRegion::Validate() const {
  std::ostringstream message;
  if (!origin.allFinite()) {
    message << "SurveyRegion.origin must be finite";
  } else if (!(std::abs(axis_u.norm() - 1.0) < 1e-6) || !(std::abs(axis_v.norm() - 1.0) < 1e-6) ||
             !(std::abs(axis_u.dot(axis_v)) < 1e-6)) {
    message << "SurveyRegion.axis_u and axis_v must be orthonormal, got (" << axis_u.transpose()
            << ") and (" << axis_v.transpose() << ")";
  } else if (!(length_u > 0.0 && std::isfinite(length_u)) ||
             !(length_v > 0.0 && std::isfinite(length_v))) {
    message << "SurveyRegion.length_u and length_v must be positive, got " << length_u << " and "
            << length_v;
  } else {
    return Status::Ok();
  }
  return InvalidArgumentError(message.str());
}

Eigen::Vector2d SurveyRegion::CoordinatesOf(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d offset = point - origin;
  return Eigen::Vector2d(offset.dot(axis_u), offset.dot(axis_v));
}

bool SurveyRegion::Contains(const Eigen::Vector3d& point, double tolerance) const {
  const Eigen::Vector2d ab = CoordinatesOf(point);
  return ab.x() >= -tolerance && ab.x() <= length_u + tolerance && ab.y() >= -tolerance &&
         ab.y() <= length_v + tolerance;
}

Status PlanningProblem::Validate() const {
  std::ostringstream message;
  if (snapshot == nullptr) {
    message << "PlanningProblem.snapshot is null";
  } else if (!snapshot->has_gauge()) {
    message << "PlanningProblem.snapshot has no gauge (no prior and no fixed node): its "
               "covariance is undefined";
  } else if (!snapshot->IndexOf(current_node).ok()) {
    message << "PlanningProblem.current_node " << current_node << " is not in the snapshot";
  } else if (lookahead.empty()) {
    message << "PlanningProblem.lookahead is empty: the nominal policy must give at least one pose";
  } else if (saliency == nullptr || link_model == nullptr) {
    message << "PlanningProblem.saliency and link_model must be set";
  } else if (!(footprint_radius > 0.0 && std::isfinite(footprint_radius))) {
    message << "PlanningProblem.footprint_radius must be positive, got " << footprint_radius;
  } else if (!(min_link_age >= 0.0 && std::isfinite(min_link_age))) {
    message << "PlanningProblem.min_link_age must be finite and >= 0, got " << min_link_age;
  } else if (!(vehicle_speed >= 0.0 && std::isfinite(vehicle_speed))) {
    message << "PlanningProblem.vehicle_speed must be finite and >= 0, got " << vehicle_speed;
  } else if (!(odometry_step_length > 0.0 && std::isfinite(odometry_step_length))) {
    message << "PlanningProblem.odometry_step_length must be positive, got " << odometry_step_length;
  } else if (!IsPositiveDefinite(odometry_information)) {
    message << "PlanningProblem.odometry_information must be symmetric positive definite";
  } else if (!IsPositiveDefinite(registration_information)) {
    message << "PlanningProblem.registration_information must be symmetric positive definite";
  } else if (!(depth_information >= 0.0 && std::isfinite(depth_information))) {
    message << "PlanningProblem.depth_information must be >= 0, got " << depth_information;
  } else if (!attitude_information.isZero(0.0) && !IsPositiveDefinite(attitude_information)) {
    message << "PlanningProblem.attitude_information must be zero or positive definite";
  } else {
    Eigen::Vector3d previous = snapshot->position(*snapshot->IndexOf(current_node));
    for (size_t k = 0; k < lookahead.size(); ++k) {
      const std::string field = "PlanningProblem.lookahead[" + std::to_string(k) + "]";
      OASIS_RETURN_IF_ERROR(CheckPose(lookahead[k], field));
      if ((lookahead[k].translation - previous).norm() < 1e-6) {
        return InvalidArgumentError(field + " coincides with the pose before it (" +
                                    (k == 0 ? std::string("the current node") : "lookahead[" +
                                     std::to_string(k - 1) + "]") + "): the chain needs steps");
      }
      previous = lookahead[k].translation;
    }
    for (size_t k = 0; after_lookahead && k < after_lookahead->size(); ++k) {
      const std::string field = "PlanningProblem.after_lookahead[" + std::to_string(k) + "]";
      OASIS_RETURN_IF_ERROR(CheckPose((*after_lookahead)[k], field));
      if (((*after_lookahead)[k].translation - previous).norm() < 1e-6) {
        return InvalidArgumentError(field + " coincides with the pose before it");
      }
      previous = (*after_lookahead)[k].translation;
    }
    OASIS_RETURN_IF_ERROR(CheckPose(T_v_c, "PlanningProblem.T_v_c"));
    for (size_t k = 0; k < first_samples.size(); ++k) {
      if (!first_samples[k].allFinite()) {
        return InvalidArgumentError("PlanningProblem.first_samples[" + std::to_string(k) +
                                    "] is not finite");
      }
    }
    return region.Validate();
  }
  return InvalidArgumentError(message.str());
}

}  // namespace oasis
