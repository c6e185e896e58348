// EdgeInformation: the delta information Λ_edge of one roadmap edge, computed once when the edge is
// made (METHOD §6) and added to every candidate path that traverses it.
//
// An edge from pose x_0 (its tail: the previous pose of whatever path traverses it) to x_m runs
// through virtual poses x_1 … x_m spaced at most `spacing` apart (positions interpolated
// linearly, rotations by slerp). Its information is the sum, at the mean poses (maximum-likelihood
// measurements: the mean does not move), of
//   odometry   x_{k−1} → x_k : RelativePoseFactor with the problem's odometry information scaled
//                              to the step length                               (Λ_odo)
//   depth, attitude at x_k   : when the problem gives them
//   registration x_k ↔ t     : CameraRegistrationFactor to each proposed keyframe t, times its
//                              success probability P_L and the share of a keyframe the robot
//                              takes over the step, min(1, |x_k − x_{k−1}| / Δd) (Δd the
//                              problem's odometry_step_length, the keyframe spacing: the robot
//                              registers keyframes, so a path cut into shorter steps expects no
//                              more registrations per metre)                  (Λ_cam)
// — the same factors, and the same Jacobians, the backend optimizes with.
//
// The information is kept twice, from one computation: summed by pose pair (`blocks`, what an
// information-form evaluator adds to Λ), and per virtual pose in the form a covariance-form
// evaluator applies it (`steps`: the odometry as a prediction, then the pose's measurements).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/planning/link_proposal.h"
#include "oasis/planning/planning_problem.h"

namespace oasis {

// A pose an information block refers to: a snapshot keyframe (by block index) or a pose of the
// edge (0 = the tail x_0, k = x_k).
struct PoseReference {
  enum class Kind { kKeyframe, kEdgePose };
  Kind kind = Kind::kEdgePose;
  int index = 0;

  static PoseReference Keyframe(int index) { return {Kind::kKeyframe, index}; }
  static PoseReference EdgePose(int index) { return {Kind::kEdgePose, index}; }
  bool operator==(const PoseReference& other) const {
    return kind == other.kind && index == other.index;
  }
  bool operator<(const PoseReference& other) const {
    return kind != other.kind ? kind < other.kind : index < other.index;
  }
};

// Λ(row, col) += block; an off-diagonal block stands for itself and its transpose at (col, row).
struct InformationBlock {
  PoseReference row;
  PoseReference col;
  Matrix6d block;
};

struct ExpectedLink {
  int edge_pose = 0;     // k of x_k
  ProposedLink link;
};

// What x_k adds, in covariance form. The odometry factor, information [[A, B], [Bᵀ, D]] on
// (x_{k−1}, x_k) with A = B D⁻¹ Bᵀ (a relative-pose factor: it says nothing about x_{k−1} alone),
// is the prediction x_k = F x_{k−1} + w, F = −D⁻¹Bᵀ, w ~ N(0, Q = D⁻¹). The measurements at x_k —
// depth, attitude and the registrations, times P_L — have information Ω = V Vᵀ on the stacked
// poses [x_k, registration_targets…] (6 rows each; fixed targets included: dropping a pose's rows
// of V gives Ω without that pose, as for the blocks).
struct EdgeStep {
  Matrix6d transition;          // F
  Matrix6d process_covariance;  // Q
  std::vector<int> registration_targets;  // snapshot block indices, distinct
  Eigen::MatrixXd measurement_root;       // V: 6(1 + targets) rows, a column per residual row
};

struct EdgeInformation {
  Pose3 tail;                // x_0
  std::vector<Pose3> poses;  // x_1 … x_m
  double length = 0.0;       // metres
  std::vector<InformationBlock> blocks;
  std::vector<EdgeStep> steps;  // one per pose x_1 … x_m
  std::vector<ExpectedLink> links;
  // Σ P_L of the faint registrations the robot will attempt on the edge, which `links` leave out
  // (LinkProposer: below the planner's min_link_probability).
  double faint_registrations = 0.0;

  int num_poses() const { return static_cast<int>(poses.size()); }
  // Σ P_L over the edge's expected registrations: its links and the faint ones.
  double expected_registrations() const;
};

// The edge from `tail` to `head`. InvalidArgument when they coincide or spacing ≤ 0; errors of
// the link proposer or the factors are passed on. `tail_path_distance`: metres the robot has
// travelled from the current keyframe when it leaves the tail, on a path known to the caller, so
// that the targets' ages are taken when it gets to each pose (LinkProposer::Propose); NaN (the
// default, a roadmap edge shared by every path through it) takes each pose's straight line.
StatusOr<EdgeInformation> ComputeEdgeInformation(
    const Pose3& tail, const Pose3& head, double spacing, const PlanningProblem& problem,
    const LinkProposer& proposer, double tail_path_distance = LinkProposer::kStraightLine);

// The edge from `tail` to `head` with no registrations: odometry, depth and attitude only, as over
// ground the map has not seen. InvalidArgument as ComputeEdgeInformation.
StatusOr<EdgeInformation> ComputeEdgeWithoutRegistrations(const Pose3& tail, const Pose3& head,
                                                          double spacing,
                                                          const PlanningProblem& problem);

// The same edge with its registrations' outcomes decided: links[j] (in `links` order) made with
// weight 1 where succeeded[j], left out where not — one sample of what the robot will measure
// (ExpectedPathUncertainty). InvalidArgument unless there is one outcome per link; `problem` must
// be the one the edge was computed for.
StatusOr<EdgeInformation> EdgeWithOutcomes(const EdgeInformation& edge,
                                           const std::vector<bool>& succeeded,
                                           const PlanningProblem& problem);

// The interpolated poses x_1 … x_m from tail to head, at most `spacing` apart.
std::vector<Pose3> InterpolatePoses(const Pose3& tail, const Pose3& head, double spacing);

}  // namespace oasis
