// The sparse covariance C = K + σn² I of SaliencyGp, its CHOLMOD supernodal factor, and the
// forward substitution L⁻¹ P k* restricted to the supernodes that a sparse k* reaches.
#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>

#include "oasis/core/cholmod_handles.h"
#include "saliency_gp_internal.h"

namespace oasis {
namespace saliency_internal {

NeighbourGrid::NeighbourGrid(const std::vector<Eigen::Vector3d>& points, double cell_size)
    : inverse_cell_size_(1.0 / cell_size) {
  // Count the points of each cell, then place them by a prefix sum (stable: ascending index
  // within a cell, so everything downstream is deterministic).
  std::vector<CellKey> keys;
  keys.reserve(points.size());
  for (const Eigen::Vector3d& u : points) {
    keys.push_back(KeyOf(u));
    ++cells_[keys.back()].second;
  }
  int offset = 0;
  for (auto& [key, range] : cells_) {
    const int count = range.second;
    range = {offset, offset};
    offset += count;
  }
  order_.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    std::pair<int, int>& range = cells_[keys[i]];
    order_[range.second++] = static_cast<int>(i);
  }
}

namespace {



}  // namespace

CovarianceFactor::CovarianceFactor() {
  cholmod_l_start(&common_);
  common_.print = 0;                        // failures are reported as Status
  common_.supernodal = CHOLMOD_SUPERNODAL;  // one factor layout for the forward substitution
}

CovarianceFactor::~CovarianceFactor() {
  if (factor_ != nullptr) cholmod_l_free_factor(&factor_, &common_);
  cholmod_l_finish(&common_);
}

StatusOr<std::unique_ptr<CovarianceFactor>> CovarianceFactor::Create(
    const std::vector<Eigen::Vector3d>& points, const NeighbourGrid& grid, const Kernel& kernel,
    double noise_variance, bool* not_positive_definite) {
  if (not_positive_definite != nullptr) *not_positive_definite = false;
  const Index n = static_cast<Index>(points.size());
  if (n == 0) return InternalError("saliency covariance of no points");

  // The upper triangle of C, column by column: rows r ≤ c with k(r, c) ≠ 0, ascending.
  std::vector<Index> column_start(n + 1, 0);
  std::vector<Index> rows;
  std::vector<double> values;
  std::vector<std::pair<Index, double>> column;
  const std::vector<int>& order = grid.order();
  for (Index c = 0; c < n; ++c) {
    column.clear();
    const Eigen::Vector3d& u = points[c];
    grid.ForEachNearbyRange(u, [&](int begin, int end) {
      for (int g = begin; g < end; ++g) {
        const Index r = order[g];
        if (r > c) continue;
        const double covariance = kernel(points[r] - u);
        if (covariance != 0.0) column.emplace_back(r, covariance);
      }
    });
    std::sort(column.begin(), column.end());
    column.back().second += noise_variance;  // the diagonal, r = c, sorts last
    for (const auto& [row, value] : column) {
      rows.push_back(row);
      values.push_back(value);
    }
    column_start[c + 1] = static_cast<Index>(rows.size());
  }

  auto factor = std::make_unique<CovarianceFactor>();
  cholmod_common* common = &factor->common_;
  CholmodSparsePtr A(cholmod_l_allocate_sparse(n, n, rows.size(), /*sorted=*/1, /*packed=*/1,
                                        /*stype=*/1, CHOLMOD_REAL, common),
              CholmodSparseDeleter{common});
  if (A == nullptr) return CholmodFailure("allocation of the saliency covariance", *common);
  std::copy(column_start.begin(), column_start.end(), static_cast<Index*>(A->p));
  std::copy(rows.begin(), rows.end(), static_cast<Index*>(A->i));
  std::copy(values.begin(), values.end(), static_cast<double*>(A->x));

  factor->factor_ = cholmod_l_analyze(A.get(), common);
  if (factor->factor_ == nullptr) return CholmodFailure("analysis of the saliency covariance", *common);
  cholmod_l_factorize(A.get(), factor->factor_, common);
  if (common->status == CHOLMOD_NOT_POSDEF) {
    if (not_positive_definite != nullptr) *not_positive_definite = true;
    const Index* permutation = static_cast<const Index*>(factor->factor_->Perm);
    const Index pivot = static_cast<Index>(factor->factor_->minor);
    std::ostringstream message;
    message << "saliency covariance K + noise_variance I is not positive definite (at training "
               "point "
            << (permutation != nullptr ? permutation[pivot] : pivot) << "): kernel_form "
            << ToString(kernel.form)
            << " is not positive semi-definite in 2-D and 3-D; raise noise_variance or use "
               "KernelForm::kProduct";
    return NumericalFailureError(message.str());
  }
  if (common->status < CHOLMOD_OK) return CholmodFailure("factorization of the saliency covariance", *common);
  const cholmod_factor& L = *factor->factor_;
  if (!L.is_super || !L.is_ll || L.xtype != CHOLMOD_REAL || L.itype != CHOLMOD_LONG) {
    return InternalError(
        "CHOLMOD returned a saliency covariance factor that is not supernodal LL'");
  }
  factor->nonzeros_ = static_cast<std::int64_t>(common->lnz);

  const Index* permutation = static_cast<const Index*>(L.Perm);
  factor->column_of_.resize(n);
  for (Index k = 0; k < n; ++k) factor->column_of_[permutation[k]] = k;
  const Index* super = static_cast<const Index*>(L.super);
  const Index* pi = static_cast<const Index*>(L.pi);
  const Index* s = static_cast<const Index*>(L.s);
  const Index num_supernodes = static_cast<Index>(L.nsuper);
  factor->column_supernode_.resize(n);
  for (Index j = 0; j < num_supernodes; ++j) {
    std::fill(factor->column_supernode_.begin() + super[j],
              factor->column_supernode_.begin() + super[j + 1], j);
  }
  // A supernode's parent holds its first off-diagonal row; parents follow their children.
  factor->parent_.assign(num_supernodes, -1);
  for (Index j = 0; j < num_supernodes; ++j) {
    const Index width = super[j + 1] - super[j];
    const Index num_rows = pi[j + 1] - pi[j];
    factor->max_offdiagonal_rows_ = std::max(factor->max_offdiagonal_rows_, num_rows - width);
    if (num_rows > width) factor->parent_[j] = factor->column_supernode_[s[pi[j] + width]];
  }
  return factor;
}

Status CovarianceFactor::Solve(const Eigen::VectorXd& b, Eigen::VectorXd* x) {
  const Index n = size();
  CholmodDensePtr B(cholmod_l_allocate_dense(n, 1, n, CHOLMOD_REAL, &common_), CholmodDenseDeleter{&common_});
  if (B == nullptr) return CholmodFailure("allocation of the saliency covariance", common_);
  std::copy(b.data(), b.data() + n, static_cast<double*>(B->x));
  const CholmodDensePtr X(cholmod_l_solve(CHOLMOD_A, factor_, B.get(), &common_), CholmodDenseDeleter{&common_});
  if (X == nullptr) return CholmodFailure("solve of the saliency covariance", common_);
  const double* solution = static_cast<const double*>(X->x);
  x->resize(n);
  std::copy(solution, solution + n, x->data());
  return Status::Ok();
}

double CovarianceFactor::LogDeterminant() const {
  const Index* super = static_cast<const Index*>(factor_->super);
  const Index* pi = static_cast<const Index*>(factor_->pi);
  const Index* px = static_cast<const Index*>(factor_->px);
  const double* values = static_cast<const double*>(factor_->x);
  double sum = 0.0;
  for (Index j = 0; j < num_supernodes(); ++j) {
    const Index num_rows = pi[j + 1] - pi[j];
    for (Index c = 0; c < super[j + 1] - super[j]; ++c) {
      sum += std::log(values[px[j] + c * num_rows + c]);
    }
  }
  return 2.0 * sum;
}

namespace {

// Per-thread scratch of the forward substitution, so that const callers on several threads
// never share memory. No invariant between calls: each use zeroes what it touches.
struct Scratch {
  std::vector<double> x;  // size × num_rhs, row-major: row k holds column k of every b_r
  std::vector<double> t;  // the update of the rows below one supernode's diagonal block
  std::vector<std::uint32_t> mark;
  std::uint32_t stamp = 0;
  std::vector<Index> reach;
};

Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

}  // namespace

void CovarianceFactor::AddForwardSolveSquaredNorms(const std::vector<Entry>& entries, int num_rhs,
                                                   double* squared_norms) const {
  if (entries.empty() || num_rhs <= 0) return;
  const size_t width_rhs = static_cast<size_t>(num_rhs);
  Scratch& scratch = ThreadScratch();
  if (scratch.x.size() < static_cast<size_t>(size()) * width_rhs) {
    scratch.x.resize(static_cast<size_t>(size()) * width_rhs);
  }
  if (scratch.t.size() < static_cast<size_t>(max_offdiagonal_rows_) * width_rhs) {
    scratch.t.resize(static_cast<size_t>(max_offdiagonal_rows_) * width_rhs);
  }
  if (scratch.mark.size() < static_cast<size_t>(num_supernodes())) {
    scratch.mark.resize(num_supernodes(), 0);
  }
  if (++scratch.stamp == 0) {
    std::fill(scratch.mark.begin(), scratch.mark.end(), 0);
    scratch.stamp = 1;
  }
  const std::uint32_t stamp = scratch.stamp;

  // The supernodes on the paths from the entries' supernodes to their roots, in ascending
  // order, which is a topological order (a parent's columns follow its children's).
  std::vector<Index>& reach = scratch.reach;
  reach.clear();
  for (const Entry& entry : entries) {
    for (Index j = column_supernode_[entry.column]; j >= 0 && scratch.mark[j] != stamp;
         j = parent_[j]) {
      scratch.mark[j] = stamp;
      reach.push_back(j);
    }
  }
  std::sort(reach.begin(), reach.end());

  const Index* super = static_cast<const Index*>(factor_->super);
  const Index* pi = static_cast<const Index*>(factor_->pi);
  const Index* px = static_cast<const Index*>(factor_->px);
  const Index* s = static_cast<const Index*>(factor_->s);
  const double* values = static_cast<const double*>(factor_->x);
  double* x = scratch.x.data();
  double* t = scratch.t.data();
  // Every row the solve touches belongs to a supernode of the reach: zero those, then scatter b.
  for (Index j : reach) {
    std::fill(x + super[j] * width_rhs, x + super[j + 1] * width_rhs, 0.0);
  }
  for (const Entry& entry : entries) x[entry.column * width_rhs + entry.rhs] += entry.value;

  // Per supernode j: x_j ← L_jj⁻¹ x_j (final: the solution on j's columns), then the rows
  // below it, x_below −= L_below,j x_j.
  using ConstBlock = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (Index j : reach) {
    const Index first = super[j];
    const Index width = super[j + 1] - first;
    const Index num_rows = pi[j + 1] - pi[j];
    const Index below = num_rows - width;
    const double* block = values + px[j];
    const ConstBlock diagonal(block, width, width, Eigen::OuterStride<>(num_rows));
    const ConstBlock off_diagonal(block + width, below, width, Eigen::OuterStride<>(num_rows));
    const Index* below_rows = s + pi[j] + width;
    if (num_rhs == 1) {  // matrix-vector operations
      Eigen::Map<Eigen::VectorXd> y(x + first, width);
      diagonal.triangularView<Eigen::Lower>().solveInPlace(y);
      squared_norms[0] += y.squaredNorm();
      if (below == 0) continue;
      Eigen::Map<Eigen::VectorXd> update(t, below);
      update.noalias() = off_diagonal * y;
      for (Index i = 0; i < below; ++i) x[below_rows[i]] -= update[i];
    } else {  // matrix-matrix operations
      Eigen::Map<RowMajorMatrix> Y(x + first * width_rhs, width, num_rhs);
      diagonal.triangularView<Eigen::Lower>().solveInPlace(Y);
      for (int r = 0; r < num_rhs; ++r) squared_norms[r] += Y.col(r).squaredNorm();
      if (below == 0) continue;
      Eigen::Map<RowMajorMatrix> update(t, below, num_rhs);
      update.noalias() = off_diagonal * Y;
      for (Index i = 0; i < below; ++i) {
        Eigen::Map<Eigen::RowVectorXd>(x + below_rows[i] * width_rhs, num_rhs) -= update.row(i);
      }
    }
  }
}

}  // namespace saliency_internal
}  // namespace oasis
