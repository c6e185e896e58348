// SurveyRenderer: the survey camera's image from a vehicle pose — the survey texture seen through
// a pinhole camera at T_w_c = T_w_v · T_v_c (World::CameraExtrinsic).
//
// The surface is a plane, so pixel ↔ texture is a homography (one cv::warpPerspective):
//   texture pixel (c, r) → surface point X = S + (c e₁ + r e₂) / ppm,  S = SurfacePoint(origin)
//   image pixel  ~ K R_w_cᵀ (X − p_w_c)  =  K R_w_cᵀ [e₁/ppm  e₂/ppm  S − p_w_c] (c, r, 1)ᵀ
// with e₁, e₂ the surface's map axes in the world. The camera's focal length makes its image
// `footprint_widths` scenario footprints wide at the nominal range (World::CameraRange), so images
// a footprint apart overlap by half; the texture is made at the camera's ground resolution.
// Lighting change (an option) multiplies each image by a random gain and a linear gradient, the
// way a vehicle's own lights and the water vary; pixel noise is Gaussian.
#pragma once

#include <cstdint>
#include <memory>

#include <opencv2/core.hpp>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/imagery/two_view_registration.h"
#include "oasis/rendered_survey/survey_texture.h"
#include "oasis/survey/world.h"

namespace oasis::rendered_survey {

struct RenderOptions {
  int width = 320, height = 240;   // pixels, ≥ 16
  double footprint_widths = 2.0;   // image width / scenario footprint at the nominal range, > 0
  double margin = 1.5;             // metres of texture beyond the chart and the camera's view, ≥ 0
  double lighting_change = 0.0;    // [0, 1]: gain 1 ± L/2 and a gradient up to ± L/2 across
  double pixel_noise = 0.0;        // grey levels (1σ), ≥ 0
  TextureOptions texture;
  Status Validate() const;         // names the field and its value
};

class SurveyRenderer {
 public:
  // The texture is made from `photograph` (8-bit, grey or colour). InvalidArgument for bad options
  // or photograph (MakeSurveyTexture), naming it.
  static StatusOr<std::shared_ptr<const SurveyRenderer>> Create(const survey::World& world,
                                                                const cv::Mat& photograph,
                                                                const RenderOptions& options = {});

  const imagery::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const SurveyTexture& texture() const { return texture_; }
  const RenderOptions& options() const { return options_; }
  cv::Size image_size() const { return cv::Size(options_.width, options_.height); }

  // The 8-bit grey image of the camera of vehicle pose T_w_v; `image_seed` draws its lighting
  // change and noise (the same seed, the same image).
  cv::Mat Render(const Pose3& T_w_v, std::uint64_t image_seed) const;
  // The homography taking texture pixels to the image's pixels (the formula above).
  Eigen::Matrix3d TextureToImage(const Pose3& T_w_v) const;

 private:
  SurveyRenderer(const survey::World& world, RenderOptions options, imagery::CameraIntrinsics intrinsics,
                 SurveyTexture texture);

  survey::World world_;
  RenderOptions options_;
  imagery::CameraIntrinsics intrinsics_;
  SurveyTexture texture_;
  Pose3 T_v_c_;
};

}  // namespace oasis::rendered_survey
