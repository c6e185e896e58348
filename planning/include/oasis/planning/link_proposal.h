// LinkProposer: which past keyframes a (virtual) pose would try to register with, and how likely
// each registration is to succeed (Kim & Eustice 2013; METHOD §4).
//
// Candidates are the snapshot's keyframes closer than the camera footprint (in the survey
// region's plane) and, when the problem sets min_link_age, at least that old when the robot gets
// to the virtual pose: at the current keyframe's time plus the distance travelled over the
// problem's vehicle_speed (with no speed, at the current time). The distance is the path's when
// the caller knows the path (a candidate's edges, re-made for the selection: RrgPlanner), else the
// straight line, the least any path travels (a roadmap edge, made once for every path through it).
// Each is scored by the expected information gain of the registration times the target's saliency,
//     score = S_Lt · ½ log |I + J Σ Jᵀ|,      J = [J_t  J_v]  (whitened 5×12 registration Jacobian)
// with Σ = blockdiag(Σ_t, Σ_c): the target's marginal and the current pose's marginal standing in
// for the virtual pose's (our choice: the virtual pose's covariance depends on the path, which is
// not known when an edge is made; the cross-covariance is left out). Each gets its success
// probability P_L from the saliency GP's prediction at the virtual pose and the link model (the
// censored expectation of METHOD §4). Those of at least `min_probability` are scored, and the best
// `max_links` are the links the planner models; with LinkOrder::kSaliency only the `max_links`
// most salient targets are candidates, as a frontend ranking by texture would try. A robot's SLAM
// tries up to `max_links`
// registrations at a keyframe whatever their P_L, so the slots left are filled by faint attempts,
// those below `min_probability`, the most salient targets first. They stay out of the links (they
// would cost the evaluator's time and a target marginal each, for little information), but they
// do close loops now and then, so their summed P_L counts in the expected registrations.
//
// Marginals are recovered once per target and cached: not thread-safe.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "oasis/core/covariance_recovery.h"
#include "oasis/planning/planning_problem.h"
#include "oasis/planning/spatial_index.h"

namespace oasis {

// Which targets the robot's SLAM tries at a keyframe, so the planner expects the same ones.
enum class LinkOrder {
  // The best `max_links` by score among the targets of P_L ≥ `min_probability` (Kim & Eustice
  // 2013; METHOD §4): a frontend that ranks by the same information gain.
  kGainTimesSaliency,
  // The `max_links` most salient targets, nearest first among equals, whatever their gain: a
  // frontend that ranks by texture alone (the survey simulator's SlamSession::ProposeLinks).
  // Those of P_L ≥ `min_probability` are modelled, the others are faint.
  kSaliency,
};
// "gain" / "saliency" (config keys, flags), and back: InvalidArgument naming the text.
const char* ToString(LinkOrder order);
StatusOr<LinkOrder> ParseLinkOrder(std::string_view text);

struct ProposedLink {
  int target_index = 0;       // block index in the snapshot
  double score = 0.0;
  double probability = 0.0;   // P_L
};

class LinkProposer {
 public:
  // `problem` and `covariance` must outlive the proposer; `covariance` factorizes the problem's
  // snapshot. Fails when the current pose's marginal cannot be recovered.
  static StatusOr<LinkProposer> Create(const PlanningProblem* problem,
                                       const CovarianceRecovery* covariance, int max_links,
                                       double min_probability,
                                       LinkOrder order = LinkOrder::kGainTimesSaliency);

  // The modelled links of a virtual pose, highest score first (may be empty). `faint_probability`,
  // when given, receives Σ P_L of the faint attempts (0 if none). `path_distance`: metres the
  // robot travels from the current keyframe to the virtual pose along its path, when known; NaN
  // (the default) takes the straight line. A distance below the straight line is taken as it.
  StatusOr<std::vector<ProposedLink>> Propose(const Pose3& virtual_pose,
                                              double* faint_probability = nullptr,
                                              double path_distance = kStraightLine) const;

  // The path_distance that stands for "not known: the straight line".
  static constexpr double kStraightLine = std::numeric_limits<double>::quiet_NaN();

 private:
  LinkProposer(const PlanningProblem* problem, const CovarianceRecovery* covariance,
               int max_links, double min_probability, LinkOrder order, Matrix6d current_marginal);
  StatusOr<Matrix6d> TargetMarginal(int target_index) const;
  // ½ log|I + J Σ Jᵀ| of a registration from `target` to the virtual pose; empty when the two
  // have no baseline (nothing a registration could measure).
  StatusOr<std::optional<double>> InformationGain(int target, const Pose3& virtual_pose) const;
  // PlanningProblem::link_oracle's probability, InvalidArgument naming the keyframe when it is not
  // in [0, 1].
  StatusOr<double> OracleProbability(const Pose3& virtual_pose, NodeId target) const;

  const PlanningProblem* problem_;
  const CovarianceRecovery* covariance_;
  int max_links_;
  double min_probability_;
  LinkOrder order_;
  Matrix6d current_marginal_;
  // Targets captured after this, plus the time to get to the virtual pose, are not proposed
  // (+inf: no limit).
  double latest_target_time_;
  Eigen::Vector3d current_position_;
  std::shared_ptr<const SpatialIndex> keyframes_;
  mutable std::unordered_map<int, Matrix6d> marginal_cache_;
};

}  // namespace oasis
