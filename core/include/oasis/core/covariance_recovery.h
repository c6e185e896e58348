// CovarianceRecovery: marginal covariances of a snapshot's poses by sparse Cholesky (CHOLMOD).
//
// Let Λ_r be the snapshot's Λ without the rows and columns of its fixed nodes (their poses are
// constant, so their covariance is exactly zero). Create factorizes, with a fill-reducing
// ordering P from AMD on the graph of Λ_r's 6 × 6 node blocks (each node's columns stay together)
// and CHOLMOD's choice of simplicial or supernodal method,
//
//   P Λ_r Pᵀ = L Lᵀ,   so   Σ = Λ_r⁻¹ = Pᵀ L⁻ᵀ L⁻¹ P.
//
// With E_i the 6 columns of the identity belonging to node i:
//   block column   Σ_{*i} = Λ_r⁻¹ E_i                    (one solve with 6 right-hand sides)
//   joint marginal Σ_{ab} = Y_aᵀ Y_b,  Y_a = L⁻¹ P E_a    (forward substitution only)
// A block column costs O(6 · nnz(L)). The forward substitution of a unit column is sparse: it is
// non-zero only on the elimination-tree path from that column to the root, so Y_a is computed on
// that path alone (CHOLMOD's sparse solve, cholmod_solve2 with Bset) and a joint marginal of k
// nodes costs their k paths plus the k² products over the rows the paths share, never the whole
// factor.
// Covariances are in the snapshot's tangent convention (docs/conventions.md): (x, y, z, θx, θy,
// θz), world frame, and a fixed node's rows and columns are zero.
//
// Not thread-safe: queries share CHOLMOD's workspace; use one CovarianceRecovery per thread.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "oasis/core/information_snapshot.h"
#include "oasis/base/node_id.h"
#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis {

class CovarianceRecovery {
 public:
  // Factorizes the snapshot's information. InvalidArgument for a null snapshot;
  // FailedPrecondition "information is singular: no prior and no fixed node (gauge)" when the
  // snapshot has no gauge; NumericalFailure "information is not positive definite at column k
  // (node <id>)" when a pivot is not positive (e.g. a node without constraints), with k the
  // column of Λ in the snapshot's block order. If every node is fixed, every covariance is zero.
  static StatusOr<CovarianceRecovery> Create(std::shared_ptr<const InformationSnapshot> snapshot);

  ~CovarianceRecovery();
  CovarianceRecovery(CovarianceRecovery&&) noexcept;
  CovarianceRecovery& operator=(CovarianceRecovery&&) noexcept;
  CovarianceRecovery(const CovarianceRecovery&) = delete;
  CovarianceRecovery& operator=(const CovarianceRecovery&) = delete;

  const std::shared_ptr<const InformationSnapshot>& snapshot() const { return snapshot_; }

  // Σ_ii, the 6 × 6 marginal covariance of a node. NotFound names an unknown node.
  StatusOr<Matrix6d> Marginal(NodeId id) const;
  // Σ_{*i}: the 6n × 6 block column of Σ for a node (rows in block order, zero rows for fixed
  // nodes), from Λ_r Σ_{*i} = E_i. NotFound names an unknown node.
  StatusOr<Eigen::MatrixXd> BlockColumn(NodeId id) const;
  // Σ_{rows, columns}: the 6r × 6c blocks of Σ between two lists of nodes, from one solve with 6c
  // right-hand sides (the block columns of `columns`, read at `rows`), so it holds 6n × 6c doubles
  // while it runs. NotFound names an unknown node.
  StatusOr<Eigen::MatrixXd> CrossCovariance(const std::vector<NodeId>& rows,
                                            const std::vector<NodeId>& columns) const;
  // The 6k × 6k joint covariance of `ids` in the given order (repeats allowed; an empty list gives
  // a 0 × 0 matrix), from their sparse forward substitutions. NotFound names an unknown node.
  StatusOr<Eigen::MatrixXd> JointMarginal(const std::vector<NodeId>& ids) const;

  // Y_a = L⁻¹ P E_a of one node on the rows of L where it can be non-zero (the union of the
  // elimination-tree paths of its 6 columns; empty for a fixed node). Σ_ab = Y_aᵀ Y_b
  // (Covariance below), so a caller can keep the columns of the nodes it needs and pair any two.
  struct ForwardColumns {
    std::vector<std::int64_t> rows;                    // ascending rows of L
    Eigen::Matrix<double, Eigen::Dynamic, 6> values;   // Y_a at those rows
  };
  // NotFound names an unknown node.
  StatusOr<ForwardColumns> ForwardSubstitution(NodeId id) const;
  // Y_aᵀ Y_b over the rows the two share.
  static Matrix6d Covariance(const ForwardColumns& a, const ForwardColumns& b);

  // CHOLMOD's cheap estimate of 1/cond(Λ_r), (min_j L_jj / max_j L_jj)²: values near machine
  // epsilon mean nearly singular (e.g. a graph component the gauge does not reach). 1 if every
  // node is fixed.
  double ReciprocalConditionEstimate() const;

  // The number of non-zeros of L (diagonal included) that the symbolic analysis counted: the
  // fill of the ordering, which sets the factor's memory and the cost of every solve. 0 if every
  // node is fixed.
  std::int64_t FactorNonZeros() const;

 private:
  struct Factorization;  // CHOLMOD's common workspace and factor (kept out of this header)

  CovarianceRecovery(std::shared_ptr<const InformationSnapshot> snapshot,
                     std::vector<int> reduced_block);

  // The joint covariance Yᵀ Y, Y = L⁻¹ P [E_i …], of the nodes with these block indices.
  StatusOr<Eigen::MatrixXd> JointCovariance(const std::vector<int>& indices) const;
  StatusOr<ForwardColumns> ForwardSubstitutionOfBlock(int index) const;

  std::shared_ptr<const InformationSnapshot> snapshot_;
  // Node block index → its block index in Λ_r, or −1 for a fixed node.
  std::vector<int> reduced_block_;
  std::unique_ptr<Factorization> factorization_;  // null when every node is fixed
};

}  // namespace oasis
