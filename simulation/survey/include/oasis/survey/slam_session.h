// SlamSession: the vehicle's SLAM backend during a simulated survey — a PoseGraph fed keyframe
// by keyframe with what the sensors measured (odometry, depth, roll and pitch, local saliency)
// and with the camera registrations that succeeded, optimized incrementally, and asked for the
// current uncertainty U and for link proposals. It sees only measurements, never the truth.
#pragma once

#include <memory>
#include <vector>

#include "oasis/core/covariance_recovery.h"
#include "oasis/core/information_snapshot.h"
#include "oasis/core/pose_graph.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/survey/world.h"

namespace oasis::survey {

// Registrations need a baseline: keyframes closer than this (metres) are not tried (the 5-DOF
// bearing is ill-defined near pure rotation), by the SLAM estimate when proposing and, with the
// synthetic model, by the truth when simulating the attempt (image registrations need parallax
// of their own: two_view_registration.h).
inline constexpr double kMinimumRegistrationBaseline = 0.2;

struct KeyframeMeasurement {
  Pose3 odometry;             // T_previous_new as dead reckoning measured it (ignored for the first)
  double step_length = 0.0;   // metres travelled since the previous keyframe
  double depth = 0.0;         // measured world z, metres
  double roll = 0.0, pitch = 0.0;  // measured, radians
  double saliency = 0.0;      // measured S_L of the keyframe image
  double time = 0.0;          // seconds
};

class SlamSession {
 public:
  // The first keyframe is anchored by a prior at `start` (the vehicle knows where it starts).
  // Uses the world's geometry only (its survey plane and camera extrinsic), never its truth;
  // `world` must outlive the session.
  SlamSession(const World& world, const Pose3& start);

  // Adds keyframe `id` with an initial estimate from dead reckoning. Ids go 0, 1, 2, …
  // (InvalidArgument otherwise): they index the simulator's per-keyframe records.
  Status AddKeyframe(NodeId id, const KeyframeMeasurement& measurement);
  // The past keyframes SLAM proposes to register the newest one with: those whose estimated
  // camera footprint overlaps (in the survey plane), at least 2·footprint of path back, the most
  // salient (by measured S_L) first, at most links_per_keyframe of them.
  // path_lengths[id]: metres travelled when keyframe id was taken (InvalidArgument if too short).
  StatusOr<std::vector<NodeId>> ProposeLinks(NodeId current, const std::vector<double>& path_lengths) const;
  // Adds a registration that succeeded; false when the scenario's screening refused it
  // (Scenario::screen_registrations: its χ² test against the current estimate failed).
  StatusOr<bool> AddRegistration(NodeId target, NodeId current,
                                 const CameraRegistrationMeasurement& measurement);
  // Re-optimizes the graph from the current estimate.
  Status Optimize();

  // The snapshot at the current estimate (cached until the graph changes).
  StatusOr<std::shared_ptr<const InformationSnapshot>> Snapshot();
  // The covariance recovery of the current snapshot (factorized once per graph revision).
  StatusOr<const CovarianceRecovery*> Covariance();
  // U = det(Σ)^(1/6) of keyframe `id` (m-rad), from the current snapshot.
  StatusOr<double> Uncertainty(NodeId id);

  // NotFound naming an unknown keyframe.
  StatusOr<Pose3> Estimate(NodeId id) const;
  const PoseGraph& graph() const { return graph_; }
  const Eigen::Matrix<double, 5, 5>& registration_information() const { return registration_information_; }
  const Matrix6d& odometry_information() const { return odometry_information_; }

 private:
  // Whether the registration agrees with the current estimate: d² = rᵀ(I + JΣJᵀ)⁻¹r ≤ χ²₅(0.999),
  // r and J the factor's whitened residual and Jacobian there, Σ the joint covariance of the two.
  StatusOr<bool> Consistent(const CameraRegistrationFactor& factor, NodeId target, NodeId current);

  const World& world_;
  const Scenario& scenario_;
  Pose3 T_v_c_;
  Pose3 start_;
  PoseGraph graph_;
  Matrix6d odometry_information_;  // per Δd step
  Eigen::Matrix<double, 5, 5> registration_information_;
  std::shared_ptr<const InformationSnapshot> snapshot_;
  std::uint64_t snapshot_revision_ = ~std::uint64_t{0};
  std::unique_ptr<CovarianceRecovery> covariance_;  // of snapshot_, when recovered
  NodeId latest_ = -1;
};

}  // namespace oasis::survey
