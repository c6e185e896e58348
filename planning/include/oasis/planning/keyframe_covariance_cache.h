// KeyframeCovarianceCache: the joint prior covariance of the keyframes one planning event
// involves — the current keyframe and every keyframe a roadmap edge proposes to register with —
// read from the snapshot's factorization. It grows as edges bring new keyframes: each new
// keyframe t costs one sparse forward substitution Y_t = L⁻¹ P E_t (its elimination-tree path in
// the factor, CovarianceRecovery::ForwardSubstitution), kept, and its blocks with the covered
// keyframes are Σ_{st} = Y_sᵀ Y_t over the rows their paths share. Its work and memory depend on
// how many keyframes the event involves and on their paths, not on the whole factor. Not
// thread-safe.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include "oasis/core/covariance_recovery.h"
#include "oasis/base/status.h"

namespace oasis {

class KeyframeCovarianceCache {
 public:
  // Covers the anchor (the current keyframe). `covariance` must outlive the cache.
  static StatusOr<KeyframeCovarianceCache> Create(const CovarianceRecovery* covariance,
                                                  int anchor_index);

  // Makes sure every keyframe of `indices` (snapshot block indices) is covered.
  Status Cover(const std::vector<int>& indices);
  bool covers(int index) const { return slot_[index] >= 0; }
  int num_covered() const { return static_cast<int>(covered_.size()); }

  // Σ_{ab} of two covered keyframes (zero for a fixed one).
  Matrix6d Block(int a, int b) const {
    const int s = slot_[a], t = slot_[b];
    return s >= t ? lower_[s][t] : Matrix6d(lower_[t][s].transpose());
  }

 private:
  KeyframeCovarianceCache(const CovarianceRecovery* covariance, int num_nodes)
      : covariance_(covariance), slot_(num_nodes, -1) {}
  Status Add(int index);

  const CovarianceRecovery* covariance_;
  std::vector<int> slot_;     // per snapshot block index: its slot, or −1
  std::vector<int> covered_;  // per slot: the snapshot block index
  std::vector<CovarianceRecovery::ForwardColumns> forward_;  // per slot: Y of its keyframe
  // Σ_st for t ≤ s, per slot s: the lower triangle, which grows by a row per keyframe without
  // moving the rows before it.
  std::vector<std::vector<Matrix6d, Eigen::aligned_allocator<Matrix6d>>> lower_;
};

}  // namespace oasis
