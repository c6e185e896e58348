// Private to oasis::plot: drawing primitives on a cv::Mat — clipped solid or dashed lines,
// discs and text (horizontal or rotated), all antialiased, in pixel coordinates whose integer
// values are pixel centres.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "oasis/plot/figure.h"

namespace oasis::plot::internal {

cv::Scalar Bgr(Color color);

// A polyline through `points`; a non-finite point breaks it. Clipped to the canvas.
void DrawPolyline(cv::Mat& canvas, const std::vector<cv::Point2d>& points, const cv::Scalar& color,
                  int thickness, bool dashed);
void DrawLine(cv::Mat& canvas, cv::Point2d a, cv::Point2d b, const cv::Scalar& color, int thickness,
              bool dashed);
// A filled disc (skipped when it lies off the canvas).
void DrawDisc(cv::Mat& canvas, cv::Point2d center, int radius, const cv::Scalar& color);

struct TextStyle {
  double scale = 0.5;
  int thickness = 1;
};
// Width and full height (ascent + descent) of `text`.
cv::Size TextSize(const std::string& text, const TextStyle& style);
// Draws `text` with its bounding box's top-left corner at `top_left`.
void DrawText(cv::Mat& canvas, const std::string& text, cv::Point top_left, const TextStyle& style,
              const cv::Scalar& color);
// Draws `text` turned 90° counter-clockwise (reading upwards) with the turned box's top-left
// corner at `top_left`; the turned box is TextSize(text) transposed. Dark text on a light canvas.
void DrawTextUpwards(cv::Mat& canvas, const std::string& text, cv::Point top_left,
                     const TextStyle& style);

}  // namespace oasis::plot::internal
