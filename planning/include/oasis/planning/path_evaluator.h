// Evaluating a candidate path: the covariance of its terminating pose and the utility U(P)
// (METHOD §5). A path leaves the current keyframe and traverses roadmap edges; its information is
//     Λ_path = Λ_slam + Σ_edges Λ_edge
// over the keyframes and the path's virtual poses, and the terminating pose's covariance Σ_nn is
// the last 6×6 block of Λ_path⁻¹.
//
// ReferencePathEvaluator is the paper's method: it assembles Λ_path and factorizes it by sparse
// Cholesky (CHOLMOD, through CovarianceRecovery) for every path. It is exact and its cost grows
// with the map; it is the oracle faster evaluators are checked against.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/SparseCore>

#include "oasis/core/information_snapshot.h"
#include "oasis/base/node_id.h"
#include "oasis/base/status.h"
#include "oasis/planning/edge_information.h"

namespace oasis {

enum class UtilityCriterion {
  kDeterminant,  // D-optimality: U = det(Σ)^(1/6)   (default)
  kTrace,        // A-optimality: U = trace(Σ)/6
};
// "det" / "trace" (config keys, flags), and back: InvalidArgument naming the text.
const char* ToString(UtilityCriterion criterion);
StatusOr<UtilityCriterion> ParseUtilityCriterion(std::string_view text);

// U of a 6×6 covariance; NaN when Σ is not positive definite.
double Utility(const Matrix6d& covariance, UtilityCriterion criterion);

struct PathUncertainty {
  Matrix6d covariance;        // of the terminating pose, docs/conventions.md order
  double uncertainty = 0.0;   // U
};

class PathEvaluator {
 public:
  virtual ~PathEvaluator() = default;
  // `path` lists the traversed edges in order (empty: the current keyframe itself).
  virtual StatusOr<PathUncertainty> Evaluate(const std::vector<const EdgeInformation*>& path) const = 0;
  // The terminating covariance and U of every prefix of `path` at least `first` edges long, in
  // order of length (path.size() − first + 1 of them): what the robot carries at each edge's
  // end. InvalidArgument when first > path.size(). This default evaluates each prefix apart; an
  // evaluator that extends a state edge by edge overrides it.
  virtual StatusOr<std::vector<PathUncertainty>> EvaluatePrefixes(
      const std::vector<const EdgeInformation*>& path, size_t first) const;

 protected:
  // OK when `first` ≤ `path_size`, else the InvalidArgument EvaluatePrefixes returns.
  static Status CheckPrefixLength(size_t path_size, size_t first);
};

class ReferencePathEvaluator final : public PathEvaluator {
 public:
  // FailedPrecondition when the snapshot has no gauge; NotFound for an unknown current node.
  static StatusOr<ReferencePathEvaluator> Create(std::shared_ptr<const InformationSnapshot> snapshot,
                                                 NodeId current_node, UtilityCriterion criterion);

  StatusOr<PathUncertainty> Evaluate(const std::vector<const EdgeInformation*>& path) const override;

  // Λ_path of `path` in block order: the snapshot's keyframes, then the path's virtual poses.
  Eigen::SparseMatrix<double> PathInformation(const std::vector<const EdgeInformation*>& path) const;

 private:
  ReferencePathEvaluator(std::shared_ptr<const InformationSnapshot> snapshot, int current_index,
                         UtilityCriterion criterion);

  std::shared_ptr<const InformationSnapshot> snapshot_;
  int current_index_;
  UtilityCriterion criterion_;
  std::vector<Eigen::Triplet<double>> slam_triplets_;  // Λ_slam, cached
};

}  // namespace oasis
