// Private to oasis::plot: where a figure's parts go — font sizes, the plot box (equal aspect
// applied), the ticks of both axes and of the colour bar — and the data-to-pixel mapping.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "draw.h"
#include "figure_spec.h"
#include "render.h"

namespace oasis::plot::internal {

// Text styles and spacings, scaled with the figure size.
struct Style {
  TextStyle tick, label, title, legend;
  int pad = 8;          // the general spacing (pixels)
  int tick_length = 5;  // outward tick marks
  int bar_width = 16;   // colour bar
};
Style MakeStyle(int width, int height);

struct AxisTicks {
  std::vector<double> values;
  std::vector<std::string> labels;
  int max_label_width = 0;
  int label_height = 0;
};

// The colour bar of the figure's first grid.
struct ColorBar {
  const ElementData* grid = nullptr;  // null: no colour bar
  double value_min = 0.0, value_max = 1.0;
  cv::Rect rect;
  AxisTicks ticks;
};

struct Layout {
  AxisRanges ranges;
  cv::Rect box;  // the plot area, inside the axis frame
  AxisTicks x_ticks, y_ticks;
  ColorBar bar;
};
Layout ComputeLayout(const FigureSpec& spec, const AxisRanges& ranges, const Style& style);

// Data coordinates to box-local pixel coordinates (integer = pixel centre).
class PixelMapper {
 public:
  PixelMapper(const AxisRanges& ranges, cv::Size box);
  double X(double x) const;
  double Y(double y) const;
  cv::Point2d operator()(double x, double y) const { return cv::Point2d(X(x), Y(y)); }
  // The data coordinates at the centre of pixel (column, row).
  double DataX(int column) const;
  double DataY(int row) const;

 private:
  AxisRanges ranges_;
  double width_, height_;
};

}  // namespace oasis::plot::internal
