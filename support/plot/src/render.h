// Private to oasis::plot: checking a figure, rendering it to an image and writing PNG files.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "figure_spec.h"
#include "oasis/base/status.h"

namespace oasis::plot::internal {

// InvalidArgument naming what is wrong: the figure size, a fixed range, an element's sizes.
Status ValidateFigure(const FigureSpec& spec);

// The axis ranges: fixed ones as set, the others fitted to the finite data. InvalidArgument when
// there is no finite data at all. Expects a valid spec.
struct AxisRanges {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
};
StatusOr<AxisRanges> ComputeAxisRanges(const FigureSpec& spec);

// Validates and draws the figure on a white BGR image of its size.
StatusOr<cv::Mat> RenderFigure(const FigureSpec& spec);

// Encodes `image` as PNG and writes it whole (or not at all); Internal naming the path on failure.
Status WritePngImage(const cv::Mat& image, const std::string& path);

}  // namespace oasis::plot::internal
