// RenderedImagery: a survey's KeyframeImagery from rendered images (oasis_compare
// --imagery=rendered). Each keyframe's image is rendered from its true pose (SurveyRenderer); its
// local saliency S_L comes from the run's online ORB vocabulary (imagery::SaliencyVocabulary) and
// its ORB features (refined to sub-pixel corners) are kept, so a registration is a calibrated two-view registration
// (imagery::RegisterFeatures) of the two keyframes' features — by default the homography model,
// the surface being a plane. It succeeds with enough inliers and a decomposition found.
#pragma once

#include <memory>
#include <vector>

#include "oasis/imagery/image_saliency.h"
#include "oasis/imagery/two_view_registration.h"
#include "oasis/rendered_survey/survey_renderer.h"
#include "oasis/survey/keyframe_imagery.h"

namespace oasis::rendered_survey {

struct RenderedImageryOptions {
  imagery::SaliencyOptions saliency;
  imagery::RegistrationOptions registration = DefaultRegistration();
  int registration_features = 1000;  // ORB features kept per image, ≥ 8 (RenderedImagery checks)
  // Our choice for 320 × 240 survey images of a planar surface: the homography model, a 1 px
  // RANSAC threshold and 60 inliers (bench_imagery: with 40–60 inliers the median bearing error
  // was 2.6°, with 60–80 0.9°).
  static imagery::RegistrationOptions DefaultRegistration() {
    imagery::RegistrationOptions options;
    options.model = imagery::RegistrationModel::kHomography;
    options.ransac_pixels = 1.0;
    options.min_inliers = 60;
    return options;
  }
};

// What a two-view registration gives SLAM: unsuccessful unless it registered and found the pose.
survey::KeyframeRegistration ToKeyframeRegistration(const imagery::TwoViewRegistration& registration);

class RenderedImagery final : public survey::KeyframeImagery {
 public:
  // One per survey run: `seed` draws the images' lighting change and noise.
  RenderedImagery(std::shared_ptr<const SurveyRenderer> renderer, unsigned seed,
                  RenderedImageryOptions options = {});

  const char* name() const override { return "rendered"; }
  StatusOr<double> Capture(NodeId id, const Pose3& T_w_v) override;
  StatusOr<survey::KeyframeRegistration> Register(NodeId target, NodeId current) override;
  survey::ImageryTimings timings() const override { return timings_; }

 private:
  std::shared_ptr<const SurveyRenderer> renderer_;
  unsigned seed_;
  RenderedImageryOptions options_;
  imagery::SaliencyVocabulary vocabulary_;
  std::vector<imagery::ImageFeatures> features_;  // by keyframe id
  survey::ImageryTimings timings_;
};

}  // namespace oasis::rendered_survey
