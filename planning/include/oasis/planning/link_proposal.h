// LinkProposer: which past keyframes a (virtual) pose would try to register with, and how likely
// each registration is to succeed (Kim & Eustice 2013; METHOD §4).
//
// Candidates are the snapshot's keyframes closer than the camera footprint (in the survey
// region's plane) and, when the problem sets min_link_age, captured at least that long before the
// current keyframe. Each is scored by the expected information gain of the registration times the
// target's saliency,
//     score = S_Lt · ½ log |I + J Σ Jᵀ|,      J = [J_t  J_v]  (whitened 5×12 registration Jacobian)
// with Σ = blockdiag(Σ_t, Σ_c): the target's marginal and the current pose's marginal standing in
// for the virtual pose's (our choice: the virtual pose's covariance depends on the path, which is
// not known when an edge is made; the cross-covariance is left out). Each gets its success
// probability P_L from the saliency GP's prediction at the virtual pose and the link model (the
// censored expectation of METHOD §4); those below `min_probability` are dropped, and the best
// `max_links` of the rest are kept.
//
// Marginals are recovered once per target and cached: not thread-safe.
#pragma once

#include <memory>
#include <unordered_map>
#include <vector>

#include "oasis/core/covariance_recovery.h"
#include "oasis/planning/planning_problem.h"
#include "oasis/planning/spatial_index.h"

namespace oasis {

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
                                       double min_probability);

  // The best links of a virtual pose, highest score first (may be empty).
  StatusOr<std::vector<ProposedLink>> Propose(const Pose3& virtual_pose) const;

 private:
  LinkProposer(const PlanningProblem* problem, const CovarianceRecovery* covariance,
               int max_links, double min_probability, Matrix6d current_marginal);
  StatusOr<Matrix6d> TargetMarginal(int target_index) const;

  const PlanningProblem* problem_;
  const CovarianceRecovery* covariance_;
  int max_links_;
  double min_probability_;
  Matrix6d current_marginal_;
  double latest_target_time_;  // targets captured later are not proposed (+inf: no limit)
  std::shared_ptr<const SpatialIndex> keyframes_;
  mutable std::unordered_map<int, Matrix6d> marginal_cache_;
};

}  // namespace oasis
