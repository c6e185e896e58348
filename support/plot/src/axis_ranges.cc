// The axis ranges of a figure: fixed ones as set, the others fitted to its finite data.
#include <algorithm>
#include <cmath>
#include <limits>

#include "axis_ticks.h"
#include "render.h"

namespace oasis::plot::internal {
namespace {

constexpr double kMargin = 0.05;  // of the data span, on each side

// The extent of finite values on one axis.
struct Extent {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  bool empty() const { return !(min <= max); }
  void Add(double value) {
    min = std::min(min, value);
    max = std::max(max, value);
  }
  void Add(const Extent& other) {
    if (other.empty()) return;
    Add(other.min);
    Add(other.max);
  }
};

bool Finite(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

// Points, lines and segments go into `x`/`y` (padded later); grids into `grid_x`/`grid_y` (their
// exact extent, so maps fit tightly); horizontal lines only into `y`.
void Collect(const ElementData& element, Extent* x, Extent* y, Extent* grid_x, Extent* grid_y) {
  switch (element.kind) {
    case ElementKind::kLine:
    case ElementKind::kPoints:
      for (std::size_t i = 0; i < element.x.size(); ++i) {
        if (!Finite(element.x[i], element.y[i])) continue;
        x->Add(element.x[i]);
        y->Add(element.y[i]);
      }
      break;
    case ElementKind::kSegments:
      for (const Segment& segment : element.segments) {
        if (!Finite(segment.x0, segment.y0) || !Finite(segment.x1, segment.y1)) continue;
        x->Add(segment.x0);
        x->Add(segment.x1);
        y->Add(segment.y0);
        y->Add(segment.y1);
      }
      break;
    case ElementKind::kHorizontalLine:
      if (std::isfinite(element.level)) y->Add(element.level);
      break;
    case ElementKind::kGrid: {
      const Grid& grid = element.grid;
      const double x1 = grid.x0 + grid.nx * grid.dx, y1 = grid.y0 + grid.ny * grid.dy;
      if (!Finite(x1, y1)) break;
      grid_x->Add(grid.x0);
      grid_x->Add(x1);
      grid_y->Add(grid.y0);
      grid_y->Add(y1);
      break;
    }
  }
}

// The fitted range of one axis; false when its span is not representable.
bool Fit(Extent data, const Extent& grid, double* min, double* max) {
  if (data.empty() && grid.empty()) {
    *min = 0.0;  // an axis without data (e.g. only horizontal lines)
    *max = 1.0;
    return true;
  }
  if (!data.empty()) PadRange(kMargin, &data.min, &data.max);
  data.Add(grid);
  if (data.min == data.max) PadRange(kMargin, &data.min, &data.max);
  *min = data.min;
  *max = data.max;
  return std::isfinite(*max - *min) && *min < *max;
}

}  // namespace

StatusOr<AxisRanges> ComputeAxisRanges(const FigureSpec& spec) {
  Extent x, y, grid_x, grid_y;
  for (const ElementData* element : spec.elements) Collect(*element, &x, &y, &grid_x, &grid_y);
  if (x.empty() && y.empty() && grid_x.empty() && grid_y.empty()) {
    return InvalidArgumentError("the figure has no finite data to plot");
  }
  AxisRanges ranges;
  if (spec.fixed_x) {
    ranges.x_min = spec.x_min;
    ranges.x_max = spec.x_max;
  } else if (!Fit(x, grid_x, &ranges.x_min, &ranges.x_max)) {
    return InvalidArgumentError("the x data span is too large to plot");
  }
  if (spec.fixed_y) {
    ranges.y_min = spec.y_min;
    ranges.y_max = spec.y_max;
  } else if (!Fit(y, grid_y, &ranges.y_min, &ranges.y_max)) {
    return InvalidArgumentError("the y data span is too large to plot");
  }
  if (!std::isfinite(ranges.x_max - ranges.x_min) || !std::isfinite(ranges.y_max - ranges.y_min)) {
    return InvalidArgumentError("an axis span is too large to plot");
  }
  return ranges;
}

}  // namespace oasis::plot::internal
