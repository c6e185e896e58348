#include "oasis/planning/keyframe_covariance_cache.h"

#include <algorithm>

namespace oasis {
namespace {

constexpr int kBlock = kPoseTangentSize;
// Keyframes solved for at once: a multi-right-hand-side solve runs at BLAS-3 speed, but holds two
// 6n-row dense blocks per keyframe (58 MB per keyframe at 100,000 poses), so batches stay small.
constexpr size_t kMaxBatch = 4;

}  // namespace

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
  std::vector<int> missing;
  for (int index : indices) {
    if (index < 0 || index >= static_cast<int>(slot_.size())) {
      return InvalidArgumentError("keyframe block index " + std::to_string(index) +
                                  " is not in the snapshot");
    }
    if (slot_[index] < 0 && std::find(missing.begin(), missing.end(), index) == missing.end()) {
      missing.push_back(index);
    }
  }
  for (size_t start = 0; start < missing.size(); start += kMaxBatch) {
    const size_t end = std::min(missing.size(), start + kMaxBatch);
    OASIS_RETURN_IF_ERROR(AddBatch({missing.begin() + start, missing.begin() + end}));
  }
  return Status::Ok();
}

// The batch's block columns give its rows and columns against every covered keyframe, itself
// included.
Status KeyframeCovarianceCache::AddBatch(const std::vector<int>& batch) {
  const InformationSnapshot& snapshot = *covariance_->snapshot();
  std::vector<NodeId> batch_ids;
  for (int index : batch) batch_ids.push_back(snapshot.node_id(index));
  std::vector<NodeId> covered_ids;  // after growing: the covered ones, then the batch
  for (int index : covered_) covered_ids.push_back(snapshot.node_id(index));
  covered_ids.insert(covered_ids.end(), batch_ids.begin(), batch_ids.end());
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd columns,
                         covariance_->CrossCovariance(covered_ids, batch_ids));
  const Eigen::Index old_size = joint_.rows();
  const Eigen::Index size = columns.rows();
  Eigen::MatrixXd grown(size, size);
  grown.topLeftCorner(old_size, old_size) = joint_;
  grown.rightCols(columns.cols()) = columns;
  grown.bottomLeftCorner(columns.cols(), old_size) = columns.topRows(old_size).transpose();
  joint_ = std::move(grown);
  for (int index : batch) {
    slot_[index] = num_covered();
    covered_.push_back(index);
  }
  return Status::Ok();
}

}  // namespace oasis
