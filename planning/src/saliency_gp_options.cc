// SaliencyGpOptions, the survey metric, the kernel, and the checks of training data.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

#include "oasis/base/enum_text.h"
#include "oasis/planning/saliency_gp.h"
#include "saliency_gp_internal.h"

namespace oasis {

using saliency_internal::Kernel;

namespace {
constexpr EnumName<PriorMean> kPriorMeanNames[] = {{PriorMean::kConstant, "constant"},
                                                   {PriorMean::kTrainingMean, "training_mean"}};
constexpr EnumName<KernelForm> kKernelFormNames[] = {{KernelForm::kIsotropic, "isotropic"},
                                                     {KernelForm::kProduct, "product"}};
constexpr EnumName<SurveyPlane> kSurveyPlaneNames[] = {
    {SurveyPlane::kHorizontal, "horizontal"},
    {SurveyPlane::kVertical, "vertical"},
    {SurveyPlane::kVerticalLanes, "vertical_lanes"}};
}  // namespace

const char* ToString(PriorMean prior_mean) { return NameOf(kPriorMeanNames, prior_mean); }
StatusOr<PriorMean> ParsePriorMean(std::string_view text) {
  return ParseEnum(kPriorMeanNames, text, "prior mean");
}
const char* ToString(KernelForm kernel_form) { return NameOf(kKernelFormNames, kernel_form); }
StatusOr<KernelForm> ParseKernelForm(std::string_view text) {
  return ParseEnum(kKernelFormNames, text, "kernel form");
}
const char* ToString(SurveyPlane survey_plane) { return NameOf(kSurveyPlaneNames, survey_plane); }
StatusOr<SurveyPlane> ParseSurveyPlane(std::string_view text) {
  return ParseEnum(kSurveyPlaneNames, text, "survey plane");
}

namespace {

bool IsPositiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

std::string Format(const Eigen::Vector3d& v) {
  std::ostringstream text;
  text << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return text.str();
}

}  // namespace

Status SaliencyGpOptions::Validate() const {
  std::ostringstream message;
  message << "SaliencyGpOptions.";
  const auto positive = [&](const char* name, double value) {
    if (IsPositiveFinite(value)) return true;
    message << name << " must be finite and > 0, got " << value;
    return false;
  };
  if (!positive("length_scale", length_scale) || !positive("signal_variance", signal_variance) ||
      !positive("noise_variance", noise_variance) ||
      !positive("keyframe_spacing", keyframe_spacing) ||
      !positive("trackline_spacing", trackline_spacing) ||
      !positive("cross_track_length_ratio", cross_track_length_ratio)) {
    return InvalidArgumentError(message.str());
  }
  if (kernel_form != KernelForm::kIsotropic && kernel_form != KernelForm::kProduct) {
    message << "kernel_form is not a KernelForm, got " << static_cast<int>(kernel_form);
  } else if (!survey_origin.allFinite()) {
    message << "survey_origin must be finite, got " << Format(survey_origin);
  } else if (!std::isfinite(survey_heading)) {
    message << "survey_heading must be finite, got " << survey_heading;
  } else if (survey_plane != SurveyPlane::kHorizontal && survey_plane != SurveyPlane::kVertical &&
             survey_plane != SurveyPlane::kVerticalLanes) {
    message << "survey_plane is not a SurveyPlane, got " << static_cast<int>(survey_plane);
  } else if (prior_mean != PriorMean::kConstant && prior_mean != PriorMean::kTrainingMean) {
    message << "prior_mean is not a PriorMean, got " << static_cast<int>(prior_mean);
  } else if (!(constant_prior_mean >= 0.0 && constant_prior_mean <= 1.0)) {
    message << "constant_prior_mean must be in [0, 1], got " << constant_prior_mean;
  } else if (batch_sharing_min_nonzeros < 0) {
    message << "batch_sharing_min_nonzeros must be >= 0, got " << batch_sharing_min_nonzeros;
  } else {
    return Status::Ok();
  }
  return InvalidArgumentError(message.str());
}

SurveyMetric::SurveyMetric(const SaliencyGpOptions& options) : origin_(options.survey_origin) {
  const double c = std::cos(options.survey_heading);
  const double s = std::sin(options.survey_heading);
  const Eigen::Vector3d along(c, s, 0.0);
  if (options.survey_plane == SurveyPlane::kVertical) {
    R_w_s_.col(0) = along;
    R_w_s_.col(1) = Eigen::Vector3d::UnitZ();
    R_w_s_.col(2) = Eigen::Vector3d(s, -c, 0.0);
  } else if (options.survey_plane == SurveyPlane::kVerticalLanes) {
    R_w_s_.col(0) = -Eigen::Vector3d::UnitZ();
    R_w_s_.col(1) = along;
    R_w_s_.col(2) = Eigen::Vector3d(s, -c, 0.0);
  } else {
    R_w_s_.col(0) = along;
    R_w_s_.col(1) = Eigen::Vector3d(-s, c, 0.0);
    R_w_s_.col(2) = Eigen::Vector3d::UnitZ();
  }
  const Eigen::Vector3d scale(1.0 / options.keyframe_spacing,
                              1.0 / (options.cross_track_length_ratio * options.trackline_spacing),
                              1.0);
  scaled_from_world_ = scale.asDiagonal() * R_w_s_.transpose();
}

Eigen::Vector3d SurveyMetric::ToSurveyFrame(const Eigen::Vector3d& position) const {
  return R_w_s_.transpose() * (position - origin_);
}

Eigen::Vector3d SurveyMetric::ToScaled(const Eigen::Vector3d& position) const {
  return scaled_from_world_ * (position - origin_);
}

double SurveyMetric::Distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return (scaled_from_world_ * (a - b)).norm();
}

int RelativeVarianceClass(double relative_variance, int classes) {
  const double r = std::isnan(relative_variance) ? 1.0 : std::clamp(relative_variance, 0.0, 1.0);
  return std::min(static_cast<int>(r * classes), classes - 1);
}

double MelkumyanRamosCovariance(double distance, double length_scale, double signal_variance) {
  return saliency_internal::Covariance(distance, length_scale, signal_variance);
}

double SaliencyCovariance(const SaliencyGpOptions& options, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b) {
  const SurveyMetric metric(options);
  const Kernel kernel{options.kernel_form, options.length_scale, options.signal_variance};
  return kernel(metric.ToScaled(a) - metric.ToScaled(b));
}

namespace saliency_internal {

StatusOr<std::vector<Eigen::Vector3d>> ScaleTrainingData(
    const SurveyMetric& metric, const SaliencyGpOptions& options, double min_cell_size,
    const std::vector<Eigen::Vector3d>& positions, const std::vector<double>& saliency) {
  if (positions.size() != saliency.size()) {
    std::ostringstream message;
    message << "positions has " << positions.size() << " entries but saliency has "
            << saliency.size();
    return InvalidArgumentError(message.str());
  }
  const size_t n = positions.size();
  std::vector<Eigen::Vector3d> points(n);
  for (size_t i = 0; i < n; ++i) {
    std::ostringstream message;
    if (std::isnan(saliency[i]) || saliency[i] < 0.0 || saliency[i] > 1.0) {
      message << "saliency[" << i << "] = " << saliency[i] << " is not in [0, 1]";
      return InvalidArgumentError(message.str());
    }
    if (!positions[i].allFinite()) {
      message << "positions[" << i << "] = " << Format(positions[i]) << " is not finite";
      return InvalidArgumentError(message.str());
    }
    points[i] = metric.ToScaled(positions[i]);
    if (!(points[i].cwiseAbs().maxCoeff() / min_cell_size < kMaxCellCoordinate)) {
      message << "positions[" << i << "] = " << Format(positions[i])
              << " is too far from the survey origin " << Format(options.survey_origin);
      return InvalidArgumentError(message.str());
    }
  }
  return points;
}

double PriorMeanOf(const SaliencyGpOptions& options, const std::vector<double>& saliency) {
  if (options.prior_mean == PriorMean::kConstant || saliency.empty()) {
    return options.constant_prior_mean;
  }
  return std::accumulate(saliency.begin(), saliency.end(), 0.0) / saliency.size();
}

}  // namespace saliency_internal

}  // namespace oasis
