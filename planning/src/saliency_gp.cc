#include "oasis/planning/saliency_gp.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "saliency_gp_internal.h"

namespace oasis {

using saliency_internal::CovarianceFactor;
using saliency_internal::Index;
using saliency_internal::Kernel;
using saliency_internal::kLogTwoPi;
using saliency_internal::NeighbourGrid;

namespace {

// Right-hand sides per shared forward substitution in PredictBatch: large enough that each
// supernode's block of L is read once for many queries, small enough that the union of their
// paths stays close to each path.
constexpr int kBatchSize = 16;

// Queries whose neighbours PredictBatch holds at once (bounding its memory), sorted for sharing.
constexpr size_t kWindowSize = 1024;

Kernel KernelOf(const SaliencyGpOptions& options) {
  return Kernel{options.kernel_form, options.length_scale, options.signal_variance};
}

std::string Format(const Eigen::Vector3d& v) {
  std::ostringstream text;
  text << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return text.str();
}

}  // namespace

struct SaliencyGp::Model {
  int num_points = 0;
  double prior_mean = 0.0;
  double log_marginal_likelihood = 0.0;
  Eigen::AlignedBox3d box;  // of the scaled training points
  NeighbourGrid grid;       // cell size l over the scaled training points
  // In grid order (grid.order()[g] is the training index of entry g):
  std::vector<Eigen::Vector3d> points;       // scaled positions u
  std::vector<double> alpha;                 // α = C⁻¹ (y − m)
  std::vector<Index> column;                 // column of L
  std::unique_ptr<CovarianceFactor> factor;  // null without training points
};

SaliencyGp::SaliencyGp() : SaliencyGp(SaliencyGpOptions()) {}

SaliencyGp::SaliencyGp(const SaliencyGpOptions& options) : options_(options), metric_(options) {}

StatusOr<SaliencyGp> SaliencyGp::Create(const SaliencyGpOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  return SaliencyGp(options);
}

Status SaliencyGp::Train(const std::vector<Eigen::Vector3d>& positions,
                         const std::vector<double>& saliency) {
  OASIS_ASSIGN_OR_RETURN(const std::vector<Eigen::Vector3d> points,
                         saliency_internal::ScaleTrainingData(
                             metric_, options_, options_.length_scale, positions, saliency));
  const int n = static_cast<int>(points.size());
  auto model = std::make_shared<Model>();
  model->num_points = n;
  model->prior_mean = saliency_internal::PriorMeanOf(options_, saliency);
  if (n > 0) {
    for (const Eigen::Vector3d& u : points) model->box.extend(u);
    model->grid = NeighbourGrid(points, options_.length_scale);
    OASIS_ASSIGN_OR_RETURN(
        model->factor,
        CovarianceFactor::Create(points, model->grid, KernelOf(options_), options_.noise_variance));
    Eigen::VectorXd residual(n);
    for (int i = 0; i < n; ++i) residual[i] = saliency[i] - model->prior_mean;
    Eigen::VectorXd alpha;
    OASIS_RETURN_IF_ERROR(model->factor->Solve(residual, &alpha));
    model->log_marginal_likelihood =
        -0.5 * residual.dot(alpha) - 0.5 * model->factor->LogDeterminant() - 0.5 * n * kLogTwoPi;

    const std::vector<int>& order = model->grid.order();
    model->points.reserve(n);
    model->alpha.reserve(n);
    model->column.reserve(n);
    for (int i : order) {
      model->points.push_back(points[i]);
      model->alpha.push_back(alpha[i]);
      model->column.push_back(model->factor->ColumnOf(i));
    }
  }
  model_ = std::move(model);
  return Status::Ok();
}

namespace {

std::vector<CovarianceFactor::Entry>& ThreadEntries() {
  thread_local std::vector<CovarianceFactor::Entry> entries;
  return entries;
}

// The training points in the kernel's support around u: sets *entries to their (column of i,
// k(u, u_i)) and returns Σ k(u, u_i) α_i.
template <typename ModelT>
double GatherNeighbours(const ModelT& model, const Kernel& kernel, const Eigen::Vector3d& u,
                        std::vector<CovarianceFactor::Entry>* entries) {
  // Every point of the support is within √3 l (the product form's box corner).
  constexpr double kSqrt3 = 1.7320508075688772935274463415059;
  entries->clear();
  double correlation = 0.0;
  if (model.num_points == 0 || model.box.exteriorDistance(u) >= kSqrt3 * kernel.length_scale) {
    return correlation;
  }
  model.grid.ForEachNearbyRange(u, [&](int begin, int end) {
    for (int g = begin; g < end; ++g) {
      const double k = kernel(model.points[g] - u);
      if (k == 0.0) continue;
      correlation += k * model.alpha[g];
      entries->push_back({model.column[g], 0, k});
    }
  });
  return correlation;
}

// The prediction at scaled position u of a trained model.
template <typename ModelT>
SaliencyPrediction PredictScaled(const ModelT& model, const Kernel& kernel,
                                 const Eigen::Vector3d& u) {
  std::vector<CovarianceFactor::Entry>& entries = ThreadEntries();
  const double correlation = GatherNeighbours(model, kernel, u, &entries);
  if (entries.empty()) return {model.prior_mean, kernel.signal_variance};
  double explained = 0.0;
  model.factor->AddForwardSolveSquaredNorms(entries, 1, &explained);
  return {model.prior_mean + correlation, std::max(0.0, kernel.signal_variance - explained)};
}

}  // namespace

StatusOr<SaliencyPrediction> SaliencyGp::Predict(const Eigen::Vector3d& position) const {
  if (model_ == nullptr) return FailedPreconditionError("SaliencyGp::Predict before Train");
  if (!position.allFinite()) {
    return InvalidArgumentError("position " + Format(position) + " is not finite");
  }
  return PredictScaled(*model_, KernelOf(options_), metric_.ToScaled(position));
}

Status SaliencyGp::PredictBatch(const std::vector<Eigen::Vector3d>& positions,
                                std::vector<SaliencyPrediction>* predictions) const {
  if (predictions == nullptr) return InvalidArgumentError("predictions is null");
  if (model_ == nullptr) return FailedPreconditionError("SaliencyGp::PredictBatch before Train");
  for (size_t q = 0; q < positions.size(); ++q) {
    if (!positions[q].allFinite()) {
      std::ostringstream message;
      message << "positions[" << q << "] = " << Format(positions[q]) << " is not finite";
      return InvalidArgumentError(message.str());
    }
  }
  const Kernel kernel = KernelOf(options_);
  predictions->assign(positions.size(), {model_->prior_mean, kernel.signal_variance});
  if (model_->num_points == 0) return Status::Ok();
  const CovarianceFactor& factor = *model_->factor;
  if (factor.nonzeros() < options_.batch_sharing_min_nonzeros) {
    for (size_t q = 0; q < positions.size(); ++q) {
      (*predictions)[q] = PredictScaled(*model_, kernel, metric_.ToScaled(positions[q]));
    }
    return Status::Ok();
  }
  std::vector<CovarianceFactor::Entry>& gathered = ThreadEntries();
  std::vector<CovarianceFactor::Entry> entries, chunk;
  std::vector<size_t> begin;
  std::vector<std::pair<Index, size_t>> by_subtree;  // (lowest supernode reached, query)
  double explained[kBatchSize];
  for (size_t window = 0; window < positions.size(); window += kWindowSize) {
    const size_t window_end = std::min(positions.size(), window + kWindowSize);
    // The window's queries: means, and neighbours in entries[begin[q − window] ..].
    entries.clear();
    begin.assign(window_end - window + 1, 0);
    by_subtree.clear();
    for (size_t q = window; q < window_end; ++q) {
      (*predictions)[q].mean +=
          GatherNeighbours(*model_, kernel, metric_.ToScaled(positions[q]), &gathered);
      if (!gathered.empty()) {
        Index lowest = factor.num_supernodes();
        for (const CovarianceFactor::Entry& entry : gathered) {
          lowest = std::min(lowest, factor.SupernodeOf(entry.column));
        }
        by_subtree.emplace_back(lowest, q);
        entries.insert(entries.end(), gathered.begin(), gathered.end());
      }
      begin[q - window + 1] = entries.size();
    }
    // Supernodes are in postorder, so queries below the same subtree sort together and share
    // most of their paths to the root: solve them kBatchSize at a time.
    std::stable_sort(by_subtree.begin(), by_subtree.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (size_t first = 0; first < by_subtree.size(); first += kBatchSize) {
      const int num_rhs = static_cast<int>(std::min<size_t>(kBatchSize, by_subtree.size() - first));
      chunk.clear();
      for (int r = 0; r < num_rhs; ++r) {
        const size_t q = by_subtree[first + r].second - window;
        for (size_t e = begin[q]; e < begin[q + 1]; ++e) {
          chunk.push_back({entries[e].column, r, entries[e].value});
        }
      }
      std::fill(explained, explained + num_rhs, 0.0);
      factor.AddForwardSolveSquaredNorms(chunk, num_rhs, explained);
      for (int r = 0; r < num_rhs; ++r) {
        (*predictions)[by_subtree[first + r].second].variance =
            std::max(0.0, kernel.signal_variance - explained[r]);
      }
    }
  }
  return Status::Ok();
}

double SaliencyGp::LogMarginalLikelihood() const {
  return model_ == nullptr ? 0.0 : model_->log_marginal_likelihood;
}

int SaliencyGp::num_training_points() const { return model_ == nullptr ? 0 : model_->num_points; }

double SaliencyGp::prior_mean() const {
  return model_ == nullptr ? options_.constant_prior_mean : model_->prior_mean;
}

std::int64_t SaliencyGp::factor_nonzeros() const {
  return model_ == nullptr || model_->factor == nullptr ? 0 : model_->factor->nonzeros();
}

}  // namespace oasis
