#include "oasis/rendered_survey/survey_renderer.h"

#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace oasis::rendered_survey {
namespace {

Status Invalid(const std::string& field, double value, const std::string& rule) {
  std::ostringstream message;
  message << "render " << field << " must be " << rule << ", got " << value;
  return InvalidArgumentError(message.str());
}

}  // namespace

Status RenderOptions::Validate() const {
  if (width < 16) return Invalid("width", width, ">= 16");
  if (height < 16) return Invalid("height", height, ">= 16");
  if (!(footprint_widths > 0.0 && std::isfinite(footprint_widths))) {
    return Invalid("footprint_widths", footprint_widths, "> 0");
  }
  if (!(margin >= 0.0 && std::isfinite(margin))) return Invalid("margin", margin, ">= 0");
  if (!(lighting_change >= 0.0 && lighting_change <= 1.0)) return Invalid("lighting_change", lighting_change, "in [0, 1]");
  if (!(pixel_noise >= 0.0 && std::isfinite(pixel_noise))) return Invalid("pixel_noise", pixel_noise, ">= 0");
  return texture.Validate();
}

StatusOr<std::shared_ptr<const SurveyRenderer>> SurveyRenderer::Create(const survey::World& world,
                                                                       const cv::Mat& photograph,
                                                                       const RenderOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  const survey::Scenario& s = world.scenario();
  const double range = world.CameraRange();
  const double ground_width = options.footprint_widths * s.footprint;
  const double f = options.width * range / ground_width;
  const imagery::CameraIntrinsics intrinsics{f, f, 0.5 * options.width, 0.5 * options.height};
  // The map rectangle: the chart's corners, grown by the camera's half-view and the margin.
  const Eigen::Vector2d a = world.MapOf(world.PositionAt(0.0, 0.0));
  const Eigen::Vector2d b = world.MapOf(world.PositionAt(s.length_u, s.length_v));
  const double grow =
      0.5 * ground_width * std::hypot(1.0, static_cast<double>(options.height) / options.width) + options.margin;
  const Eigen::Vector2d map_min = a.cwiseMin(b).array() - grow, map_max = a.cwiseMax(b).array() + grow;
  OASIS_ASSIGN_OR_RETURN(SurveyTexture texture,
                         MakeSurveyTexture(world, photograph, map_min, map_max, f / range, options.texture));
  return std::shared_ptr<const SurveyRenderer>(new SurveyRenderer(world, options, intrinsics, std::move(texture)));
}

SurveyRenderer::SurveyRenderer(const survey::World& world, RenderOptions options,
                               imagery::CameraIntrinsics intrinsics, SurveyTexture texture)
    : world_(world.scenario()),
      options_(options),
      intrinsics_(intrinsics),
      texture_(std::move(texture)),
      T_v_c_(world.CameraExtrinsic()) {}

Eigen::Matrix3d SurveyRenderer::TextureToImage(const Pose3& T_w_v) const {
  const Pose3 T_w_c = T_w_v * T_v_c_;
  const Eigen::Matrix3d R_c_w = T_w_c.rotation.toRotationMatrix().transpose();
  const Eigen::Vector3d S = world_.SurfacePoint(texture_.origin);
  const Eigen::Vector3d e1 = world_.SurfacePoint(texture_.origin + Eigen::Vector2d::UnitX()) - S;
  const Eigen::Vector3d e2 = world_.SurfacePoint(texture_.origin + Eigen::Vector2d::UnitY()) - S;
  Eigen::Matrix3d M;
  M << e1 / texture_.pixels_per_metre, e2 / texture_.pixels_per_metre, S - T_w_c.translation;
  Eigen::Matrix3d K;
  K << intrinsics_.fx, 0.0, intrinsics_.cx, 0.0, intrinsics_.fy, intrinsics_.cy, 0.0, 0.0, 1.0;
  return K * R_c_w * M;
}

cv::Mat SurveyRenderer::Render(const Pose3& T_w_v, std::uint64_t image_seed) const {
  const Eigen::Matrix3d H = TextureToImage(T_w_v);
  cv::Mat H_cv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) H_cv.at<double>(r, c) = H(r, c);
  }
  cv::Mat image;
  cv::warpPerspective(texture_.image, image, H_cv, image_size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  if (options_.lighting_change == 0.0 && options_.pixel_noise == 0.0) return image;

  cv::RNG rng(image_seed);
  cv::Mat light(image.size(), CV_32F);
  const double L = options_.lighting_change;
  const double gain = 1.0 + L * rng.uniform(-0.5, 0.5);
  const double slope = L * rng.uniform(-0.5, 0.5) / (0.5 * image.cols);
  const double angle = rng.uniform(0.0, 2.0 * M_PI);
  for (int r = 0; r < image.rows; ++r) {
    float* row = light.ptr<float>(r);
    for (int c = 0; c < image.cols; ++c) {
      const double along = (c - intrinsics_.cx) * std::cos(angle) + (r - intrinsics_.cy) * std::sin(angle);
      row[c] = static_cast<float>(gain + slope * along);
    }
  }
  cv::Mat lit;
  image.convertTo(lit, CV_32F);
  lit = lit.mul(light);
  if (options_.pixel_noise > 0.0) {
    cv::Mat noise(image.size(), CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, options_.pixel_noise);
    lit += noise;
  }
  lit.convertTo(image, CV_8U);  // saturates to [0, 255]
  return image;
}

}  // namespace oasis::rendered_survey
