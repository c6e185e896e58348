#include "oasis/core/covariance_recovery.h"

#include <cholmod.h>

#include <algorithm>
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
  std::vector<SuiteSparse_long> row_of_l;  // row of Λ_r → its row in L (the inverse of P)
  std::int64_t factor_nonzeros = 0;         // nnz(L) as the analysis counted it
};

namespace {

using Index = SuiteSparse_long;


using ConstDenseMap = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

ConstDenseMap AsEigen(const cholmod_dense& matrix) {
  return ConstDenseMap(static_cast<const double*>(matrix.x), matrix.nrow, matrix.ncol,
                       Eigen::OuterStride<>(matrix.d));
}


// A fill-reducing ordering of Λ_r (its upper triangle) by AMD on the graph of its 6 × 6 blocks,
// each node's columns kept together: the graph has a 36th of the scalar matrix's entries, and the
// fill matches scalar AMD's (docs/planning_event_cost.md has the measurements).
StatusOr<std::vector<Index>> BlockOrdering(const cholmod_sparse& upper, cholmod_common* common) {
  const Index num_blocks = static_cast<Index>(upper.ncol) / kPoseTangentSize;
  const Index* column_start = static_cast<const Index*>(upper.p);
  const Index* rows = static_cast<const Index*>(upper.i);
  // Off-diagonal blocks (b, c), b < c, listed once per block column c.
  std::vector<Index> block_start(num_blocks + 1, 0);
  std::vector<Index> block_rows;
  std::vector<Index> last_column_of(num_blocks, -1);
  for (Index c = 0; c < num_blocks; ++c) {
    for (Index j = kPoseTangentSize * c; j < kPoseTangentSize * (c + 1); ++j) {
      for (Index k = column_start[j]; k < column_start[j + 1]; ++k) {
        const Index b = rows[k] / kPoseTangentSize;
        if (b == c || last_column_of[b] == c) continue;
        last_column_of[b] = c;
        block_rows.push_back(b);
      }
    }
    block_start[c + 1] = static_cast<Index>(block_rows.size());
  }
  CholmodSparsePtr pattern(
      cholmod_l_allocate_sparse(num_blocks, num_blocks, std::max<size_t>(block_rows.size(), 1),
                                /*sorted=*/0, /*packed=*/1, /*stype=*/1, CHOLMOD_PATTERN, common),
      CholmodSparseDeleter{common});
  if (pattern == nullptr) return CholmodFailure("allocation", *common);
  std::copy(block_start.begin(), block_start.end(), static_cast<Index*>(pattern->p));
  std::copy(block_rows.begin(), block_rows.end(), static_cast<Index*>(pattern->i));
  std::vector<Index> block_order(num_blocks);
  if (!cholmod_l_amd(pattern.get(), /*fset=*/nullptr, /*fsize=*/0, block_order.data(), common)) {
    return CholmodFailure("block ordering", *common);
  }
  std::vector<Index> ordering(upper.ncol);
  for (Index k = 0; k < num_blocks; ++k) {
    for (int c = 0; c < kPoseTangentSize; ++c) {
      ordering[kPoseTangentSize * k + c] = kPoseTangentSize * block_order[k] + c;
    }
  }
  return ordering;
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

  OASIS_ASSIGN_OR_RETURN(const std::vector<Index> ordering, BlockOrdering(*A, common));
  common->nmethods = 1;  // the given ordering only (by default CHOLMOD would also try its own AMD)
  common->method[0].ordering = CHOLMOD_GIVEN;
  factorization->factor = cholmod_l_analyze_p(A.get(), const_cast<Index*>(ordering.data()),
                                              /*fset=*/nullptr, /*fsize=*/0, common);
  if (factorization->factor == nullptr) return CholmodFailure("analysis", *common);
  factorization->factor_nonzeros = static_cast<std::int64_t>(common->lnz);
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
  const cholmod_factor& factor = *factorization->factor;
  const Index* permutation = static_cast<const Index*>(factor.Perm);
  factorization->row_of_l.resize(factor.n);
  for (Index k = 0; k < static_cast<Index>(factor.n); ++k) {
    factorization->row_of_l[permutation != nullptr ? permutation[k] : k] = k;
  }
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

// The outputs and workspace of cholmod_l_solve2, reused over a node's 6 columns and freed at the end.
struct SparseSolveWorkspace {
  explicit SparseSolveWorkspace(cholmod_common* common) : common(common) {}
  ~SparseSolveWorkspace() {
    cholmod_l_free_dense(&X, common);
    cholmod_l_free_sparse(&Xset, common);
    cholmod_l_free_dense(&Y, common);
    cholmod_l_free_dense(&E, common);
  }
  SparseSolveWorkspace(const SparseSolveWorkspace&) = delete;
  SparseSolveWorkspace& operator=(const SparseSolveWorkspace&) = delete;

  cholmod_common* common;
  cholmod_dense* X = nullptr;
  cholmod_sparse* Xset = nullptr;
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;
};

}  // namespace

StatusOr<CovarianceRecovery::ForwardColumns> CovarianceRecovery::ForwardSubstitutionOfBlock(
    int index) const {
  ForwardColumns result;
  const int block = reduced_block_[index];
  if (factorization_ == nullptr || block < 0) return result;  // a fixed node: Y_a = 0
  cholmod_common* common = &factorization_->common;
  cholmod_factor* factor = factorization_->factor;
  const CholmodDensePtr B(cholmod_l_zeros(factor->n, 1, CHOLMOD_REAL, common),
                          CholmodDenseDeleter{common});
  const CholmodSparsePtr Bset(cholmod_l_allocate_sparse(factor->n, 1, 1, /*sorted=*/1, /*packed=*/1,
                                                        /*stype=*/0, CHOLMOD_PATTERN, common),
                              CholmodSparseDeleter{common});
  if (B == nullptr || Bset == nullptr) return CholmodFailure("allocation", *common);
  static_cast<Index*>(Bset->p)[0] = 0;
  static_cast<Index*>(Bset->p)[1] = 1;
  double* b = static_cast<double*>(B->x);

  // Each column on its own path (CHOLMOD's sparse solve takes one right-hand side), then the
  // six merged onto the union of their rows.
  SparseSolveWorkspace workspace(common);
  std::vector<std::pair<Index, int>> entries;  // (row of L, column) of every computed value
  std::vector<double> entry_values;
  for (int c = 0; c < kPoseTangentSize; ++c) {
    const Index row = factorization_->row_of_l[Index{kPoseTangentSize} * block + c];
    static_cast<Index*>(Bset->i)[0] = row;
    b[row] = 1.0;
    const int solved = cholmod_l_solve2(CHOLMOD_L, factor, B.get(), Bset.get(), &workspace.X,
                                        &workspace.Xset, &workspace.Y, &workspace.E, common);
    b[row] = 0.0;
    if (!solved) return CholmodFailure("sparse forward substitution", *common);
    const Index* xset = static_cast<const Index*>(workspace.Xset->i);
    const Index count = static_cast<const Index*>(workspace.Xset->p)[1];
    const double* x = static_cast<const double*>(workspace.X->x);
    for (Index k = 0; k < count; ++k) {
      entries.emplace_back(xset[k], c);
      entry_values.push_back(x[xset[k]]);
    }
  }
  std::vector<size_t> order(entries.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return entries[a] < entries[b]; });
  for (size_t k : order) {
    if (result.rows.empty() || result.rows.back() != entries[k].first) {
      result.rows.push_back(entries[k].first);
    }
  }
  result.values.setZero(static_cast<Eigen::Index>(result.rows.size()), kPoseTangentSize);
  Eigen::Index at = -1;
  Index previous_row = -1;
  for (size_t k : order) {
    if (entries[k].first != previous_row) {
      ++at;
      previous_row = entries[k].first;
    }
    result.values(at, entries[k].second) = entry_values[k];
  }
  return result;
}

StatusOr<CovarianceRecovery::ForwardColumns> CovarianceRecovery::ForwardSubstitution(
    NodeId id) const {
  OASIS_ASSIGN_OR_RETURN(const int index, snapshot_->IndexOf(id));
  return ForwardSubstitutionOfBlock(index);
}

Matrix6d CovarianceRecovery::Covariance(const ForwardColumns& a, const ForwardColumns& b) {
  // Sum of outer products over the shared rows: each term is exactly symmetric when a is b.
  Matrix6d covariance = Matrix6d::Zero();
  size_t i = 0, j = 0;
  while (i < a.rows.size() && j < b.rows.size()) {
    if (a.rows[i] < b.rows[j]) {
      ++i;
    } else if (b.rows[j] < a.rows[i]) {
      ++j;
    } else {
      covariance.noalias() += a.values.row(static_cast<Eigen::Index>(i)).transpose() *
                              b.values.row(static_cast<Eigen::Index>(j));
      ++i;
      ++j;
    }
  }
  return covariance;
}

StatusOr<Eigen::MatrixXd> CovarianceRecovery::JointCovariance(
    const std::vector<int>& indices) const {
  const Eigen::Index size = kPoseTangentSize * static_cast<Eigen::Index>(indices.size());
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(size, size);
  if (factorization_ == nullptr || indices.empty()) return covariance;
  std::vector<ForwardColumns> columns;
  columns.reserve(indices.size());
  for (int index : indices) {
    OASIS_ASSIGN_OR_RETURN(ForwardColumns forward, ForwardSubstitutionOfBlock(index));
    columns.push_back(std::move(forward));
  }
  // The lower blocks, mirrored so that Σ is exactly symmetric.
  for (size_t a = 0; a < indices.size(); ++a) {
    for (size_t b = 0; b <= a; ++b) {
      const Matrix6d block = Covariance(columns[a], columns[b]);
      covariance.block<kPoseTangentSize, kPoseTangentSize>(kPoseTangentSize * a, kPoseTangentSize * b) = block;
      covariance.block<kPoseTangentSize, kPoseTangentSize>(kPoseTangentSize * b, kPoseTangentSize * a) =
          block.transpose();
    }
  }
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

std::int64_t CovarianceRecovery::FactorNonZeros() const {
  return factorization_ == nullptr ? 0 : factorization_->factor_nonzeros;
}

double CovarianceRecovery::ReciprocalConditionEstimate() const {
  if (factorization_ == nullptr) return 1.0;
  return cholmod_l_rcond(factorization_->factor, &factorization_->common);
}

}  // namespace oasis
