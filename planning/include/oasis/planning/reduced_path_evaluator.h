// ReducedPathEvaluator: exact terminating covariances at a per-candidate cost that does not grow
// with the map (the reduction behind rAMDL, Kopitkov & Indelman 2017), in covariance form.
//
// A candidate's factors touch only its virtual poses, the current keyframe c and the keyframes T
// it registers with. So the posterior of the map's other keyframes never needs to be formed: a
// candidate is summarized by the joint posterior covariance P of (x_last, c, T), and extending it
// along an edge is a Kalman filter over that small state. Per virtual pose x_k (EdgeStep):
//   predict   x_k = F x_{k−1} + w: x_k's rows are F times x_{k−1}'s, Σ_kk = F Σ Fᵀ + Q, and
//             x_{k−1} (no later factor touches it) leaves the state;
//   augment   a keyframe t registered with for the first time enters from the prior: the path
//             has only informed (c, T), so t = A (c, T) + e with A = Σ_{t,S} Σ_S⁻¹ (S = c, T;
//             prior covariances from the event's KeyframeCovarianceCache), which gives its
//             posterior rows A P_{S,·} and Var(t) = Σ_tt − A Σ_{S,t} + A P_SS Aᵀ;
//   update    the measurements at x_k, Ω = V Vᵀ on [x_k, targets], as one Woodbury update
//             P ← P − G (I + VᵀP_II V)⁻¹ Gᵀ, G = P_{·,I} V (rank: 3 for depth and attitude, +5
//             per registration, weighted by P_L).
// The terminating covariance is P's x_last block: no factorization per candidate. A child
// candidate extends its parent's state by its last edge (the planner keeps the states in its
// candidate tree). Equal to ReferencePathEvaluator to roundoff (the tests check 1e-9). A state
// holds (6(|T| + 2))² doubles and the prior's Cholesky factor, whatever the map's size. The
// update's n × q and n × n products run in raw kernels built for AVX2+FMA and for the baseline,
// chosen at run time (KernelName()).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "oasis/core/covariance_recovery.h"
#include "oasis/planning/edge_information.h"
#include "oasis/planning/keyframe_covariance_cache.h"
#include "oasis/planning/path_evaluator.h"

namespace oasis {

// A candidate path reduced onto (x_last, c, T): 6 rows per pose in that order; x_last is absent
// at the root (the path ends at c).
struct ReducedPathState {
  std::vector<int> keyframes;   // snapshot block indices: c, then T in order of appearance
  bool has_virtual = false;     // whether x_last exists
  Eigen::MatrixXd covariance;   // P, the joint posterior covariance
  // Lower Cholesky factor of the keyframes' prior joint covariance: it only grows as keyframes
  // enter, so a child that adds none shares its parent's.
  std::shared_ptr<const Eigen::MatrixXd> prior_factor;
};

class ReducedPathEvaluator final : public PathEvaluator {
 public:
  // `covariance` factorizes the snapshot and must outlive the evaluator. FailedPrecondition when
  // the current keyframe is fixed (use the reference evaluator then). Not thread-safe: the
  // keyframe covariance cache grows as paths reach new keyframes.
  static StatusOr<ReducedPathEvaluator> Create(const CovarianceRecovery* covariance,
                                               NodeId current_node, UtilityCriterion criterion);

  // The state of the empty path (the current keyframe).
  std::shared_ptr<const ReducedPathState> Root() const { return root_; }
  // Recovers the prior covariance of the keyframes `edge` registers with now, once per event
  // (Extend does it when needed; the planner calls it when it makes the edge).
  Status Prepare(const EdgeInformation& edge) const;
  // The state after traversing `edge` from `state`.
  StatusOr<std::shared_ptr<const ReducedPathState>> Extend(const ReducedPathState& state,
                                                           const EdgeInformation& edge) const;
  // Σ_term and U of a state.
  StatusOr<PathUncertainty> Uncertainty(const ReducedPathState& state) const;

  // PathEvaluator: extends from the root along `path` (no caching).
  StatusOr<PathUncertainty> Evaluate(const std::vector<const EdgeInformation*>& path) const override;
  // One extension per edge, the prefixes read off on the way.
  StatusOr<std::vector<PathUncertainty>> EvaluatePrefixes(
      const std::vector<const EdgeInformation*>& path, size_t first) const override;

  // Keyframes whose prior covariance the event has recovered so far.
  int num_cached_keyframes() const { return cache_->num_covered(); }

  // The build of the inner loop's kernels this processor runs: "avx2+fma" or "baseline".
  static const char* KernelName();

 private:
  ReducedPathEvaluator(const CovarianceRecovery* covariance, KeyframeCovarianceCache cache,
                       UtilityCriterion criterion);
  void Predict(const EdgeStep& step, bool from_current, Eigen::Ref<Eigen::MatrixXd> P) const;
  Status Augment(int keyframe, Eigen::Index n, ReducedPathState* state,
                 Eigen::MatrixXd* prior_factor) const;
  Status Update(const EdgeStep& step, const ReducedPathState& state,
                Eigen::Ref<Eigen::MatrixXd> P) const;

  const CovarianceRecovery* covariance_;
  std::unique_ptr<KeyframeCovarianceCache> cache_;  // grows during const evaluation
  UtilityCriterion criterion_;
  std::shared_ptr<const ReducedPathState> root_;
};

}  // namespace oasis
