// Figure: a small 2-D plotting canvas for the programs' pictures (PNG), drawn with OpenCV.
//
//   plot::Figure figure(900, 600);
//   figure.SetTitle("uncertainty").SetXLabel("path length (m)").SetYLabel("U / U_upper");
//   figure.AddLine("proposed", x, y, plot::kBlue);
//   figure.AddHorizontalLine("threshold", 1.0, plot::kGray, /*dashed=*/true);
//   OASIS_RETURN_IF_ERROR(figure.WritePng("out/uncertainty.png"));
//
// Axes fit the data (with a small margin) unless set; ticks at 1-2-5 steps with numeric labels;
// a legend lists the labelled series. Non-finite data points are skipped (a line breaks there).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "oasis/base/status.h"

namespace oasis::plot {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0;
};
inline constexpr Color kBlack{0, 0, 0};
inline constexpr Color kGray{128, 128, 128};
inline constexpr Color kBlue{31, 119, 180};
inline constexpr Color kOrange{255, 127, 14};
inline constexpr Color kGreen{44, 160, 44};
inline constexpr Color kRed{214, 39, 40};
inline constexpr Color kPurple{148, 103, 189};
// A fixed cycle of distinguishable colours (index modulo its size).
Color SeriesColor(int index);
// The colour map of AddGrid at `fraction` of its value range (clamped to [0, 1]): from dark
// purple (68, 1, 84) at 0 through teal to yellow (253, 231, 37) at 1.
Color MapColor(double fraction);

// A segment from (x0, y0) to (x1, y1) in data coordinates.
struct Segment {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

// A scalar field on a regular grid: value(i, j) at x = x0 + (i + 0.5) dx, y = y0 + (j + 0.5) dy,
// stored row-major by j (values[j * nx + i]).
struct Grid {
  double x0 = 0.0, y0 = 0.0, dx = 1.0, dy = 1.0;
  int nx = 0, ny = 0;
  std::vector<double> values;
};

class Figure {
 public:
  Figure(int width_pixels, int height_pixels);

  Figure& SetTitle(std::string title);
  Figure& SetXLabel(std::string label);
  Figure& SetYLabel(std::string label);
  // Fixes an axis range instead of fitting the data (min < max).
  Figure& SetXRange(double min, double max);
  Figure& SetYRange(double min, double max);
  // One data unit is as long on both axes (maps, trajectories).
  Figure& SetEqualAspect(bool equal = true);

  // A polyline through (x[i], y[i]); `label` empty keeps it out of the legend.
  Figure& AddLine(std::string label, std::vector<double> x, std::vector<double> y, Color color,
                  int thickness = 2, bool dashed = false);
  // Markers (filled circles of `radius` pixels) at (x[i], y[i]).
  Figure& AddPoints(std::string label, std::vector<double> x, std::vector<double> y, Color color,
                    int radius = 3);
  Figure& AddSegments(std::string label, std::vector<Segment> segments, Color color,
                      int thickness = 1);
  // A line across the plot at y (a threshold).
  Figure& AddHorizontalLine(std::string label, double y, Color color, bool dashed = true);
  // A colour-mapped field under everything else (viridis-like map over [value_min, value_max],
  // with a colour bar labelled `label`).
  Figure& AddGrid(std::string label, Grid grid, double value_min, double value_max);

  // Renders and writes a PNG (parent directories must exist). InvalidArgument when the
  // figure has no finite data, x/y sizes differ or a range is empty; Internal naming the path
  // when the file cannot be written.
  Status WritePng(const std::string& path) const;

 private:
  struct Element;  // one added series, in drawing order
  friend struct FigureAccess;  // the renderer (src/), reads the settings and elements
  int width_, height_;
  std::string title_, x_label_, y_label_;
  bool fixed_x_ = false, fixed_y_ = false, equal_aspect_ = false;
  double x_min_ = 0.0, x_max_ = 1.0, y_min_ = 0.0, y_max_ = 1.0;
  std::vector<std::shared_ptr<const Element>> elements_;
};

// Side-by-side figures in one PNG (e.g. predicted and true saliency maps), each rendered at its
// own size; errors as Figure::WritePng.
Status WritePngRow(const std::vector<const Figure*>& figures, const std::string& path);

}  // namespace oasis::plot
