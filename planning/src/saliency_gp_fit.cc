#include "oasis/planning/saliency_gp_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "oasis/planning/nelder_mead.h"
#include "saliency_gp_internal.h"

namespace oasis {

using saliency_internal::CovarianceFactor;
using saliency_internal::Kernel;
using saliency_internal::kLogTwoPi;
using saliency_internal::NeighbourGrid;

Status SaliencyGpFitOptions::Validate() const {
  std::ostringstream message;
  message << "SaliencyGpFitOptions.";
  const auto bounds = [&](const char* min_name, double min, const char* max_name, double max) {
    if (!(std::isfinite(min) && min > 0.0)) {
      message << min_name << " must be finite and > 0, got " << min;
    } else if (!(std::isfinite(max) && max >= min)) {
      message << max_name << " must be finite and >= " << min_name << " (" << min << "), got "
              << max;
    } else {
      return true;
    }
    return false;
  };
  if (!bounds("min_length_scale", min_length_scale, "max_length_scale", max_length_scale) ||
      !bounds("min_signal_variance", min_signal_variance, "max_signal_variance",
              max_signal_variance) ||
      !bounds("min_noise_variance", min_noise_variance, "max_noise_variance", max_noise_variance)) {
    return InvalidArgumentError(message.str());
  }
  if (grid_size < 2 || grid_size > 50) {
    message << "grid_size must be in [2, 50], got " << grid_size;
  } else if (max_refinement_evaluations < 0 || max_refinement_evaluations > 10000) {
    message << "max_refinement_evaluations must be in [0, 10000], got "
            << max_refinement_evaluations;
  } else if (!(tolerance > 0.0 && tolerance <= 1.0)) {
    message << "tolerance must be in (0, 1], got " << tolerance;
  } else {
    return Status::Ok();
  }
  return InvalidArgumentError(message.str());
}

std::string SaliencyGpFitSummary::ToString() const {
  char line[160];
  std::snprintf(line, sizeof(line), "log p %.6g -> %.6g in %d evaluations",
                start_log_marginal_likelihood, log_marginal_likelihood, num_evaluations);
  return line;
}

namespace {

// Search coordinates θ = (log l, log r, log l_c), r = σn²/σ0 and l_c = ρ l the support across
// tracklines, in a box.
constexpr int kDimensions = 3;
using Theta = std::array<double, kDimensions>;

struct Evaluation {
  double log_marginal_likelihood = -HUGE_VAL;
  double length_scale = 0.0;
  double cross_track_length_ratio = 1.0;  // ρ = l_c / l
  double signal_variance = 0.0;
  double noise_variance = 0.0;
};

// The profiled log marginal likelihood max_σ0 log p(y | l, ρ, σ0, r σ0) over the bounds. `points`
// are scaled with ρ = 1; an evaluation at ρ divides their cross-track coordinate by it.
class ProfiledLikelihood {
 public:
  // l is searched in [fit.min_length_scale, fit.max_length_scale], l_c in [fit.min_length_scale,
  // max_cross_track_length].
  ProfiledLikelihood(const std::vector<Eigen::Vector3d>& points, Eigen::VectorXd residual,
                     KernelForm kernel_form, const SaliencyGpFitOptions& fit,
                     double max_cross_track_length)
      : points_(points),
        residual_(std::move(residual)),
        kernel_form_(kernel_form),
        fit_(fit),
        max_cross_track_length_(max_cross_track_length) {
    lower_ = {std::log(fit.min_length_scale),
              std::log(fit.min_noise_variance / fit.max_signal_variance),
              std::log(fit.min_length_scale)};
    upper_ = {std::log(fit.max_length_scale),
              std::log(fit.max_noise_variance / fit.min_signal_variance),
              std::log(max_cross_track_length)};
  }

  const Theta& lower() const { return lower_; }
  const Theta& upper() const { return upper_; }
  int num_evaluations() const { return num_evaluations_; }

  Theta Clamp(Theta theta) const {
    for (int d = 0; d < kDimensions; ++d) {
      theta[d] = std::min(std::max(theta[d], lower_[d]), upper_[d]);
    }
    return theta;
  }

  // The profiled maximum at θ (inside the box: Clamp it first).
  StatusOr<Evaluation> Evaluate(const Theta& theta) {
    const double length_scale =
        std::min(std::max(std::exp(theta[0]), fit_.min_length_scale), fit_.max_length_scale);
    const double cross_track_length =
        std::min(std::max(std::exp(theta[2]), fit_.min_length_scale), max_cross_track_length_);
    return Evaluate(length_scale, cross_track_length / length_scale, std::exp(theta[1]),
                    /*signal_variance=*/0.0);
  }

  // log p at l, ρ, r and σ0 = signal_variance, or at the best σ0 within the bounds if that is 0.
  // An indefinite C (possible with KernelForm::kIsotropic) gives log p = −∞, not an error.
  StatusOr<Evaluation> Evaluate(double length_scale, double cross_track_length_ratio, double ratio,
                                double signal_variance) {
    ++num_evaluations_;
    Evaluation evaluation;
    std::vector<Eigen::Vector3d> points = points_;
    for (Eigen::Vector3d& u : points) u.y() /= cross_track_length_ratio;
    const NeighbourGrid grid(points, length_scale);
    bool not_positive_definite = false;
    StatusOr<std::unique_ptr<CovarianceFactor>> factor = CovarianceFactor::Create(
        points, grid, Kernel{kernel_form_, length_scale, 1.0}, ratio, &not_positive_definite);
    if (not_positive_definite) return evaluation;
    if (!factor.ok()) return factor.status();
    Eigen::VectorXd solution;
    OASIS_RETURN_IF_ERROR((*factor)->Solve(residual_, &solution));
    const double n = static_cast<double>(residual_.size());
    const double q = residual_.dot(solution);
    const bool profiled = signal_variance <= 0.0;
    if (profiled) {
      // σ0 ∈ [min σ0, max σ0] and r σ0 ∈ [min σn², max σn²].
      const double low = std::max(fit_.min_signal_variance, fit_.min_noise_variance / ratio);
      const double high = std::min(fit_.max_signal_variance, fit_.max_noise_variance / ratio);
      signal_variance = std::min(std::max(q / n, low), high);
    }
    evaluation.length_scale = length_scale;
    evaluation.cross_track_length_ratio = cross_track_length_ratio;
    evaluation.signal_variance = signal_variance;
    evaluation.noise_variance = ratio * signal_variance;
    if (profiled) {  // rounding must not leave the bounds
      evaluation.noise_variance = std::min(
          std::max(evaluation.noise_variance, fit_.min_noise_variance), fit_.max_noise_variance);
    }
    evaluation.log_marginal_likelihood = -0.5 * q / signal_variance -
                                         0.5 * (*factor)->LogDeterminant() -
                                         0.5 * n * std::log(signal_variance) - 0.5 * n * kLogTwoPi;
    return evaluation;
  }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  const Eigen::VectorXd residual_;
  const KernelForm kernel_form_;
  const SaliencyGpFitOptions& fit_;
  const double max_cross_track_length_;
  Theta lower_, upper_;
  int num_evaluations_ = 0;
};

}  // namespace

StatusOr<SaliencyGpOptions> FitSaliencyGpHyperparameters(
    const SaliencyGpOptions& start, const std::vector<Eigen::Vector3d>& positions,
    const std::vector<double>& saliency, const SaliencyGpFitOptions& fit,
    SaliencyGpFitSummary* summary) {
  OASIS_RETURN_IF_ERROR(fit.Validate());
  OASIS_RETURN_IF_ERROR(start.Validate());
  SaliencyGpOptions isotropic = start;  // the points are scaled with ρ = 1
  isotropic.cross_track_length_ratio = 1.0;
  const SurveyMetric metric(isotropic);
  OASIS_ASSIGN_OR_RETURN(
      const std::vector<Eigen::Vector3d> points,
      saliency_internal::ScaleTrainingData(
          metric, start, std::min(start.length_scale, fit.min_length_scale), positions, saliency));
  const int n = static_cast<int>(points.size());
  if (n == 0) return InvalidArgumentError("no training points to fit the saliency GP to");
  const double prior_mean = saliency_internal::PriorMeanOf(start, saliency);
  Eigen::VectorXd residual(n);
  for (int i = 0; i < n; ++i) residual[i] = saliency[i] - prior_mean;

  double max_cross_track_length = fit.max_length_scale;
  if (fit.cap_length_scale_by_cross_track_span) {
    double low = points[0].y(), high = points[0].y();
    for (const Eigen::Vector3d& u : points) {
      low = std::min(low, u.y());
      high = std::max(high, u.y());
    }
    max_cross_track_length =
        std::clamp(2.0 + (high - low), fit.min_length_scale, fit.max_length_scale);
  }
  ProfiledLikelihood objective(points, std::move(residual), start.kernel_form, fit,
                               max_cross_track_length);
  OASIS_ASSIGN_OR_RETURN(
      const Evaluation start_evaluation,
      objective.Evaluate(start.length_scale, start.cross_track_length_ratio,
                         start.noise_variance / start.signal_variance, start.signal_variance));
  Evaluation best;
  const auto consider = [&](const Theta& theta) -> StatusOr<double> {
    OASIS_ASSIGN_OR_RETURN(const Evaluation evaluation, objective.Evaluate(theta));
    if (evaluation.log_marginal_likelihood > best.log_marginal_likelihood) best = evaluation;
    return -evaluation.log_marginal_likelihood;  // the refinement minimizes
  };

  // The start, clamped, then the grid. A dimension with equal bounds has one grid point.
  const Theta start_theta = objective.Clamp(
      {std::log(start.length_scale), std::log(start.noise_variance / start.signal_variance),
       std::log(start.cross_track_length_ratio * start.length_scale)});
  OASIS_ASSIGN_OR_RETURN(double start_cost, consider(start_theta));
  Theta step{0.0, 0.0, 0.0};
  for (int d = 0; d < kDimensions; ++d) {
    const double range = objective.upper()[d] - objective.lower()[d];
    if (range > 0.0) step[d] = range / (fit.grid_size - 1);
  }
  // The grid, all dimensions at once (a fixed one has a single point).
  std::array<int, kDimensions> count;
  for (int d = 0; d < kDimensions; ++d) count[d] = step[d] > 0.0 ? fit.grid_size : 1;
  Theta best_theta = start_theta;
  double best_cost = start_cost;
  for (int i = 0; i < count[0]; ++i) {
    for (int j = 0; j < count[1]; ++j) {
      for (int k = 0; k < count[2]; ++k) {
        const Theta theta = objective.Clamp({objective.lower()[0] + i * step[0],
                                             objective.lower()[1] + j * step[1],
                                             objective.lower()[2] + k * step[2]});
        OASIS_ASSIGN_OR_RETURN(const double cost, consider(theta));
        if (cost < best_cost) {
          best_cost = cost;
          best_theta = theta;
        }
      }
    }
  }

  // Nelder–Mead from the best grid point, edges of one grid step (pointing inwards at an upper
  // bound), vertices clamped to the box; `consider` keeps the best evaluation.
  const auto to_vector = [](const Theta& theta) { return Eigen::Vector3d(theta[0], theta[1], theta[2]); };
  NelderMeadOptions refinement;
  refinement.max_evaluations = fit.max_refinement_evaluations;
  refinement.tolerance = fit.tolerance;
  OASIS_RETURN_IF_ERROR(
      MinimizeNelderMead(
          [&](const Eigen::VectorXd& x) { return consider({x[0], x[1], x[2]}); },
          to_vector(best_theta), best_cost, to_vector(step), to_vector(objective.lower()),
          to_vector(objective.upper()), refinement)
          .status());

  if (!(best.log_marginal_likelihood > -HUGE_VAL)) {
    return NumericalFailureError(
        "no hyper-parameters within the bounds make the saliency covariance positive definite "
        "(kernel_form " +
        std::string(ToString(start.kernel_form)) + ")");
  }
  SaliencyGpOptions result = start;
  result.length_scale = best.length_scale;
  result.cross_track_length_ratio = best.cross_track_length_ratio;
  result.signal_variance = best.signal_variance;
  result.noise_variance = best.noise_variance;
  if (summary != nullptr) {
    summary->start_log_marginal_likelihood = start_evaluation.log_marginal_likelihood;
    summary->log_marginal_likelihood = best.log_marginal_likelihood;
    summary->num_evaluations = objective.num_evaluations();
  }
  return result;
}

}  // namespace oasis
