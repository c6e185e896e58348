#include "oasis/rendered_survey/survey_texture.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace oasis::rendered_survey {
namespace {

// Largest texture made (pixels): a guard against a resolution or rectangle typed wrong.
constexpr double kMaxTexturePixels = 64e6;

Status Invalid(const std::string& field, double value, const std::string& rule) {
  std::ostringstream message;
  message << field << " must be " << rule << ", got " << value;
  return InvalidArgumentError(message.str());
}

// The photograph, grey, scaled, centred on a width × height canvas and continued by reflection.
cv::Mat LaidOut(const cv::Mat& photograph, double scale, int width, int height) {
  cv::Mat gray = photograph;
  if (photograph.channels() == 3) cv::cvtColor(photograph, gray, cv::COLOR_BGR2GRAY);
  cv::Mat scaled;
  cv::resize(gray, scaled, cv::Size(), scale, scale, scale > 1.0 ? cv::INTER_CUBIC : cv::INTER_AREA);
  // Crop what exceeds the canvas, then pad what falls short.
  const int crop_x = std::max(0, (scaled.cols - width) / 2), crop_y = std::max(0, (scaled.rows - height) / 2);
  cv::Mat cropped = scaled(cv::Rect(crop_x, crop_y, std::min(width, scaled.cols), std::min(height, scaled.rows)));
  const int left = (width - cropped.cols) / 2, top = (height - cropped.rows) / 2;
  cv::Mat canvas;
  cv::copyMakeBorder(cropped, canvas, top, height - cropped.rows - top, left, width - cropped.cols - left,
                     cv::BORDER_REFLECT);
  return canvas;
}

}  // namespace

Status TextureOptions::Validate() const {
  if (!(photo_scale > 0.0 && std::isfinite(photo_scale))) return Invalid("texture photo_scale", photo_scale, "> 0");
  if (!(blur_sigma > 0.0 && std::isfinite(blur_sigma))) return Invalid("texture blur_sigma", blur_sigma, "> 0");
  if (!(saliency_edge >= 0.0 && std::isfinite(saliency_edge))) {
    return Invalid("texture saliency_edge", saliency_edge, ">= 0");
  }
  if (!(saliency_blurred >= 0.0 && saliency_blurred < 1.0)) {
    return Invalid("texture saliency_blurred", saliency_blurred, "in [0, 1)");
  }
  if (!(saliency_sharp > saliency_blurred && saliency_sharp <= 1.0)) {
    return Invalid("texture saliency_sharp", saliency_sharp, "in (saliency_blurred, 1]");
  }
  return Status::Ok();
}

StatusOr<SurveyTexture> MakeSurveyTexture(const survey::World& world, const cv::Mat& photograph,
                                          const Eigen::Vector2d& map_min, const Eigen::Vector2d& map_max,
                                          double pixels_per_metre, const TextureOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  if (photograph.empty()) return InvalidArgumentError("the texture photograph is empty");
  if (photograph.depth() != CV_8U || (photograph.channels() != 1 && photograph.channels() != 3)) {
    return InvalidArgumentError("the texture photograph must be 8-bit grayscale or colour");
  }
  if (!(pixels_per_metre > 0.0 && std::isfinite(pixels_per_metre))) {
    return Invalid("texture pixels_per_metre", pixels_per_metre, "> 0");
  }
  const Eigen::Vector2d extent = (map_max - map_min) * pixels_per_metre;
  if (!(extent.x() >= 1.0 && extent.y() >= 1.0 && extent.prod() <= kMaxTexturePixels)) {
    std::ostringstream message;
    message << "the texture would be " << extent.x() << " x " << extent.y()
            << " pixels: the map rectangle must be non-empty and at most 64 megapixels at "
            << pixels_per_metre << " pixels per metre";
    return InvalidArgumentError(message.str());
  }
  const int width = static_cast<int>(std::ceil(extent.x())), height = static_cast<int>(std::ceil(extent.y()));
  const cv::Mat sharp = LaidOut(photograph, options.photo_scale, width, height);
  cv::Mat blurred;
  cv::GaussianBlur(sharp, blurred, cv::Size(), options.blur_sigma);

  cv::Mat weight(height, width, CV_32F);
  for (int r = 0; r < height; ++r) {
    float* row = weight.ptr<float>(r);
    for (int c = 0; c < width; ++c) {
      const Eigen::Vector2d map_point = map_min + Eigen::Vector2d(c, r) / pixels_per_metre;
      row[c] = static_cast<float>(world.TrueSaliencyOnMap(map_point));
    }
  }
  if (options.saliency_edge > 0.0) cv::GaussianBlur(weight, weight, cv::Size(), options.saliency_edge * pixels_per_metre);
  // w = clamp((s − s_blurred) / (s_sharp − s_blurred), 0, 1)
  weight = (weight - options.saliency_blurred) / (options.saliency_sharp - options.saliency_blurred);
  cv::min(cv::max(weight, 0.0), 1.0, weight);
  cv::Mat sharp_f, blurred_f;
  sharp.convertTo(sharp_f, CV_32F);
  blurred.convertTo(blurred_f, CV_32F);
  const cv::Mat mixed = blurred_f + (sharp_f - blurred_f).mul(weight);

  SurveyTexture texture;
  mixed.convertTo(texture.image, CV_8U);
  texture.origin = map_min;
  texture.pixels_per_metre = pixels_per_metre;
  return texture;
}

cv::Mat GeneratedPhotograph(int width, int height, std::uint64_t seed) {
  cv::RNG rng(seed);
  // Smooth noise at a few scales, coarse ones stronger.
  cv::Mat sum(height, width, CV_32F, cv::Scalar(0.0));
  for (int cell = 128; cell >= 4; cell /= 2) {
    cv::Mat coarse(height / cell + 2, width / cell + 2, CV_32F);
    rng.fill(coarse, cv::RNG::UNIFORM, -1.0, 1.0);
    cv::Mat fine;
    cv::resize(coarse, fine, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
    sum += fine * std::sqrt(static_cast<double>(cell));
  }
  cv::Mat image;
  cv::normalize(sum, sum, 40, 215, cv::NORM_MINMAX);
  sum.convertTo(image, CV_8U);
  // Stones and shells: filled ellipses and rotated rectangles of random grey.
  const int shapes = width * height / 400;
  for (int k = 0; k < shapes; ++k) {
    const cv::Point2f centre(rng.uniform(0.0f, static_cast<float>(width)), rng.uniform(0.0f, static_cast<float>(height)));
    const cv::Size2f size(rng.uniform(3.0f, 24.0f), rng.uniform(3.0f, 24.0f));
    const float angle = rng.uniform(0.0f, 180.0f);
    const cv::Scalar grey(rng.uniform(0, 256));
    if (rng.uniform(0, 2) == 0) {
      cv::ellipse(image, cv::RotatedRect(centre, size, angle), grey, cv::FILLED, cv::LINE_AA);
    } else {
      cv::Point2f corners[4];
      cv::RotatedRect(centre, size, angle).points(corners);
      std::vector<cv::Point> polygon(corners, corners + 4);
      cv::fillConvexPoly(image, polygon, grey, cv::LINE_AA);
    }
  }
  return image;
}

}  // namespace oasis::rendered_survey
