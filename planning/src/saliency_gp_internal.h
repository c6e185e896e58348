// Internals of SaliencyGp shared by saliency_gp.cc and saliency_gp_fit.cc: the neighbour grid,
// the sparse covariance with its CHOLMOD factor, and the forward substitution on sparse
// right-hand sides. Not installed.
#pragma once

#include <cholmod.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "oasis/base/status.h"
#include "oasis/planning/saliency_gp.h"

namespace oasis {
namespace saliency_internal {

using Index = SuiteSparse_long;

constexpr double kLogTwoPi = 1.8378770664093454835606594728112;  // log 2π

// The Melkumyan–Ramos profile k(d) for 0 ≤ d (inline: the hot loop of training and prediction).
inline double Covariance(double distance, double length_scale, double signal_variance) {
  if (!(distance < length_scale)) return 0.0;
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  const double r = distance / length_scale;
  const double angle = kTwoPi * r;
  return signal_variance * ((2.0 + std::cos(angle)) / 3.0 * (1.0 - r) + std::sin(angle) / kTwoPi);
}

// k between two points of the scaled survey frame, by their difference; exactly 0 outside the
// support, which lies within distance l·√3 in every case and within the 27 grid cells of size l
// around either point.
struct Kernel {
  KernelForm form;
  double length_scale;
  double signal_variance;

  double operator()(const Eigen::Vector3d& difference) const {
    if (form == KernelForm::kIsotropic) {
      return Covariance(difference.norm(), length_scale, signal_variance);
    }
    const Eigen::Vector3d magnitude = difference.cwiseAbs();
    if (!(magnitude.maxCoeff() < length_scale)) return 0.0;
    return Covariance(magnitude.x(), length_scale, signal_variance) *
           Covariance(magnitude.y(), length_scale, 1.0) *
           Covariance(magnitude.z(), length_scale, 1.0);
  }
};

// The training positions in the scaled survey frame, after checking the data as
// SaliencyGp::Train documents (InvalidArgument naming index and value); the positions must fit
// a NeighbourGrid of cells as small as min_cell_size.
StatusOr<std::vector<Eigen::Vector3d>> ScaleTrainingData(
    const SurveyMetric& metric, const SaliencyGpOptions& options, double min_cell_size,
    const std::vector<Eigen::Vector3d>& positions, const std::vector<double>& saliency);

// The prior mean m the options give for these targets.
double PriorMeanOf(const SaliencyGpOptions& options, const std::vector<double>& saliency);

// Integer cell coordinates of a point in a grid of cubic cells.
struct CellKey {
  std::int64_t x, y, z;
  friend bool operator==(const CellKey& a, const CellKey& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
};
struct CellKeyHash {
  size_t operator()(const CellKey& key) const {
    std::uint64_t h = static_cast<std::uint64_t>(key.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(key.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(key.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

// Largest |coordinate / cell size| the grid accepts: keys stay exact and far from overflow.
constexpr double kMaxCellCoordinate = 4.0e15;

// A spatial hash of points with cell size c: every point within distance c of u lies in one of
// the 27 cells around u's cell. Points are grouped by cell in order().
class NeighbourGrid {
 public:
  NeighbourGrid() = default;
  // The caller guarantees |u_i / cell_size| < kMaxCellCoordinate for every coordinate.
  NeighbourGrid(const std::vector<Eigen::Vector3d>& points, double cell_size);

  // Point indices, grouped by cell.
  const std::vector<int>& order() const { return order_; }

  // Calls visit(begin, end) with the ranges of order() of the non-empty cells among the 27
  // around u. u must satisfy the same bound as the points.
  template <typename Visit>
  void ForEachNearbyRange(const Eigen::Vector3d& u, Visit&& visit) const {
    const CellKey center = KeyOf(u);
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(CellKey{center.x + dx, center.y + dy, center.z + dz});
          if (it != cells_.end()) visit(it->second.first, it->second.second);
        }
      }
    }
  }

 private:
  CellKey KeyOf(const Eigen::Vector3d& u) const {
    return CellKey{static_cast<std::int64_t>(std::floor(u.x() * inverse_cell_size_)),
                   static_cast<std::int64_t>(std::floor(u.y() * inverse_cell_size_)),
                   static_cast<std::int64_t>(std::floor(u.z() * inverse_cell_size_))};
  }

  double inverse_cell_size_ = 1.0;
  std::unordered_map<CellKey, std::pair<int, int>, CellKeyHash> cells_;
  std::vector<int> order_;
};

// CHOLMOD's workspace and the supernodal factor P C Pᵀ = L Lᵀ of C = K + σn² I, freed in that
// order; immutable once made, so that concurrent const readers need no lock. The supernodal
// layout (CHOLMOD's): supernode j holds columns [super[j], super[j+1]); its row indices are
// s[pi[j] .. pi[j+1]), the first ones being its own columns; its values are the column-major
// (pi[j+1] − pi[j]) × (super[j+1] − super[j]) block at x + px[j].
class CovarianceFactor {
 public:
  CovarianceFactor();
  ~CovarianceFactor();
  CovarianceFactor(const CovarianceFactor&) = delete;
  CovarianceFactor& operator=(const CovarianceFactor&) = delete;

  // Assembles C over the scaled points (neighbours through `grid`, built on the same points
  // with cell size ≥ l) and factorizes it. NumericalFailure names CHOLMOD's failure; if C is
  // not positive definite (possible only for KernelForm::kIsotropic, see saliency_gp.h) it
  // also sets *not_positive_definite, when given.
  static StatusOr<std::unique_ptr<CovarianceFactor>> Create(
      const std::vector<Eigen::Vector3d>& points, const NeighbourGrid& grid, const Kernel& kernel,
      double noise_variance, bool* not_positive_definite = nullptr);

  Index size() const { return static_cast<Index>(factor_->n); }
  Index num_supernodes() const { return static_cast<Index>(factor_->nsuper); }
  // Nonzeros of L counted by CHOLMOD (not the stored supernodal zeros).
  std::int64_t nonzeros() const { return nonzeros_; }
  // Factor column of the original row i (the inverse of CHOLMOD's Perm).
  Index ColumnOf(Index i) const { return column_of_[i]; }
  // The supernode holding a factor column; supernodes are in postorder (children first).
  Index SupernodeOf(Index column) const { return column_supernode_[column]; }

  // x = C⁻¹ b in the original order. NumericalFailure on CHOLMOD failure. Not const: it uses
  // CHOLMOD's workspace, so call it before sharing the factor between threads.
  Status Solve(const Eigen::VectorXd& b, Eigen::VectorXd* x);
  // log det C = 2 Σ log L_jj.
  double LogDeterminant() const;

  // For num_rhs sparse right-hand sides b_r, given as (factor column, r, value) entries (a column
  // at most once per r), adds ‖L⁻¹ P b_r‖² to squared_norms[r]. Touches only the supernodes on
  // the elimination-tree paths above the entries' columns; with several right-hand sides, the
  // union of their paths, by dense matrix-matrix products. Thread-safe (thread-local scratch).
  struct Entry {
    Index column;
    int rhs;
    double value;
  };
  void AddForwardSolveSquaredNorms(const std::vector<Entry>& entries, int num_rhs,
                                   double* squared_norms) const;

 private:
  cholmod_common common_;
  cholmod_factor* factor_ = nullptr;
  std::int64_t nonzeros_ = 0;
  std::vector<Index> column_of_;
  std::vector<Index> column_supernode_;  // supernode holding each column
  std::vector<Index> parent_;            // supernodal elimination tree, −1 at roots
  Index max_offdiagonal_rows_ = 0;       // max over supernodes of rows below the diagonal block
};

}  // namespace saliency_internal
}  // namespace oasis
