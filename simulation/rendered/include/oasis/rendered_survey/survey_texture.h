// SurveyTexture: the surveyed surface (seafloor or hull) as a grayscale image in metres — a
// photograph laid over the chart, blurred where the scenario's true saliency is low, the way the
// paper's basin trials controlled saliency (METHOD §8).
//
//   texture = B + w · (photo − B),  B = GaussianBlur(photo, blur_sigma),
//             w = clamp((s − saliency_blurred) / (saliency_sharp − saliency_blurred), 0, 1),
//             s = the true saliency (World::TrueSaliencyOnMap), its edges smoothed over
//             `saliency_edge` metres:
// the saliency decides how much of the photograph's fine detail survives — none at or below
// saliency_blurred (the scenarios' backgrounds: blurred, as in the basin trials), all of it at or
// above saliency_sharp (their salient patches), a linear share between.
// Pixel (c, r) is the map point (World::MapOf's frame) origin + (c, r) / pixels_per_metre. The
// photograph is scaled by `photo_scale` and centred on the chart; where it does not reach, it is
// continued by reflection. A mirrored copy does not register with the original (ORB is not
// mirror-invariant), but reflection repeats the photograph exactly every two photo widths (about
// 27 m at hull-large's resolution): harmless while SLAM's drift stays far below that, since only
// keyframes within a footprint of each other (by the estimate) are registered.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "oasis/base/status.h"
#include "oasis/survey/world.h"

namespace oasis::rendered_survey {

struct TextureOptions {
  double photo_scale = 2.0;    // texture pixels per photograph pixel, > 0
  double blur_sigma = 8.0;     // texture pixels: the blur where the saliency is 0, > 0
  double saliency_edge = 0.1;  // metres, ≥ 0
  double saliency_blurred = 0.2;  // [0, 1)
  double saliency_sharp = 0.8;    // (saliency_blurred, 1]
  Status Validate() const;     // names the field and its value
};

struct SurveyTexture {
  cv::Mat image;                                  // CV_8UC1
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // map point of pixel (0, 0), metres
  double pixels_per_metre = 0.0;
};

// The texture of `world`'s surface over the map rectangle [map_min, map_max] at
// `pixels_per_metre`. InvalidArgument for an empty photograph, an empty rectangle, a resolution
// that is not > 0 or a texture of more than 64 megapixels, or invalid options.
StatusOr<SurveyTexture> MakeSurveyTexture(const survey::World& world, const cv::Mat& photograph,
                                          const Eigen::Vector2d& map_min, const Eigen::Vector2d& map_max,
                                          double pixels_per_metre, const TextureOptions& options = {});

// A photograph-like texture for when no photograph is at hand: smooth multi-scale noise with
// scattered shapes of random grey (corners for ORB), `width` × `height`, the same for a seed.
cv::Mat GeneratedPhotograph(int width, int height, std::uint64_t seed);

}  // namespace oasis::rendered_survey
