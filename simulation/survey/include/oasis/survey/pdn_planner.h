// PdnPlanner: the perception-driven navigation baseline (Kim & Eustice 2015; METHOD §7). When the
// current uncertainty exceeds U_upper, it picks, among the salient past keyframes, the revisit
// target with the best ratio of expected uncertainty reduction to the distance there and back:
//
//   ratio(t) = (U_now − E[U_back]) / (2 d),   E[U_back] = P_L U(Σ_back | closure) + (1 − P_L) U(Σ_back)
//
// with d the straight distance to t, P_L the link probability from the target's saliency (the
// linearly interpolated saliency at the target is its own; no GP, no variance), and Σ_back the
// covariance after going straight to t (odometry), registering with t there (one 5-DOF
// registration, Woodbury update of the joint covariance of t and the vehicle), and coming
// straight back — each way in keyframe steps of odometry with the depth and roll/pitch
// measurements every keyframe has. Candidate targets: the keyframes other than the current one,
// not fixed, of measured S_L ≥ min_target_saliency and at least min_path_gap of path back; the best
// ratio wins, if positive.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "oasis/core/covariance_recovery.h"
#include "oasis/planning/link_model.h"
#include "oasis/planning/sensor_model.h"

namespace oasis::survey {

struct PdnInputs {
  Pose3 T_v_c;
  // The vehicle's sensors as the map models them: odometry per odometry_step_length metres, the
  // registration's noise, and the depth and roll/pitch every keyframe measures (σ 0: none).
  SensorModel sensors;
  double odometry_step_length = 0.5;
  double min_target_saliency = 0.5;  // "salient" keyframes: measured S_L at least this
  double min_path_gap = 0.0;         // targets at least this far back along the path, metres
  double min_baseline = 0.2;         // metres between the target and the registering pose
};

struct PdnChoice {
  NodeId target = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // where to go: the target's estimated position
  double ratio = 0.0;
  double expected_uncertainty = 0.0;  // E[U_back]
};

// The best target, or nullopt when no target reduces the expected uncertainty. path_lengths[id]
// is the path travelled when keyframe id was taken (InvalidArgument when a snapshot node has
// none), or when inputs.sensors is invalid (naming the field). Errors from the covariance recovery
// (a snapshot without gauge, an unknown current node).
// `covariance` is the recovery of the snapshot to plan on (e.g. SlamSession::Covariance()).
StatusOr<std::optional<PdnChoice>> ChoosePdnTarget(const CovarianceRecovery& covariance,
                                                   NodeId current, const std::vector<double>& path_lengths,
                                                   const LinkModel& link_model, const PdnInputs& inputs);

}  // namespace oasis::survey
