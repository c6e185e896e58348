#include "oasis/rendered_survey/rendered_imagery.h"

#include <chrono>

namespace oasis::rendered_survey {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

survey::KeyframeRegistration ToKeyframeRegistration(const imagery::TwoViewRegistration& registration) {
  survey::KeyframeRegistration result;
  result.success = registration.success;
  result.reason = registration.reason;
  result.inliers = registration.inliers;
  if (result.success && !registration.pose_found) {
    result.success = false;
    result.reason = "no pose: no decomposition of the homography keeps the surface in front of both cameras "
                    "with parallax";
  }
  result.measurement.azimuth = registration.azimuth;
  result.measurement.elevation = registration.elevation;
  result.measurement.R_ca_cb = registration.R_ca_cb;
  return result;
}

RenderedImagery::RenderedImagery(std::shared_ptr<const SurveyRenderer> renderer, unsigned seed,
                                 RenderedImageryOptions options)
    : renderer_(std::move(renderer)), seed_(seed), options_(options), vocabulary_(options.saliency) {}

StatusOr<double> RenderedImagery::Capture(NodeId id, const Pose3& T_w_v) {
  if (options_.registration_features < 8) {
    return InvalidArgumentError("RenderedImageryOptions.registration_features must be >= 8, got " +
                                std::to_string(options_.registration_features));
  }
  if (id != static_cast<NodeId>(features_.size())) {
    return InvalidArgumentError("keyframe " + std::to_string(id) + " captured out of order (expected " +
                                std::to_string(features_.size()) + ")");
  }
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t image_seed = (static_cast<std::uint64_t>(seed_) << 32) ^ static_cast<std::uint64_t>(id);
  const cv::Mat image = renderer_->Render(T_w_v, image_seed);
  OASIS_ASSIGN_OR_RETURN(const imagery::ImageSaliency saliency, vocabulary_.Add(image));
  OASIS_ASSIGN_OR_RETURN(imagery::ImageFeatures features,
                         imagery::DetectFeatures(image, options_.registration_features, /*subpixel=*/true));
  features_.push_back(std::move(features));
  ++timings_.images;
  timings_.capture_seconds += SecondsSince(start);
  return saliency.local;
}

StatusOr<survey::KeyframeRegistration> RenderedImagery::Register(NodeId target, NodeId current) {
  const NodeId captured = static_cast<NodeId>(features_.size());
  for (const NodeId id : {target, current}) {
    if (id < 0 || id >= captured) {
      return InvalidArgumentError("keyframe " + std::to_string(id) + " has no image (" + std::to_string(captured) +
                                  " captured)");
    }
  }
  const auto start = std::chrono::steady_clock::now();
  OASIS_ASSIGN_OR_RETURN(const imagery::TwoViewRegistration registration,
                         imagery::RegisterFeatures(features_[target], features_[current],
                                                   renderer_->intrinsics(), options_.registration));
  ++timings_.registrations;
  timings_.registration_seconds += SecondsSince(start);
  return ToKeyframeRegistration(registration);
}

}  // namespace oasis::rendered_survey
