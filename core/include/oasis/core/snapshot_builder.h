// SnapshotBuilder: makes an InformationSnapshot from any SLAM system's means and information.
//
// Add the nodes (their order is the snapshot's block order), then give Λ either block by block
// (AddInformationBlock, e.g. J_kᵀ J_l of each factor) or whole (SetInformation, e.g. Λ = RᵀR
// from a square-root factor), or both: Λ is the sum of the whole matrix and all blocks. Blocks
// are kept as triplets and assembled once in Build, O(entries). Tangent convention and layout:
// information_snapshot.h and docs/conventions.md.
//
//   SnapshotBuilder builder;
//   builder.set_revision(graph_revision);
//   OASIS_RETURN_IF_ERROR(builder.AddNode(7, pose_7, metadata_7));
//   ...
//   OASIS_RETURN_IF_ERROR(builder.AddInformationBlock(7, 8, J_7.transpose() * J_8));
//   OASIS_ASSIGN_OR_RETURN(auto snapshot, builder.Build());
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "oasis/core/information_snapshot.h"
#include "oasis/base/node_id.h"
#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis {

class SnapshotBuilder {
 public:
  SnapshotBuilder() = default;

  // Reserves room for `num_nodes` nodes and `num_blocks` AddInformationBlock calls.
  void Reserve(int num_nodes, int num_blocks);

  void set_revision(std::uint64_t revision) { revision_ = revision; }
  // Whether a prior anchors the gauge. A fixed node (MarkFixed) anchors it too. Default false.
  void set_has_gauge(bool has_gauge) { has_gauge_ = has_gauge; }

  // Appends a node at the next block index. AlreadyExists for a repeated id; InvalidArgument
  // (naming the node) for a non-finite pose, a quaternion whose norm is not 1 within 1e-6, a time
  // that is ±inf, or a saliency outside [0, 1] (NaN means unknown and is accepted). The
  // quaternion is stored normalized.
  Status AddNode(NodeId id, const Pose3& mean, const NodeMetadata& metadata = {});

  // Adds `block` to Λ_ij and, for i ≠ j, blockᵀ to Λ_ji (so give each factor's pair once).
  // Calls accumulate. NotFound names an unknown node; InvalidArgument for a non-finite block or,
  // for i = j, a block that is not symmetric (within 1e-9 relative; it is stored symmetrized).
  Status AddInformationBlock(NodeId i, NodeId j, const Matrix6d& block);

  // Sets the whole information (replacing an earlier SetInformation; blocks still add to it),
  // in block order of the nodes added so far, so add all nodes first. InvalidArgument for a size
  // other than 6n × 6n, a non-finite entry, or an asymmetric matrix (an entry pair differing by
  // more than 1e-9 of max(|a_ij|, |a_ji|, sqrt(|a_ii a_jj|)), named by row, column and nodes);
  // it is stored symmetrized, ½(Λ + Λᵀ).
  Status SetInformation(const Eigen::SparseMatrix<double>& information);

  // Marks a node's pose as held constant (the gauge). Idempotent. NotFound names an unknown node.
  Status MarkFixed(NodeId id);

  int num_nodes() const { return static_cast<int>(node_ids_.size()); }

  // Assembles the snapshot; the builder is left unchanged (Build may be called again).
  // FailedPrecondition without nodes; InvalidArgument when SetInformation's size no longer
  // matches (nodes added after it) or an entry overflowed to infinity.
  StatusOr<std::shared_ptr<const InformationSnapshot>> Build() const;

 private:
  StatusOr<int> FindNode(NodeId id) const;

  std::uint64_t revision_ = 0;
  bool has_gauge_ = false;
  std::vector<NodeId> node_ids_;
  std::unordered_map<NodeId, int> index_of_;
  std::vector<Pose3> means_;
  std::vector<NodeMetadata> metadata_;
  std::vector<bool> is_fixed_;
  std::vector<Eigen::Triplet<double>> triplets_;
  std::optional<Eigen::SparseMatrix<double>> whole_information_;
};

}  // namespace oasis
