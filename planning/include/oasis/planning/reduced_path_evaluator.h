// ReducedPathEvaluator: exact terminating covariances whose per-candidate cost does not depend on
// the map size (the reduction behind rAMDL, Kopitkov & Indelman 2017).
//
// A candidate's factors touch only its virtual poses, the current keyframe c and the keyframes T
// its registrations link to. Marginalizing every other keyframe from Λ_path leaves, exactly,
// the snapshot's prior marginal on (c, T) — the inverse of their joint covariance Σ_{cT} — plus
// the path's own factors. And a virtual pose, once passed, gets no further factor: it is
// eliminated (Schur complement) as soon as the next one is added. So a candidate is summarized by
//     R  — the path's factor information reduced onto (c, T, x_last)
// and extending it by one edge costs a few small dense operations; then
//     Σ_term = [(R + Σ_{cT}⁻¹ ⊕ 0)⁻¹]_{x_last}.
// Σ_{cT} comes from one event-wide cache of joint covariances of c and every keyframe the
// roadmap's edges link to, recovered from the snapshot's factorization when new targets appear.
// Equal to ReferencePathEvaluator (the tests check 1e-9). The per-candidate cost does not depend
// on the map's size n, but grows with the number of keyframes the candidate registers with; the
// joint covariance cache grows by one sparse solve per new target (a cost that grows with n).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "oasis/core/covariance_recovery.h"
#include "oasis/planning/edge_information.h"
#include "oasis/planning/path_evaluator.h"

namespace oasis {

// A candidate path reduced onto (c, T, x_last): blocks in that order; x_last is absent at the
// root (the path ends at c).
struct ReducedPathState {
  std::vector<int> targets;     // snapshot block indices of T, in order of appearance
  bool has_virtual = false;     // whether x_last exists
  Eigen::MatrixXd information;  // 6(1 + |T| + has_virtual) square
};

class ReducedPathEvaluator final : public PathEvaluator {
 public:
  // `covariance` factorizes the snapshot and must outlive the evaluator. FailedPrecondition when
  // the current keyframe is fixed (use the reference evaluator then). Not thread-safe: the joint
  // covariance cache grows as paths reach new keyframes.
  static StatusOr<ReducedPathEvaluator> Create(const CovarianceRecovery* covariance,
                                               NodeId current_node, UtilityCriterion criterion);

  // The state of the empty path (the current keyframe).
  std::shared_ptr<const ReducedPathState> Root() const;
  // The state after traversing `edge` from `state`.
  StatusOr<std::shared_ptr<const ReducedPathState>> Extend(const ReducedPathState& state,
                                                           const EdgeInformation& edge) const;
  // Σ_term and U of a state.
  StatusOr<PathUncertainty> Uncertainty(const ReducedPathState& state) const;

  // PathEvaluator: extends from the root along `path` (no caching).
  StatusOr<PathUncertainty> Evaluate(const std::vector<const EdgeInformation*>& path) const override;

 private:
  ReducedPathEvaluator(const CovarianceRecovery* covariance, int current_index,
                       UtilityCriterion criterion);
  // Makes sure the joint covariance cache covers `targets`.
  Status CoverTargets(const std::vector<int>& targets) const;

  const CovarianceRecovery* covariance_;
  int current_index_;
  UtilityCriterion criterion_;
  // Joint covariance of [c, cached_targets_...], 6 rows per pose.
  mutable std::vector<int> cached_targets_;
  mutable std::vector<int> cache_slot_;  // per snapshot block: its slot in the cache (0 = c), −1
  mutable Eigen::MatrixXd joint_covariance_;
};

}  // namespace oasis
