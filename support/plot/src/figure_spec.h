// Private to oasis::plot: a figure's settings and elements as plain data, for the validation, the
// axis ranges and the renderer (Figure keeps them private; FigureAccess hands them over).
#pragma once

#include <string>
#include <vector>

#include "oasis/plot/figure.h"

namespace oasis::plot {
namespace internal {

enum class ElementKind { kLine, kPoints, kSegments, kHorizontalLine, kGrid };

// One added element; only the fields of its kind are used.
struct ElementData {
  ElementKind kind = ElementKind::kLine;
  std::string label;
  Color color;
  std::vector<double> x, y;       // kLine, kPoints
  std::vector<Segment> segments;  // kSegments
  double level = 0.0;             // kHorizontalLine: its y
  Grid grid;                      // kGrid
  double value_min = 0.0, value_max = 1.0;
  int thickness = 1;  // kLine, kSegments, kHorizontalLine (pixels)
  int radius = 3;     // kPoints (pixels)
  bool dashed = false;
};

// "line 'proposed'" or "grid #3" (1-based position among the elements) for error messages.
std::string DescribeElement(const ElementData& element, int index);

struct FigureSpec {
  int width = 0, height = 0;
  std::string title, x_label, y_label;
  bool fixed_x = false, fixed_y = false, equal_aspect = false;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  std::vector<const ElementData*> elements;  // drawing order
};

}  // namespace internal

struct Figure::Element {
  internal::ElementData data;
};

struct FigureAccess {
  static internal::FigureSpec Spec(const Figure& figure);
};

}  // namespace oasis::plot
