#include "oasis/core/snapshot_builder.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace oasis {
namespace {

constexpr double kSymmetryTolerance = 1e-9;
constexpr double kUnitNormTolerance = 1e-6;

// Whether the pair (a_ij, a_ji) of a symmetric matrix agrees to kSymmetryTolerance of the entry
// scale, the larger of |a_ij|, |a_ji| and sqrt(|a_ii a_jj|) (which bounds |a_ij| for a PSD matrix).
bool SymmetricPair(double a_ij, double a_ji, double a_ii, double a_jj) {
  const double scale =
      std::max({std::abs(a_ij), std::abs(a_ji), std::sqrt(std::abs(a_ii) * std::abs(a_jj))});
  return std::abs(a_ij - a_ji) <= kSymmetryTolerance * scale;
}

std::string NodeNotFound(NodeId id) {
  return "node " + std::to_string(id) + " has not been added to the snapshot builder";
}

Status ValidateNode(NodeId id, const Pose3& mean, const NodeMetadata& metadata) {
  std::ostringstream message;
  message << "node " << id << ": ";
  OASIS_RETURN_IF_ERROR(CheckPose(mean, message.str() + "mean", kUnitNormTolerance));
  if (std::isinf(metadata.time)) {
    message << "time must be finite or NaN (unknown), got " << metadata.time;
    return InvalidArgumentError(message.str());
  }
  if (metadata.local_saliency < 0.0 || metadata.local_saliency > 1.0) {
    message << "local saliency must be in [0, 1] or NaN (unknown), got " << metadata.local_saliency;
    return InvalidArgumentError(message.str());
  }
  return Status::Ok();
}

}  // namespace

void SnapshotBuilder::Reserve(int num_nodes, int num_blocks) {
  node_ids_.reserve(num_nodes);
  index_of_.reserve(num_nodes);
  means_.reserve(num_nodes);
  metadata_.reserve(num_nodes);
  is_fixed_.reserve(num_nodes);
  triplets_.reserve(static_cast<size_t>(num_blocks) * 2 * kPoseTangentSize * kPoseTangentSize);
}

Status SnapshotBuilder::AddNode(NodeId id, const Pose3& mean, const NodeMetadata& metadata) {
  if (index_of_.count(id) != 0) {
    return AlreadyExistsError("node " + std::to_string(id) + " was already added");
  }
  OASIS_RETURN_IF_ERROR(ValidateNode(id, mean, metadata));
  index_of_.emplace(id, num_nodes());
  node_ids_.push_back(id);
  means_.emplace_back(mean.translation, mean.rotation.normalized());
  metadata_.push_back(metadata);
  is_fixed_.push_back(false);
  return Status::Ok();
}

StatusOr<int> SnapshotBuilder::FindNode(NodeId id) const {
  const auto it = index_of_.find(id);
  if (it == index_of_.end()) return NotFoundError(NodeNotFound(id));
  return it->second;
}

Status SnapshotBuilder::AddInformationBlock(NodeId i, NodeId j, const Matrix6d& block) {
  OASIS_ASSIGN_OR_RETURN(const int index_i, FindNode(i));
  OASIS_ASSIGN_OR_RETURN(const int index_j, FindNode(j));
  std::ostringstream context;
  context << "information block (" << i << ", " << j << ")";
  if (!block.allFinite()) {
    return InvalidArgumentError(context.str() + " has a non-finite entry");
  }
  const int row = kPoseTangentSize * index_i;
  const int col = kPoseTangentSize * index_j;
  if (index_i == index_j) {
    for (int r = 0; r < kPoseTangentSize; ++r) {
      for (int c = r + 1; c < kPoseTangentSize; ++c) {
        if (!SymmetricPair(block(r, c), block(c, r), block(r, r), block(c, c))) {
          context << " is not symmetric: entry (" << r << ", " << c << ") = " << block(r, c)
                  << " but (" << c << ", " << r << ") = " << block(c, r);
          return InvalidArgumentError(context.str());
        }
      }
    }
    const Matrix6d symmetric = 0.5 * (block + block.transpose());
    for (int c = 0; c < kPoseTangentSize; ++c) {
      for (int r = 0; r < kPoseTangentSize; ++r) {
        triplets_.emplace_back(row + r, col + c, symmetric(r, c));
      }
    }
    return Status::Ok();
  }
  for (int c = 0; c < kPoseTangentSize; ++c) {
    for (int r = 0; r < kPoseTangentSize; ++r) {
      triplets_.emplace_back(row + r, col + c, block(r, c));
      triplets_.emplace_back(col + c, row + r, block(r, c));
    }
  }
  return Status::Ok();
}

Status SnapshotBuilder::SetInformation(const Eigen::SparseMatrix<double>& information) {
  const int dimension = kPoseTangentSize * num_nodes();
  if (information.rows() != dimension || information.cols() != dimension) {
    std::ostringstream message;
    message << "information is " << information.rows() << " x " << information.cols()
            << ", expected " << dimension << " x " << dimension << " (6 per node, " << num_nodes()
            << " nodes added)";
    return InvalidArgumentError(message.str());
  }
  const auto entry = [this](int row, int col) {
    std::ostringstream name;
    name << "information entry (" << row << ", " << col << ") of nodes ("
         << node_ids_[row / kPoseTangentSize] << ", " << node_ids_[col / kPoseTangentSize] << ")";
    return name.str();
  };
  Eigen::SparseMatrix<double> lambda = information;
  lambda.makeCompressed();
  for (int col = 0; col < dimension; ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(lambda, col); it; ++it) {
      if (!std::isfinite(it.value())) {
        std::ostringstream message;
        message << entry(it.row(), col) << " is not finite: " << it.value();
        return InvalidArgumentError(message.str());
      }
    }
  }
  const Eigen::SparseMatrix<double> transpose = lambda.transpose();
  const Eigen::SparseMatrix<double> asymmetry = lambda - transpose;
  const Eigen::VectorXd diagonal = lambda.diagonal();
  for (int col = 0; col < dimension; ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(asymmetry, col); it; ++it) {
      if (it.value() == 0.0) continue;
      const int row = it.row();
      const double a_rc = lambda.coeff(row, col), a_cr = lambda.coeff(col, row);
      if (!SymmetricPair(a_rc, a_cr, diagonal(row), diagonal(col))) {
        std::ostringstream message;
        message << "information is not symmetric: " << entry(row, col) << " = " << a_rc << " but ("
                << col << ", " << row << ") = " << a_cr;
        return InvalidArgumentError(message.str());
      }
    }
  }
  whole_information_ = 0.5 * (lambda + transpose);
  return Status::Ok();
}

Status SnapshotBuilder::MarkFixed(NodeId id) {
  OASIS_ASSIGN_OR_RETURN(const int index, FindNode(id));
  is_fixed_[index] = true;
  return Status::Ok();
}

StatusOr<std::shared_ptr<const InformationSnapshot>> SnapshotBuilder::Build() const {
  if (node_ids_.empty()) {
    return FailedPreconditionError("cannot build an information snapshot without nodes");
  }
  const int dimension = kPoseTangentSize * num_nodes();
  if (whole_information_.has_value() && whole_information_->rows() != dimension) {
    std::ostringstream message;
    message << "SetInformation was given a " << whole_information_->rows() << " x "
            << whole_information_->cols() << " matrix but there are now " << num_nodes()
            << " nodes (" << dimension << " x " << dimension
            << "): add every node before SetInformation";
    return InvalidArgumentError(message.str());
  }

  std::shared_ptr<InformationSnapshot> snapshot(new InformationSnapshot());
  snapshot->revision_ = revision_;
  snapshot->node_ids_ = node_ids_;
  snapshot->index_of_ = index_of_;
  snapshot->means_ = means_;
  snapshot->metadata_ = metadata_;
  snapshot->is_fixed_ = is_fixed_;
  for (int i = 0; i < num_nodes(); ++i) {
    if (is_fixed_[i]) snapshot->fixed_node_indices_.push_back(i);
  }
  snapshot->has_gauge_ = has_gauge_ || !snapshot->fixed_node_indices_.empty();

  Eigen::SparseMatrix<double>& lambda = snapshot->information_;
  lambda.resize(dimension, dimension);
  lambda.setFromTriplets(triplets_.begin(), triplets_.end());  // sums repeated entries
  if (whole_information_.has_value()) lambda += *whole_information_;
  lambda.makeCompressed();
  if (!Eigen::Map<const Eigen::VectorXd>(lambda.valuePtr(), lambda.nonZeros()).allFinite()) {
    return InvalidArgumentError("information has an entry that overflowed to infinity");
  }
  return std::shared_ptr<const InformationSnapshot>(std::move(snapshot));
}

}  // namespace oasis
