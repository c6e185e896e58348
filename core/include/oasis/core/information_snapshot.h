// InformationSnapshot: the SLAM backend's linearized state, the one thing plugins and the planner
// see of it. Immutable, Eigen only (no Ceres or CHOLMOD types), shared as
// std::shared_ptr<const InformationSnapshot>, made by SnapshotBuilder (snapshot_builder.h).
//
// It holds n nodes in block order i = 0 … n−1, each with its id, mean pose T_w_v and metadata,
// and the information matrix at the means
//
//   Λ = Σ_f ρ'(s_f) J_fᵀ J_f   (6n × 6n, symmetric positive semi-definite)
//
// in the tangent convention of docs/conventions.md: node i owns rows and columns
// [6i, 6i + 6) in the order (x, y, z, θx, θy, θz), world frame, metres and radians. Λ is stored
// column-major with both triangles. A fixed node's pose is held constant (it anchors the gauge):
// covariance recovery treats its rows and columns as absent and its covariance as zero.
#pragma once

#include <cassert>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "oasis/base/node_id.h"
#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis {

// What the planner needs of a keyframe besides its pose (its position is the pose's translation).
struct NodeMetadata {
  // Capture time, seconds (any epoch); NaN when unknown.
  double time = std::numeric_limits<double>::quiet_NaN();
  // Local saliency S_L of the keyframe image, in [0, 1]; NaN when unknown.
  double local_saliency = std::numeric_limits<double>::quiet_NaN();
};

class InformationSnapshot {
 public:
  // The producer's revision (e.g. PoseGraph::revision()) when the snapshot was taken.
  std::uint64_t revision() const { return revision_; }
  int num_nodes() const { return static_cast<int>(node_ids_.size()); }
  // 6 · num_nodes(): the size of Λ.
  int dimension() const { return kPoseTangentSize * num_nodes(); }
  // Node ids in block order.
  const std::vector<NodeId>& node_ids() const { return node_ids_; }
  // The block index of `id`; NotFound names the id.
  StatusOr<int> IndexOf(NodeId id) const;

  // Per-node accessors take a block index i in [0, num_nodes()) (checked by assert only).
  NodeId node_id(int i) const { return node_ids_[CheckedIndex(i)]; }
  const Pose3& mean(int i) const { return means_[CheckedIndex(i)]; }
  const Eigen::Vector3d& position(int i) const { return means_[CheckedIndex(i)].translation; }
  const NodeMetadata& metadata(int i) const { return metadata_[CheckedIndex(i)]; }
  // First row/column of node i in Λ: 6 i.
  int tangent_offset(int i) const { return kPoseTangentSize * CheckedIndex(i); }
  bool is_fixed(int i) const { return is_fixed_[CheckedIndex(i)]; }

  // Λ, 6n × 6n, symmetric with both triangles stored, compressed column-major.
  const Eigen::SparseMatrix<double>& information() const { return information_; }
  // The 6 × 6 block Λ_ij (zero if not stored). Costs O(entries in node j's six columns).
  Matrix6d InformationBlock(int i, int j) const;

  // Block indices of the fixed nodes, ascending.
  const std::vector<int>& fixed_node_indices() const { return fixed_node_indices_; }
  // True when a prior or a fixed node anchors the gauge, i.e. Λ (without the fixed nodes) can be
  // positive definite. Without a gauge Λ is singular and there is no covariance.
  bool has_gauge() const { return has_gauge_; }

 private:
  friend class SnapshotBuilder;
  InformationSnapshot() = default;

  int CheckedIndex(int i) const {
    assert(i >= 0 && i < num_nodes());
    return i;
  }

  std::uint64_t revision_ = 0;
  std::vector<NodeId> node_ids_;
  std::unordered_map<NodeId, int> index_of_;
  std::vector<Pose3> means_;
  std::vector<NodeMetadata> metadata_;
  std::vector<bool> is_fixed_;
  std::vector<int> fixed_node_indices_;
  bool has_gauge_ = false;
  Eigen::SparseMatrix<double> information_;
};

}  // namespace oasis
