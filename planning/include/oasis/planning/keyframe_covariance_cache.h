// KeyframeCovarianceCache: the joint prior covariance of the keyframes one planning event
// involves — the current keyframe and every keyframe a roadmap edge proposes to register with —
// read from the snapshot's factorization. It grows as edges bring new keyframes: one block
// column Σ_{*t} = Λ⁻¹E_t per new keyframe t (sparse solves, in batches), whose rows at the covered
// keyframes are the new blocks. Its size depends on how many keyframes the event involves, never
// on the map's size. Not thread-safe.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "oasis/core/covariance_recovery.h"
#include "oasis/core/status.h"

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
    return joint_.block<kPoseTangentSize, kPoseTangentSize>(kPoseTangentSize * slot_[a],
                                                            kPoseTangentSize * slot_[b]);
  }

 private:
  KeyframeCovarianceCache(const CovarianceRecovery* covariance, int num_nodes)
      : covariance_(covariance), slot_(num_nodes, -1) {}
  Status AddBatch(const std::vector<int>& batch);

  const CovarianceRecovery* covariance_;
  std::vector<int> slot_;     // per snapshot block index: its slot, or −1
  std::vector<int> covered_;  // per slot: the snapshot block index
  Eigen::MatrixXd joint_;     // 6 rows and columns per slot
};

}  // namespace oasis
