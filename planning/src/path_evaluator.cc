#include "oasis/planning/path_evaluator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "oasis/core/covariance_recovery.h"
#include "oasis/base/enum_text.h"
#include "oasis/core/snapshot_builder.h"

namespace oasis {

namespace {
constexpr EnumName<UtilityCriterion> kUtilityNames[] = {{UtilityCriterion::kDeterminant, "det"},
                                                       {UtilityCriterion::kTrace, "trace"}};
}  // namespace

const char* ToString(UtilityCriterion criterion) { return NameOf(kUtilityNames, criterion); }
StatusOr<UtilityCriterion> ParseUtilityCriterion(std::string_view text) {
  return ParseEnum(kUtilityNames, text, "utility");
}

double Utility(const Matrix6d& covariance, UtilityCriterion criterion) {
  if (criterion == UtilityCriterion::kTrace) return covariance.trace() / 6.0;
  Eigen::LLT<Matrix6d> llt(covariance);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  // det(Σ)^(1/6) = exp((2/6) Σ log L_ii), without overflow or underflow of the determinant.
  return std::exp(llt.matrixLLT().diagonal().array().log().sum() / 3.0);
}

Status PathEvaluator::CheckPrefixLength(size_t path_size, size_t first) {
  if (first <= path_size) return Status::Ok();
  return InvalidArgumentError("prefixes of at least " + std::to_string(first) +
                              " edges asked of a path of " + std::to_string(path_size));
}

StatusOr<std::vector<PathUncertainty>> PathEvaluator::EvaluatePrefixes(
    const std::vector<const EdgeInformation*>& path, size_t first) const {
  OASIS_RETURN_IF_ERROR(CheckPrefixLength(path.size(), first));
  std::vector<PathUncertainty> prefixes;
  for (size_t end = first; end <= path.size(); ++end) {
    const std::vector<const EdgeInformation*> prefix(path.begin(), path.begin() + end);
    OASIS_ASSIGN_OR_RETURN(PathUncertainty at_end, Evaluate(prefix));
    prefixes.push_back(std::move(at_end));
  }
  return prefixes;
}

StatusOr<ReferencePathEvaluator> ReferencePathEvaluator::Create(
    std::shared_ptr<const InformationSnapshot> snapshot, NodeId current_node,
    UtilityCriterion criterion) {
  if (snapshot == nullptr) return InvalidArgumentError("snapshot is null");
  if (!snapshot->has_gauge()) {
    return FailedPreconditionError("snapshot has no gauge (no prior and no fixed node)");
  }
  OASIS_ASSIGN_OR_RETURN(const int current_index, snapshot->IndexOf(current_node));
  return ReferencePathEvaluator(std::move(snapshot), current_index, criterion);
}

ReferencePathEvaluator::ReferencePathEvaluator(std::shared_ptr<const InformationSnapshot> snapshot,
                                               int current_index, UtilityCriterion criterion)
    : snapshot_(std::move(snapshot)), current_index_(current_index), criterion_(criterion) {
  const Eigen::SparseMatrix<double>& information = snapshot_->information();
  slam_triplets_.reserve(information.nonZeros());
  for (int column = 0; column < information.outerSize(); ++column) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(information, column); it; ++it) {
      slam_triplets_.emplace_back(it.row(), it.col(), it.value());
    }
  }
}

Eigen::SparseMatrix<double> ReferencePathEvaluator::PathInformation(
    const std::vector<const EdgeInformation*>& path) const {
  const int n = snapshot_->num_nodes();
  std::vector<Eigen::Triplet<double>> triplets = slam_triplets_;
  int previous_block = current_index_;  // where the next edge's tail sits
  int next_block = n;                   // the next free block for a virtual pose
  for (const EdgeInformation* edge : path) {
    auto block_of = [&](const PoseReference& reference) {
      if (reference.kind == PoseReference::Kind::kKeyframe) return reference.index;
      return reference.index == 0 ? previous_block : next_block + reference.index - 1;
    };
    for (const InformationBlock& block : edge->blocks) {
      const int row = block_of(block.row);
      const int col = block_of(block.col);
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) {
          triplets.emplace_back(6 * row + r, 6 * col + c, block.block(r, c));
          if (row != col) triplets.emplace_back(6 * col + c, 6 * row + r, block.block(r, c));
        }
      }
    }
    previous_block = next_block + edge->num_poses() - 1;
    next_block += edge->num_poses();
  }
  Eigen::SparseMatrix<double> information(6 * next_block, 6 * next_block);
  information.setFromTriplets(triplets.begin(), triplets.end());
  return information;
}

StatusOr<PathUncertainty> ReferencePathEvaluator::Evaluate(
    const std::vector<const EdgeInformation*>& path) const {
  SnapshotBuilder builder;
  const int n = snapshot_->num_nodes();
  int num_virtual = 0;
  for (const EdgeInformation* edge : path) num_virtual += edge->num_poses();
  builder.Reserve(n + num_virtual, 0);
  NodeId next_id = std::numeric_limits<NodeId>::min();
  for (int i = 0; i < n; ++i) {
    OASIS_RETURN_IF_ERROR(builder.AddNode(snapshot_->node_id(i), snapshot_->mean(i)));
    next_id = std::max(next_id, snapshot_->node_id(i) + 1);
  }
  NodeId terminating = snapshot_->node_id(current_index_);
  for (const EdgeInformation* edge : path) {
    for (const Pose3& pose : edge->poses) {
      terminating = next_id++;
      OASIS_RETURN_IF_ERROR(builder.AddNode(terminating, pose));
    }
  }
  for (int fixed : snapshot_->fixed_node_indices()) {
    OASIS_RETURN_IF_ERROR(builder.MarkFixed(snapshot_->node_id(fixed)));
  }
  builder.set_has_gauge(true);
  OASIS_RETURN_IF_ERROR(builder.SetInformation(PathInformation(path)));
  OASIS_ASSIGN_OR_RETURN(auto path_snapshot, builder.Build());
  OASIS_ASSIGN_OR_RETURN(const CovarianceRecovery recovery,
                         CovarianceRecovery::Create(std::move(path_snapshot)));
  PathUncertainty result;
  OASIS_ASSIGN_OR_RETURN(result.covariance, recovery.Marginal(terminating));
  result.uncertainty = Utility(result.covariance, criterion_);
  return result;
}

}  // namespace oasis
