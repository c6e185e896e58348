#include "oasis/planning/keyframe_covariance_cache.h"

#include <algorithm>

namespace oasis {

StatusOr<KeyframeCovarianceCache> KeyframeCovarianceCache::Create(
    const CovarianceRecovery* covariance, int anchor_index) {
  if (covariance == nullptr) return InvalidArgumentError("covariance recovery is null");
  const int num_nodes = covariance->snapshot()->num_nodes();
  if (anchor_index < 0 || anchor_index >= num_nodes) {
    return InvalidArgumentError("anchor block index " + std::to_string(anchor_index) +
                                " is not in the snapshot");
  }
  KeyframeCovarianceCache cache(covariance, num_nodes);
  OASIS_RETURN_IF_ERROR(cache.Cover({anchor_index}));
  return cache;
}

Status KeyframeCovarianceCache::Cover(const std::vector<int>& indices) {
  for (int index : indices) {
    if (index < 0 || index >= static_cast<int>(slot_.size())) {
      return InvalidArgumentError("keyframe block index " + std::to_string(index) +
                                  " is not in the snapshot");
    }
  }
  for (int index : indices) {
    if (slot_[index] < 0) OASIS_RETURN_IF_ERROR(Add(index));
  }
  return Status::Ok();
}

// The new keyframe's blocks against every covered keyframe, itself included.
Status KeyframeCovarianceCache::Add(int index) {
  OASIS_ASSIGN_OR_RETURN(CovarianceRecovery::ForwardColumns forward,
                         covariance_->ForwardSubstitution(covariance_->snapshot()->node_id(index)));
  const int slot = num_covered();
  forward_.push_back(std::move(forward));
  auto& row = lower_.emplace_back();
  row.reserve(slot + 1);
  for (int other = 0; other <= slot; ++other) {
    row.push_back(CovarianceRecovery::Covariance(forward_[slot], forward_[other]));
  }
  slot_[index] = slot;
  covered_.push_back(index);
  return Status::Ok();
}

}  // namespace oasis
