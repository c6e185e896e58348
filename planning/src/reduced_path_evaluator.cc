#include "oasis/planning/reduced_path_evaluator.h"

#include <Eigen/Cholesky>
#include <algorithm>

namespace oasis {
namespace {

constexpr int kBlock = kPoseTangentSize;

// Inserts 6 zero rows and columns at block `slot`.
void InsertZeroBlock(Eigen::MatrixXd* matrix, int slot) {
  const int n = static_cast<int>(matrix->rows());
  const int at = kBlock * slot;
  Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(n + kBlock, n + kBlock);
  grown.topLeftCorner(at, at) = matrix->topLeftCorner(at, at);
  grown.topRightCorner(at, n - at) = matrix->topRightCorner(at, n - at);
  grown.bottomLeftCorner(n - at, at) = matrix->bottomLeftCorner(n - at, at);
  grown.bottomRightCorner(n - at, n - at) = matrix->bottomRightCorner(n - at, n - at);
  *matrix = std::move(grown);
}

// Marginalizes block `slot` out of an information matrix (Schur complement).
Status EliminateBlock(Eigen::MatrixXd* information, int slot) {
  const int n = static_cast<int>(information->rows());
  const int at = kBlock * slot;
  std::vector<int> keep;
  for (int i = 0; i < n; ++i) {
    if (i < at || i >= at + kBlock) keep.push_back(i);
  }
  const Eigen::LLT<Matrix6d> eliminated(information->block<kBlock, kBlock>(at, at));
  if (eliminated.info() != Eigen::Success) {
    return NumericalFailureError("a passed virtual pose has no positive-definite information");
  }
  const Eigen::MatrixXd coupling = (*information)(keep, Eigen::seqN(at, kBlock));
  Eigen::MatrixXd kept = (*information)(keep, keep);
  kept -= coupling * eliminated.solve(coupling.transpose());
  *information = std::move(kept);
  return Status::Ok();
}

// The edge pose a reference stands for, or −1 for a keyframe.
int EdgePoseOf(const PoseReference& reference) {
  return reference.kind == PoseReference::Kind::kEdgePose ? reference.index : -1;
}

}  // namespace

StatusOr<ReducedPathEvaluator> ReducedPathEvaluator::Create(const CovarianceRecovery* covariance,
                                                            NodeId current_node,
                                                            UtilityCriterion criterion) {
  if (covariance == nullptr) return InvalidArgumentError("covariance recovery is null");
  const InformationSnapshot& snapshot = *covariance->snapshot();
  OASIS_ASSIGN_OR_RETURN(const int current_index, snapshot.IndexOf(current_node));
  if (snapshot.is_fixed(current_index)) {
    return FailedPreconditionError("the current node " + std::to_string(current_node) +
                                   " is fixed: its covariance is zero");
  }
  ReducedPathEvaluator evaluator(covariance, current_index, criterion);
  OASIS_RETURN_IF_ERROR(evaluator.CoverTargets({}));
  return evaluator;
}

ReducedPathEvaluator::ReducedPathEvaluator(const CovarianceRecovery* covariance, int current_index,
                                           UtilityCriterion criterion)
    : covariance_(covariance),
      current_index_(current_index),
      criterion_(criterion),
      cache_slot_(covariance->snapshot()->num_nodes(), -1) {}

// Grows the cache by one block column Σ_{*t} = Λ⁻¹ E_t per new target (one solve each): its rows
// at the current pose and at every cached or new target are the new covariance blocks.
Status ReducedPathEvaluator::CoverTargets(const std::vector<int>& targets) const {
  const InformationSnapshot& snapshot = *covariance_->snapshot();
  if (joint_covariance_.size() == 0) {
    OASIS_ASSIGN_OR_RETURN(const Matrix6d current,
                           covariance_->Marginal(snapshot.node_id(current_index_)));
    joint_covariance_ = current;
    cache_slot_[current_index_] = 0;
  }
  std::vector<int> missing;
  for (int t : targets) {
    if (cache_slot_[t] < 0 && std::find(missing.begin(), missing.end(), t) == missing.end()) {
      missing.push_back(t);
    }
  }
  if (missing.empty()) return Status::Ok();
  std::vector<Eigen::MatrixXd> columns;
  for (int t : missing) {
    OASIS_ASSIGN_OR_RETURN(Eigen::MatrixXd column, covariance_->BlockColumn(snapshot.node_id(t)));
    columns.push_back(std::move(column));
  }
  // The cache's poses after growing: c, the cached targets, then the new ones.
  std::vector<int> poses = {current_index_};
  poses.insert(poses.end(), cached_targets_.begin(), cached_targets_.end());
  const int old_size = static_cast<int>(poses.size());
  poses.insert(poses.end(), missing.begin(), missing.end());
  Eigen::MatrixXd grown(kBlock * poses.size(), kBlock * poses.size());
  grown.topLeftCorner(kBlock * old_size, kBlock * old_size) = joint_covariance_;
  for (size_t m = 0; m < missing.size(); ++m) {
    const int slot = old_size + static_cast<int>(m);
    for (size_t p = 0; p < poses.size(); ++p) {
      const Matrix6d block = columns[m].middleRows<kBlock>(kBlock * poses[p]);  // Σ_{p, t}
      grown.block<kBlock, kBlock>(kBlock * p, kBlock * slot) = block;
      grown.block<kBlock, kBlock>(kBlock * slot, kBlock * p) = block.transpose();
    }
  }
  joint_covariance_ = std::move(grown);
  for (size_t m = 0; m < missing.size(); ++m) {
    cached_targets_.push_back(missing[m]);
    cache_slot_[missing[m]] = old_size + static_cast<int>(m);
  }
  return Status::Ok();
}

std::shared_ptr<const ReducedPathState> ReducedPathEvaluator::Root() const {
  auto root = std::make_shared<ReducedPathState>();
  root->information = Matrix6d::Zero();
  return root;
}

StatusOr<std::shared_ptr<const ReducedPathState>> ReducedPathEvaluator::Extend(
    const ReducedPathState& state, const EdgeInformation& edge) const {
  const InformationSnapshot& snapshot = *covariance_->snapshot();
  auto next = std::make_shared<ReducedPathState>(state);
  ReducedPathState& s = *next;
  auto num_keyframe_slots = [&s] { return 1 + static_cast<int>(s.targets.size()); };
  // Slot of a keyframe (the current one, or a target; new targets go before the virtual poses);
  // −1 for a fixed keyframe, whose pose is exact: its rows are dropped, as the reference does.
  auto keyframe_slot = [&](int index) -> int {
    if (index == current_index_) return 0;
    if (snapshot.is_fixed(index)) return -1;
    auto it = std::find(s.targets.begin(), s.targets.end(), index);
    if (it != s.targets.end()) return 1 + static_cast<int>(it - s.targets.begin());
    const int slot = num_keyframe_slots();
    s.targets.push_back(index);
    InsertZeroBlock(&s.information, slot);
    return slot;
  };
  // Blocks grouped by the highest edge pose they involve: group k is added once x_k exists.
  // Keyframe-only blocks (a registration's target side) go with group 0: keyframes persist.
  std::vector<std::vector<const InformationBlock*>> groups(edge.num_poses() + 1);
  for (const InformationBlock& block : edge.blocks) {
    groups[std::max({0, EdgePoseOf(block.row), EdgePoseOf(block.col)})].push_back(&block);
  }
  for (int k = 0; k <= edge.num_poses(); ++k) {
    if (k > 0) {
      s.information.conservativeResize(s.information.rows() + kBlock, s.information.cols() + kBlock);
      s.information.rightCols<kBlock>().setZero();
      s.information.bottomRows<kBlock>().setZero();
    }
    // x_k is the last slot; x_{k−1} the one before (k > 0), or the tail (c or x_last) for k = 0.
    auto slot_of = [&](const PoseReference& reference) -> int {
      if (reference.kind == PoseReference::Kind::kKeyframe) return keyframe_slot(reference.index);
      const bool tail_is_current = !state.has_virtual && reference.index == 0;
      if (tail_is_current) return 0;
      const int last = static_cast<int>(s.information.rows()) / kBlock - 1;
      return reference.index == k ? last : last - 1;
    };
    for (const InformationBlock* block : groups[k]) {
      // Keyframes first: a new target's slot shifts the virtual poses' slots.
      const bool row_first = block->row.kind == PoseReference::Kind::kKeyframe;
      const int first = slot_of(row_first ? block->row : block->col);
      const int second = slot_of(row_first ? block->col : block->row);
      const int row = row_first ? first : second;
      const int col = row_first ? second : first;
      if (row < 0 || col < 0) continue;
      s.information.block<kBlock, kBlock>(kBlock * row, kBlock * col) += block->block;
      if (row != col) {
        s.information.block<kBlock, kBlock>(kBlock * col, kBlock * row) += block->block.transpose();
      }
    }
    // x_{k−1} gets no further factor once x_k's are in: eliminate it (never c).
    const bool previous_is_virtual = k > 1 || (k == 1 && state.has_virtual);
    if (previous_is_virtual) {
      OASIS_RETURN_IF_ERROR(
          EliminateBlock(&s.information, static_cast<int>(s.information.rows()) / kBlock - 2));
    }
  }
  s.has_virtual = true;
  return std::shared_ptr<const ReducedPathState>(std::move(next));
}

StatusOr<PathUncertainty> ReducedPathEvaluator::Uncertainty(const ReducedPathState& state) const {
  OASIS_RETURN_IF_ERROR(CoverTargets(state.targets));
  std::vector<int> rows;  // of the joint covariance cache: c, then the state's targets
  for (int r = 0; r < kBlock; ++r) rows.push_back(r);
  for (int t : state.targets) {
    for (int r = 0; r < kBlock; ++r) rows.push_back(kBlock * cache_slot_[t] + r);
  }
  const Eigen::MatrixXd prior_covariance = joint_covariance_(rows, rows);
  const Eigen::LLT<Eigen::MatrixXd> prior(prior_covariance);
  if (prior.info() != Eigen::Success) {
    return NumericalFailureError("the joint covariance of the path's keyframes is singular");
  }
  Eigen::MatrixXd information = state.information;
  const int keyframe_rows = static_cast<int>(rows.size());
  information.topLeftCorner(keyframe_rows, keyframe_rows) +=
      prior.solve(Eigen::MatrixXd::Identity(keyframe_rows, keyframe_rows));
  const Eigen::LLT<Eigen::MatrixXd> total(information);
  if (total.info() != Eigen::Success) {
    return NumericalFailureError("the path's information is not positive definite");
  }
  const int n = static_cast<int>(information.rows());
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(n, kBlock);
  unit.bottomRows<kBlock>().setIdentity();
  PathUncertainty result;
  result.covariance = total.solve(unit).bottomRows<kBlock>();
  result.covariance = 0.5 * (result.covariance + result.covariance.transpose()).eval();
  result.uncertainty = Utility(result.covariance, criterion_);
  return result;
}

StatusOr<PathUncertainty> ReducedPathEvaluator::Evaluate(
    const std::vector<const EdgeInformation*>& path) const {
  std::shared_ptr<const ReducedPathState> state = Root();
  for (const EdgeInformation* edge : path) {
    OASIS_ASSIGN_OR_RETURN(state, Extend(*state, *edge));
  }
  return Uncertainty(*state);
}

}  // namespace oasis
