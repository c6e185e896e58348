// PoseGraph: the SLAM backend's factor graph over 6-DOF keyframe poses, optimized by Ceres.
//
// Nodes are added with an initial estimate and metadata; factors (any PoseFactor: relative pose,
// 5-DOF camera registration, depth, attitude, prior) connect one or two nodes, each with an
// optional robust loss. The graph grows incrementally and Optimize() warm-starts from the current
// estimate. The gauge (the free global pose) is fixed by a PosePriorFactor or a fixed node.
//
// Cost = ½ Σ_f ρ_f(‖r_f‖²) with whitened residuals r_f (docs/conventions.md). Ceres stays behind
// the implementation: this header is Ceres-free.
#pragma once

#include <memory>
#include <vector>

#include "oasis/core/information_snapshot.h"
#include "oasis/base/node_id.h"
#include "oasis/base/pose3.h"
#include "oasis/core/solve_options.h"
#include "oasis/base/status.h"
#include "oasis/factors/pose_factor.h"
#include "oasis/factors/robust_loss.h"

namespace oasis {

class PoseGraph {
 public:
  struct FactorRecord {
    std::shared_ptr<const PoseFactor> factor;
    std::vector<NodeId> nodes;  // one per pose of the factor
    RobustLoss loss;
  };

  PoseGraph();
  ~PoseGraph();
  PoseGraph(PoseGraph&&) noexcept;
  PoseGraph& operator=(PoseGraph&&) noexcept;
  PoseGraph(const PoseGraph&) = delete;
  PoseGraph& operator=(const PoseGraph&) = delete;

  // AlreadyExists for a duplicate id; InvalidArgument for a non-finite pose or a quaternion whose
  // norm is not 1 within 1e-6.
  Status AddNode(NodeId id, const Pose3& initial_estimate, const NodeMetadata& metadata = {});

  // Adds `factor` on `nodes` (as many as factor->num_poses()). NotFound names a missing node;
  // InvalidArgument for a wrong node count, a repeated node or an invalid loss. Returns the
  // factor's index.
  StatusOr<int> AddFactor(std::shared_ptr<const PoseFactor> factor, const std::vector<NodeId>& nodes,
                          const RobustLoss& loss = RobustLoss::None());
  // Conveniences for the two factors every pose graph has.
  StatusOr<int> AddRelativePose(NodeId a, NodeId b, const Pose3& T_a_b, const Matrix6d& information,
                                const RobustLoss& loss = RobustLoss::None());
  StatusOr<int> AddPrior(NodeId id, const Pose3& pose, const Matrix6d& information);

  // Holds a node's pose constant in optimization (the gauge, when there is no prior).
  Status SetFixed(NodeId id, bool fixed = true);
  Status SetEstimate(NodeId id, const Pose3& pose);
  Status SetMetadata(NodeId id, const NodeMetadata& metadata);

  bool HasNode(NodeId id) const;
  StatusOr<Pose3> Estimate(NodeId id) const;
  StatusOr<NodeMetadata> Metadata(NodeId id) const;
  bool IsFixed(NodeId id) const;
  // Node ids in insertion order (the snapshot's block order).
  const std::vector<NodeId>& node_ids() const;
  const std::vector<FactorRecord>& factors() const;
  int num_nodes() const;
  int num_factors() const;
  // True when a pose prior or a fixed node anchors the gauge.
  bool has_gauge() const;
  // Incremented by every change (node, factor, estimate, optimization).
  std::uint64_t revision() const;

  // ½ Σ ρ(‖r‖²) at the current estimate. Fails if a factor cannot be evaluated (names it).
  StatusOr<double> Cost() const;

  // Optimizes from the current estimate. FailedPrecondition for an empty graph or no gauge;
  // InvalidArgument for invalid options. A solver failure is reported in the summary
  // (usable = false) and the estimate is left at Ceres' last accepted iterate.
  StatusOr<SolveSummary> Optimize(const SolveOptions& options = {});

  // Λ = Σ_f ρ'(s_f) J_fᵀ J_f at the current estimate, with means, metadata and gauge, as an
  // immutable snapshot for plugins. Fails for an empty graph or a factor that cannot be evaluated.
  StatusOr<std::shared_ptr<const InformationSnapshot>> TakeSnapshot() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace oasis
