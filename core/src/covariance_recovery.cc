#include "oasis/core/covariance_recovery.h"

#include <cholmod.h>

#include <sstream>
#include <string>
#include <utility>

#include "oasis/core/cholmod_handles.h"

namespace oasis {

// CHOLMOD's workspace and the factor of Λ_r, freed in that order. Heap-allocated (through
// unique_ptr) so that CovarianceRecovery can move without moving cholmod_common.
struct CovarianceRecovery::Factorization {
  Factorization() {
    cholmod_l_start(&common);
    common.print = 0;     // problems are reported as Status, never printed
    common.final_ll = 1;  // LL' in the simplicial method too (CHOLMOD's default there is LDL'),
                          // so that every pivot ≤ 0, not only an exact zero, is NOT_POSDEF
  }
  ~Factorization() {
    if (factor != nullptr) cholmod_l_free_factor(&factor, &common);
    cholmod_l_finish(&common);
  }
  Factorization(const Factorization&) = delete;
  Factorization& operator=(const Factorization&) = delete;

  cholmod_common common;
  cholmod_factor* factor = nullptr;
};

namespace {

using Index = SuiteSparse_long;


using ConstDenseMap = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

ConstDenseMap AsEigen(const cholmod_dense& matrix) {
  return ConstDenseMap(static_cast<const double*>(matrix.x), matrix.nrow, matrix.ncol,
                       Eigen::OuterStride<>(matrix.d));
}


}  // namespace

CovarianceRecovery::CovarianceRecovery(std::shared_ptr<const InformationSnapshot> snapshot,
                                       std::vector<int> reduced_block)
    : snapshot_(std::move(snapshot)), reduced_block_(std::move(reduced_block)) {}

CovarianceRecovery::~CovarianceRecovery() = default;
CovarianceRecovery::CovarianceRecovery(CovarianceRecovery&&) noexcept = default;
CovarianceRecovery& CovarianceRecovery::operator=(CovarianceRecovery&&) noexcept = default;

StatusOr<CovarianceRecovery> CovarianceRecovery::Create(
    std::shared_ptr<const InformationSnapshot> snapshot) {
  if (snapshot == nullptr) return InvalidArgumentError("snapshot is null");
  if (!snapshot->has_gauge()) {
    return FailedPreconditionError("information is singular: no prior and no fixed node (gauge)");
  }
  const int num_nodes = snapshot->num_nodes();
  std::vector<int> reduced_block(num_nodes, -1);
  std::vector<int> free_nodes;  // reduced block → node block index
  for (int i = 0; i < num_nodes; ++i) {
    if (snapshot->is_fixed(i)) continue;
    reduced_block[i] = static_cast<int>(free_nodes.size());
    free_nodes.push_back(i);
  }
  CovarianceRecovery recovery(snapshot, std::move(reduced_block));
  if (free_nodes.empty()) return recovery;

  // Λ_r's upper triangle (CHOLMOD stype 1). Dropping fixed blocks keeps the order of the others,
  // so the upper triangle of Λ maps onto that of Λ_r and rows stay sorted.
  const Eigen::SparseMatrix<double>& lambda = snapshot->information();
  const auto reduced_row = [&](Index row) -> Index {
    const int block = recovery.reduced_block_[row / kPoseTangentSize];
    return block < 0 ? -1 : Index{kPoseTangentSize} * block + row % kPoseTangentSize;
  };
  const auto for_each_upper_entry = [&](int node, int component, const auto& visit) {
    const int col = snapshot->tangent_offset(node) + component;
    for (Eigen::SparseMatrix<double>::InnerIterator it(lambda, col); it && it.row() <= col; ++it) {
      const Index row = reduced_row(it.row());
      if (row >= 0) visit(row, it.value());
    }
  };
  size_t num_entries = 0;
  for (int node : free_nodes) {
    for (int c = 0; c < kPoseTangentSize; ++c) {
      for_each_upper_entry(node, c, [&](Index, double) { ++num_entries; });
    }
  }

  auto factorization = std::make_unique<Factorization>();
  cholmod_common* common = &factorization->common;
  const size_t dimension = kPoseTangentSize * free_nodes.size();
  CholmodSparsePtr A(cholmod_l_allocate_sparse(dimension, dimension, num_entries, /*sorted=*/1,
                                        /*packed=*/1, /*stype=*/1, CHOLMOD_REAL, common),
              CholmodSparseDeleter{common});
  if (A == nullptr) return CholmodFailure("allocation", *common);
  Index* column_start = static_cast<Index*>(A->p);
  Index* rows = static_cast<Index*>(A->i);
  double* values = static_cast<double*>(A->x);
  Index k = 0;
  for (size_t block = 0; block < free_nodes.size(); ++block) {
    for (int c = 0; c < kPoseTangentSize; ++c) {
      column_start[kPoseTangentSize * block + c] = k;
      for_each_upper_entry(free_nodes[block], c, [&](Index row, double value) {
        rows[k] = row;
        values[k] = value;
        ++k;
      });
    }
  }
  column_start[dimension] = k;

  factorization->factor = cholmod_l_analyze(A.get(), common);
  if (factorization->factor == nullptr) return CholmodFailure("analysis", *common);
  cholmod_l_factorize(A.get(), factorization->factor, common);
  if (common->status == CHOLMOD_NOT_POSDEF) {
    // L->minor is the failing pivot in the permuted order; Perm maps it back to Λ_r.
    const cholmod_factor& factor = *factorization->factor;
    const Index pivot = static_cast<Index>(factor.minor);
    const Index* permutation = static_cast<const Index*>(factor.Perm);
    const Index row = permutation != nullptr ? permutation[pivot] : pivot;
    const int node = free_nodes[row / kPoseTangentSize];
    std::ostringstream message;
    message << "information is not positive definite at column "
            << snapshot->tangent_offset(node) + row % kPoseTangentSize << " (node "
            << snapshot->node_id(node) << ")";
    return NumericalFailureError(message.str());
  }
  if (common->status < CHOLMOD_OK) return CholmodFailure("factorization", *common);
  recovery.factorization_ = std::move(factorization);
  return recovery;
}

namespace {

// The dense n_r × 6k matrix [E_{i_1} … E_{i_k}] of identity columns for the given reduced blocks
// (a negative block, a fixed node, gives zero columns).
CholmodDensePtr IdentityColumns(Index dimension, const std::vector<int>& blocks, cholmod_common* common) {
  CholmodDensePtr columns(
      cholmod_l_zeros(dimension, kPoseTangentSize * blocks.size(), CHOLMOD_REAL, common),
      CholmodDenseDeleter{common});
  if (columns == nullptr) return columns;
  double* x = static_cast<double*>(columns->x);
  const Index stride = static_cast<Index>(columns->d);
  for (size_t j = 0; j < blocks.size(); ++j) {
    if (blocks[j] < 0) continue;
    for (int c = 0; c < kPoseTangentSize; ++c) {
      const Index col = kPoseTangentSize * j + c;
      x[col * stride + Index{kPoseTangentSize} * blocks[j] + c] = 1.0;
    }
  }
  return columns;
}

}  // namespace

StatusOr<Eigen::MatrixXd> CovarianceRecovery::JointCovariance(
    const std::vector<int>& indices) const {
  const Eigen::Index size = kPoseTangentSize * static_cast<Eigen::Index>(indices.size());
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(size, size);
  if (factorization_ == nullptr || indices.empty()) return covariance;
  std::vector<int> blocks;
  blocks.reserve(indices.size());
  for (int i : indices) blocks.push_back(reduced_block_[i]);

  cholmod_common* common = &factorization_->common;
  cholmod_factor* factor = factorization_->factor;
  const CholmodDensePtr E = IdentityColumns(factor->n, blocks, common);
  if (E == nullptr) return CholmodFailure("allocation", *common);
  const CholmodDensePtr PE(cholmod_l_solve(CHOLMOD_P, factor, E.get(), common), CholmodDenseDeleter{common});
  if (PE == nullptr) return CholmodFailure("permutation", *common);
  const CholmodDensePtr Y(cholmod_l_solve(CHOLMOD_L, factor, PE.get(), common), CholmodDenseDeleter{common});
  if (Y == nullptr) return CholmodFailure("forward substitution", *common);
  // Σ = Yᵀ Y, lower triangle by a symmetric rank update, mirrored so Σ is exactly symmetric.
  covariance.selfadjointView<Eigen::Lower>().rankUpdate(AsEigen(*Y).transpose());
  covariance.triangularView<Eigen::StrictlyUpper>() = covariance.transpose();
  return covariance;
}

StatusOr<Matrix6d> CovarianceRecovery::Marginal(NodeId id) const {
  OASIS_ASSIGN_OR_RETURN(const int index, snapshot_->IndexOf(id));
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd covariance, JointCovariance({index}));
  return Matrix6d(covariance);
}

StatusOr<Eigen::MatrixXd> CovarianceRecovery::JointMarginal(const std::vector<NodeId>& ids) const {
  std::vector<int> indices;
  indices.reserve(ids.size());
  for (NodeId id : ids) {
    OASIS_ASSIGN_OR_RETURN(const int index, snapshot_->IndexOf(id));
    indices.push_back(index);
  }
  return JointCovariance(indices);
}

StatusOr<Eigen::MatrixXd> CovarianceRecovery::BlockColumn(NodeId id) const {
  std::vector<NodeId> every_node(snapshot_->num_nodes());
  for (int i = 0; i < snapshot_->num_nodes(); ++i) every_node[i] = snapshot_->node_id(i);
  return CrossCovariance(every_node, {id});
}

StatusOr<Eigen::MatrixXd> CovarianceRecovery::CrossCovariance(
    const std::vector<NodeId>& rows, const std::vector<NodeId>& columns) const {
  auto reduced_blocks = [this](const std::vector<NodeId>& ids) -> StatusOr<std::vector<int>> {
    std::vector<int> blocks;
    blocks.reserve(ids.size());
    for (NodeId id : ids) {
      OASIS_ASSIGN_OR_RETURN(const int index, snapshot_->IndexOf(id));
      blocks.push_back(reduced_block_[index]);
    }
    return blocks;
  };
  OASIS_ASSIGN_OR_RETURN(const std::vector<int> row_blocks, reduced_blocks(rows));
  OASIS_ASSIGN_OR_RETURN(const std::vector<int> column_blocks, reduced_blocks(columns));
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(
      kPoseTangentSize * static_cast<Eigen::Index>(rows.size()),
      kPoseTangentSize * static_cast<Eigen::Index>(columns.size()));
  if (factorization_ == nullptr || rows.empty() || columns.empty()) return covariance;

  cholmod_common* common = &factorization_->common;
  cholmod_factor* factor = factorization_->factor;
  const CholmodDensePtr E = IdentityColumns(factor->n, column_blocks, common);
  if (E == nullptr) return CholmodFailure("allocation", *common);
  const CholmodDensePtr X(cholmod_l_solve(CHOLMOD_A, factor, E.get(), common), CholmodDenseDeleter{common});
  if (X == nullptr) return CholmodFailure("solve", *common);
  const ConstDenseMap solution = AsEigen(*X);
  // A fixed node's rows stay zero, and so do its columns (its identity columns were zero).
  for (size_t r = 0; r < rows.size(); ++r) {
    if (row_blocks[r] < 0) continue;
    covariance.middleRows<kPoseTangentSize>(kPoseTangentSize * r) =
        solution.middleRows<kPoseTangentSize>(kPoseTangentSize * row_blocks[r]);
  }
  return covariance;
}

double CovarianceRecovery::ReciprocalConditionEstimate() const {
  if (factorization_ == nullptr) return 1.0;
  return cholmod_l_rcond(factorization_->factor, &factorization_->common);
}

}  // namespace oasis
