// PlanningProblem: everything one planning event needs — the SLAM state (an information snapshot),
// where the robot is and where its nominal policy goes next, the saliency and registration models,
// and the noise models the virtual measurements are given (METHOD §5–6).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "oasis/core/information_snapshot.h"
#include "oasis/base/node_id.h"
#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis {

class SaliencyGp;
class LinkModel;
class LinkCalibration;
class SaliencyCalibration;

// The surveyed area: a rectangle origin + a·axis_u + b·axis_v, a ∈ [0, length_u], b ∈ [0, length_v]
// (seafloor: a horizontal rectangle at the survey depth; hull: a vertical one along the hull).
struct SurveyRegion {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitX();  // unit, along-track
  Eigen::Vector3d axis_v = Eigen::Vector3d::UnitY();  // unit, cross-track, orthogonal to axis_u
  double length_u = 10.0;                             // metres, > 0
  double length_v = 10.0;                             // metres, > 0

  Status Validate() const;
  // The point at region coordinates (a, b).
  Eigen::Vector3d PointAt(double a, double b) const { return origin + a * axis_u + b * axis_v; }
  // Region coordinates (a, b) of the projection of `point` onto the region's plane.
  Eigen::Vector2d CoordinatesOf(const Eigen::Vector3d& point) const;
  bool Contains(const Eigen::Vector3d& point, double tolerance = 1e-9) const;
};

struct PlanningProblem {
  std::shared_ptr<const InformationSnapshot> snapshot;  // must have a gauge
  NodeId current_node = 0;                              // the robot's latest keyframe
  // Poses the nominal policy reaches next, in order (≥ 1): the look-ahead chain.
  std::vector<Pose3> lookahead;
  // The nominal policy's poses after the look-ahead, in order, when the host knows them: the
  // horizon objective (RrgPlannerOptions::horizon_length > 0, docs/objective.md) then follows
  // them with the registrations they will make, and stops where they stop (the survey's end).
  // Absent: the horizon is a straight line over new ground.
  std::optional<std::vector<Pose3>> after_lookahead;
  SurveyRegion region;

  std::shared_ptr<const SaliencyGp> saliency;  // predicts S_L at virtual poses
  // Recalibrates the GP's predictions against the saliency images then had (SaliencyCalibration)
  // before they enter P_L; null: the GP's predictions as they are.
  std::shared_ptr<const SaliencyCalibration> saliency_calibration;
  std::shared_ptr<const LinkModel> link_model;  // registration success g and P_L
  // Maps the link model's P_L to the probability the planner uses (LinkCalibration, fitted to the
  // outcomes so far); null: P_L as the link model gives it.
  std::shared_ptr<const LinkCalibration> link_calibration;
  // For studies of the planner's decisions, not for vehicles: the probability that a registration
  // of a virtual pose at `virtual_position` (the planner's estimate, world frame) with the
  // snapshot's keyframe `target` succeeds. When set, it replaces the learned P_L (the saliency
  // GP's prediction at the virtual pose, the link model and both calibrations; the models must
  // still be given) of every registration the link proposer considers, along candidate paths and
  // along the horizon. The survey simulator sets it from its registration model (scenario key
  // `link_oracle`), to measure what better predictions could buy the planner
  // (docs/tradeoff.md). It must return a probability in [0, 1]. Empty (the default): P_L is
  // learned.
  using LinkOracle = std::function<double(const Eigen::Vector3d& virtual_position, NodeId target)>;
  LinkOracle link_oracle;

  Pose3 T_v_c;  // camera in vehicle (the extrinsic)
  // A past keyframe can register with a virtual pose when their positions are closer than this
  // (in the region's plane), metres, > 0.
  double footprint_radius = 1.0;
  // Loop closures are tried only with keyframes captured at least this long before the current
  // one (seconds, by the snapshot's metadata time; keyframes without a time are not excluded): the
  // robot's SLAM does not register a keyframe with its immediate predecessors, so the planner must
  // not expect such registrations either. ≥ 0, default 0 (no exclusion).
  double min_link_age = 0.0;
  // The vehicle's speed, m/s, so that a keyframe's age is measured when the robot gets to the
  // virtual pose: a pose d metres (in a straight line) from the current one is reached no earlier
  // than d / vehicle_speed later, when keyframes too young now may be old enough. ≥ 0, default 0
  // (unknown: ages are measured at the current keyframe, which expects too few registrations
  // ahead, e.g. none on the way down a new trackline next to the one just finished).
  double vehicle_speed = 0.0;
  // Information of one odometry step of odometry_step_length metres (order x y z θx θy θz); a
  // step of s metres gets odometry_step_length/s times it (noise variance grows with distance),
  // so the prediction does not depend on how finely a path is cut into virtual poses.
  Matrix6d odometry_information = Matrix6d::Identity();
  double odometry_step_length = 0.5;  // metres, > 0 (the keyframe spacing Δd)
  // Information of a 5-DOF registration (azimuth, elevation, rotation).
  Eigen::Matrix<double, 5, 5> registration_information = Eigen::Matrix<double, 5, 5>::Identity();
  // Depth and attitude (roll, pitch) information at every virtual pose, as the robot will have
  // them there; 0 leaves them out.
  double depth_information = 0.0;
  Eigen::Matrix2d attitude_information = Eigen::Matrix2d::Zero();

  // Positions the planner samples before its random samples, one per iteration, in order (e.g.
  // the previous event's best revisit, PlanResult::best_revisit_waypoints), so that a revisit
  // that was good a few metres ago is in the roadmap from the start. A position is moved into
  // the root's survey plane like a random sample; one outside the region is skipped. Empty by
  // default.
  std::vector<Eigen::Vector3d> first_samples;

  // Names the first invalid field: missing snapshot/models, no gauge, current node not in the
  // snapshot, empty look-ahead, non-finite or repeated poses in the look-ahead or after it,
  // invalid region or noise models.
  Status Validate() const;
};

}  // namespace oasis
