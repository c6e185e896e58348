// Rendering a figure: grids under the other elements, gridlines, the axis frame with ticks and
// labels, the title, the legend and the colour bar.
#include "render.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <opencv2/imgproc.hpp>

#include "axis_ticks.h"
#include "draw.h"
#include "layout.h"

namespace oasis::plot::internal {
namespace {

const cv::Scalar kWhite = cv::Scalar::all(255);
const cv::Scalar kInk = cv::Scalar::all(0);
const cv::Scalar kGridline = cv::Scalar::all(228);
const cv::Scalar kLegendFrame = cv::Scalar::all(170);

// The grid's colour per box pixel (nearest cell); non-finite values stay unpainted.
void DrawGrid(cv::Mat& plot, const ElementData& element, const PixelMapper& map) {
  const Grid& grid = element.grid;
  double value_min = element.value_min, value_max = element.value_max;
  if (!(value_min < value_max)) PadRange(0.0, &value_min, &value_max);  // as the colour bar
  std::vector<int> cell_column(plot.cols);
  for (int column = 0; column < plot.cols; ++column) {
    const double i = std::floor((map.DataX(column) - grid.x0) / grid.dx);
    cell_column[column] = (i >= 0.0 && i < grid.nx) ? static_cast<int>(i) : -1;
  }
  for (int row = 0; row < plot.rows; ++row) {
    const double j = std::floor((map.DataY(row) - grid.y0) / grid.dy);
    if (!(j >= 0.0 && j < grid.ny)) continue;
    const double* values = grid.values.data() + static_cast<std::size_t>(j) * grid.nx;
    cv::Vec3b* pixels = plot.ptr<cv::Vec3b>(row);
    for (int column = 0; column < plot.cols; ++column) {
      if (cell_column[column] < 0) continue;
      const double value = values[cell_column[column]];
      if (!std::isfinite(value)) continue;
      const Color color = MapColor((value - value_min) / (value_max - value_min));
      pixels[column] = cv::Vec3b(color.b, color.g, color.r);
    }
  }
}

void DrawElement(cv::Mat& plot, const ElementData& element, const PixelMapper& map) {
  const cv::Scalar color = Bgr(element.color);
  switch (element.kind) {
    case ElementKind::kLine: {
      std::vector<cv::Point2d> points(element.x.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        const bool finite = std::isfinite(element.x[i]) && std::isfinite(element.y[i]);
        points[i] = finite ? map(element.x[i], element.y[i]) : cv::Point2d(NAN, NAN);
      }
      DrawPolyline(plot, points, color, element.thickness, element.dashed);
      break;
    }
    case ElementKind::kPoints:
      for (std::size_t i = 0; i < element.x.size(); ++i) {
        if (!std::isfinite(element.x[i]) || !std::isfinite(element.y[i])) continue;
        DrawDisc(plot, map(element.x[i], element.y[i]), element.radius, color);
      }
      break;
    case ElementKind::kSegments:
      for (const Segment& segment : element.segments) {
        DrawLine(plot, map(segment.x0, segment.y0), map(segment.x1, segment.y1), color,
                 element.thickness, false);
      }
      break;
    case ElementKind::kHorizontalLine:
      if (!std::isfinite(element.level)) break;
      DrawLine(plot, cv::Point2d(-1.0, map.Y(element.level)),
               cv::Point2d(plot.cols, map.Y(element.level)), color, element.thickness,
               element.dashed);
      break;
    case ElementKind::kGrid:
      break;  // drawn first, by DrawGrid
  }
}

void DrawGridlines(cv::Mat& plot, const Layout& layout, const PixelMapper& map) {
  for (double value : layout.x_ticks.values) {
    const int column = static_cast<int>(std::lround(map.X(value)));
    if (column <= 0 || column >= plot.cols - 1) continue;
    cv::line(plot, cv::Point(column, 0), cv::Point(column, plot.rows - 1), kGridline, 1);
  }
  for (double value : layout.y_ticks.values) {
    const int row = static_cast<int>(std::lround(map.Y(value)));
    if (row <= 0 || row >= plot.rows - 1) continue;
    cv::line(plot, cv::Point(0, row), cv::Point(plot.cols - 1, row), kGridline, 1);
  }
}

// The style scaled down so `text` is at most `width` pixels wide.
TextStyle Fitting(const std::string& text, TextStyle style, int width) {
  const int natural = TextSize(text, style).width;
  if (natural > width && width > 0) style.scale *= std::max(0.3, double(width) / natural);
  return style;
}

void DrawAxes(cv::Mat& image, const FigureSpec& spec, const Layout& layout, const Style& style,
              const PixelMapper& map) {
  const cv::Rect& box = layout.box;
  cv::rectangle(image, cv::Point(box.x - 1, box.y - 1),
                cv::Point(box.x + box.width, box.y + box.height), kInk, 1);
  const int bottom = box.y + box.height;
  for (std::size_t k = 0; k < layout.x_ticks.values.size(); ++k) {
    const int column = box.x + static_cast<int>(std::lround(map.X(layout.x_ticks.values[k])));
    cv::line(image, cv::Point(column, bottom), cv::Point(column, bottom + style.tick_length), kInk,
             1);
    const cv::Size size = TextSize(layout.x_ticks.labels[k], style.tick);
    DrawText(image, layout.x_ticks.labels[k],
             cv::Point(column - size.width / 2, bottom + style.tick_length + style.pad / 2),
             style.tick, kInk);
  }
  for (std::size_t k = 0; k < layout.y_ticks.values.size(); ++k) {
    const int row = box.y + static_cast<int>(std::lround(map.Y(layout.y_ticks.values[k])));
    cv::line(image, cv::Point(box.x - 1 - style.tick_length, row), cv::Point(box.x - 1, row), kInk,
             1);
    const cv::Size size = TextSize(layout.y_ticks.labels[k], style.tick);
    DrawText(image, layout.y_ticks.labels[k],
             cv::Point(box.x - 1 - style.tick_length - style.pad / 2 - size.width,
                       row - size.height / 2),
             style.tick, kInk);
  }

  if (!spec.title.empty()) {
    const TextStyle title = Fitting(spec.title, style.title, spec.width - 2 * style.pad);
    const cv::Size size = TextSize(spec.title, title);
    const int left = std::clamp(box.x + box.width / 2 - size.width / 2, style.pad,
                                std::max(style.pad, spec.width - style.pad - size.width));
    // Just above the box (which equal aspect may have moved down).
    const int top = std::max(0, box.y - 1 - style.pad - size.height);
    DrawText(image, spec.title, cv::Point(left, top), title, kInk);
  }
  if (!spec.x_label.empty()) {
    const TextStyle label = Fitting(spec.x_label, style.label, spec.width - 2 * style.pad);
    const cv::Size size = TextSize(spec.x_label, label);
    const int left =
        std::clamp(box.x + box.width / 2 - size.width / 2, 0, std::max(0, spec.width - size.width));
    DrawText(image, spec.x_label,
             cv::Point(left, bottom + style.tick_length + style.pad / 2 +
                                 layout.x_ticks.label_height + style.pad),
             label, kInk);
  }
  if (!spec.y_label.empty()) {
    const TextStyle label = Fitting(spec.y_label, style.label, spec.height - 2 * style.pad);
    const cv::Size size = TextSize(spec.y_label, label);  // turned: width is its height
    const int left = std::max(0, box.x - 1 - style.tick_length - style.pad / 2 -
                                     layout.y_ticks.max_label_width - style.pad - size.height);
    const int top = std::clamp(box.y + box.height / 2 - size.width / 2, 0,
                               std::max(0, spec.height - size.width));
    DrawTextUpwards(image, spec.y_label, cv::Point(left, top), label);
  }
}

void DrawColorBar(cv::Mat& image, const Layout& layout, const Style& style) {
  const ColorBar& bar = layout.bar;
  if (bar.grid == nullptr) return;
  const cv::Rect& rect = bar.rect;
  const cv::Rect inside = rect & cv::Rect(0, 0, image.cols, image.rows);
  for (int row = inside.y; row < inside.y + inside.height; ++row) {
    const Color color = MapColor(1.0 - (row - rect.y + 0.5) / rect.height);
    cv::line(image, cv::Point(inside.x, row), cv::Point(inside.x + inside.width - 1, row),
             Bgr(color), 1);
  }
  cv::rectangle(image, cv::Point(rect.x - 1, rect.y - 1),
                cv::Point(rect.x + rect.width, rect.y + rect.height), kInk, 1);
  const int right = rect.x + rect.width;
  const double span = bar.value_max - bar.value_min;
  for (std::size_t k = 0; k < bar.ticks.values.size(); ++k) {
    const double fraction = (bar.value_max - bar.ticks.values[k]) / span;
    const int row = rect.y + static_cast<int>(std::lround(fraction * rect.height - 0.5));
    cv::line(image, cv::Point(right, row), cv::Point(right + style.tick_length, row), kInk, 1);
    const cv::Size size = TextSize(bar.ticks.labels[k], style.tick);
    DrawText(image, bar.ticks.labels[k],
             cv::Point(right + style.tick_length + style.pad / 2, row - size.height / 2),
             style.tick, kInk);
  }
  const std::string& label = bar.grid->label;
  if (!label.empty()) {
    const TextStyle text = Fitting(label, style.label, image.rows - 2 * style.pad);
    const cv::Size size = TextSize(label, text);
    const int left =
        right + style.tick_length + style.pad / 2 + bar.ticks.max_label_width + style.pad;
    const int top = std::max(0, rect.y + rect.height / 2 - size.width / 2);
    DrawTextUpwards(image, label, cv::Point(left, top), text);
  }
}

// Where the data is, as box-local sample points, to keep the legend off it.
std::vector<cv::Point2d> DataSamples(const FigureSpec& spec, const PixelMapper& map, cv::Size box) {
  std::vector<cv::Point2d> samples;
  const auto add_path = [&samples](cv::Point2d a, cv::Point2d b) {
    for (int k = 0; k <= 8; ++k) samples.push_back(a + (k / 8.0) * (b - a));
  };
  for (const ElementData* element : spec.elements) {
    switch (element->kind) {
      case ElementKind::kLine:
        for (std::size_t i = 0; i + 1 < element->x.size(); ++i) {
          add_path(map(element->x[i], element->y[i]), map(element->x[i + 1], element->y[i + 1]));
        }
        if (element->x.size() == 1) samples.push_back(map(element->x[0], element->y[0]));
        break;
      case ElementKind::kPoints:
        for (std::size_t i = 0; i < element->x.size(); ++i) {
          samples.push_back(map(element->x[i], element->y[i]));
        }
        break;
      case ElementKind::kSegments:
        for (const Segment& s : element->segments) add_path(map(s.x0, s.y0), map(s.x1, s.y1));
        break;
      case ElementKind::kHorizontalLine:
        add_path(cv::Point2d(0, map.Y(element->level)),
                 cv::Point2d(box.width, map.Y(element->level)));
        break;
      case ElementKind::kGrid:
        break;
    }
  }
  return samples;
}

void DrawLegend(cv::Mat& image, const FigureSpec& spec, const Layout& layout, const Style& style,
                const PixelMapper& map) {
  std::vector<const ElementData*> entries;
  for (const ElementData* element : spec.elements) {
    if (!element->label.empty() && element->kind != ElementKind::kGrid) entries.push_back(element);
  }
  if (entries.empty()) return;
  const int sample_width = 3 * style.pad + style.pad / 2;
  int text_width = 0, text_height = 0;
  for (const ElementData* entry : entries) {
    const cv::Size size = TextSize(entry->label, style.legend);
    text_width = std::max(text_width, size.width);
    text_height = std::max(text_height, size.height);
  }
  const int row_height = text_height + style.pad / 2;
  const cv::Size size(
      style.pad + sample_width + style.pad + text_width + style.pad,
      style.pad / 2 + row_height * static_cast<int>(entries.size()) + style.pad / 2);

  // The corner (inside the box) that covers the fewest data samples; ties: top right first.
  const cv::Rect& box = layout.box;
  const int inset = style.pad;
  const cv::Point corners[4] = {
      {box.width - inset - size.width, inset},
      {inset, inset},
      {box.width - inset - size.width, box.height - inset - size.height},
      {inset, box.height - inset - size.height},
  };
  const std::vector<cv::Point2d> samples = DataSamples(spec, map, box.size());
  int best = 0;
  long best_count = -1;
  for (int c = 0; c < 4; ++c) {
    const cv::Rect2d area(corners[c].x - 2.0, corners[c].y - 2.0, size.width + 4.0,
                          size.height + 4.0);
    long count = 0;
    for (const cv::Point2d& sample : samples) count += area.contains(sample) ? 1 : 0;
    if (best_count < 0 || count < best_count) {
      best = c;
      best_count = count;
    }
  }
  const cv::Point origin = box.tl() + corners[best];
  const cv::Rect frame(origin, size);
  cv::rectangle(image, frame, kWhite, cv::FILLED);
  cv::rectangle(image, frame, kLegendFrame, 1);

  for (std::size_t k = 0; k < entries.size(); ++k) {
    const ElementData& entry = *entries[k];
    const double middle = origin.y + style.pad / 2 + row_height * (k + 0.5);
    const double left = origin.x + style.pad, right = left + sample_width;
    const cv::Scalar color = Bgr(entry.color);
    const int max_width = std::max(1, row_height / 2);
    switch (entry.kind) {
      case ElementKind::kPoints:
        DrawDisc(image, cv::Point2d((left + right) / 2, middle), std::min(entry.radius, max_width),
                 color);
        break;
      default:
        DrawLine(image, cv::Point2d(left, middle), cv::Point2d(right, middle), color,
                 std::min(entry.thickness, max_width), entry.dashed);
        break;
    }
    const cv::Size text = TextSize(entry.label, style.legend);
    DrawText(image, entry.label,
             cv::Point(static_cast<int>(right) + style.pad,
                       static_cast<int>(std::lround(middle)) - text.height / 2),
             style.legend, kInk);
  }
}

}  // namespace

StatusOr<cv::Mat> RenderFigure(const FigureSpec& spec) {
  OASIS_RETURN_IF_ERROR(ValidateFigure(spec));
  OASIS_ASSIGN_OR_RETURN(const AxisRanges ranges, ComputeAxisRanges(spec));
  try {
    const Style style = MakeStyle(spec.width, spec.height);
    const Layout layout = ComputeLayout(spec, ranges, style);
    cv::Mat image(spec.height, spec.width, CV_8UC3, kWhite);
    cv::Mat plot = image(layout.box);
    const PixelMapper map(ranges, layout.box.size());
    DrawGridlines(plot, layout, map);
    for (const ElementData* element : spec.elements) {
      if (element->kind == ElementKind::kGrid) DrawGrid(plot, *element, map);
    }
    for (const ElementData* element : spec.elements) DrawElement(plot, *element, map);
    DrawAxes(image, spec, layout, style, map);
    DrawLegend(image, spec, layout, style, map);
    DrawColorBar(image, layout, style);
    return image;
  } catch (const cv::Exception& error) {
    return InternalError(std::string("drawing the figure failed: ") + error.what());
  } catch (const std::bad_alloc&) {
    return InternalError("drawing the figure failed: out of memory");
  }
}

}  // namespace oasis::plot::internal
