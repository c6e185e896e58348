// Laying a figure out: style sizes, ticks that fit their labels, margins around the plot box for
// the title, labels and colour bar, and the equal-aspect box.
#include "layout.h"

#include <algorithm>
#include <cmath>

#include "axis_ticks.h"

namespace oasis::plot::internal {
namespace {

AxisTicks MakeTicks(double min, double max, int target_count, const Style& style) {
  AxisTicks ticks;
  double step = 0.0;
  ticks.values = NiceTicks(min, max, target_count, &step);
  ticks.labels = TickLabels(ticks.values, step);
  ticks.label_height = TextSize("0", style.tick).height;
  for (const std::string& label : ticks.labels) {
    ticks.max_label_width = std::max(ticks.max_label_width, TextSize(label, style.tick).width);
  }
  return ticks;
}

// Ticks along `length` pixels spaced at least `min_gap` plus (horizontal axis) the label width.
AxisTicks FittingTicks(double min, double max, int length, bool horizontal, const Style& style) {
  const int label_height = TextSize("0", style.tick).height;
  const double preferred_spacing = horizontal ? 7.0 * label_height : 3.5 * label_height;
  int target = std::max(2, static_cast<int>(length / preferred_spacing));
  for (;; --target) {
    AxisTicks ticks = MakeTicks(min, max, target, style);
    if (target <= 1 || ticks.values.size() < 2) return ticks;
    const double spacing = (ticks.values[1] - ticks.values[0]) / (max - min) * length;
    const double needed =
        horizontal ? ticks.max_label_width + 2.0 * style.pad : 2.0 * ticks.label_height;
    if (spacing >= needed) return ticks;
  }
}

const ElementData* FirstGrid(const FigureSpec& spec) {
  for (const ElementData* element : spec.elements) {
    if (element->kind == ElementKind::kGrid) return element;
  }
  return nullptr;
}

struct Margins {
  int left = 0, right = 0, top = 0, bottom = 0;
};

Margins ComputeMargins(const FigureSpec& spec, const Style& style, const Layout& layout) {
  const int tick_height = layout.x_ticks.label_height;
  const int label_height = TextSize("Ag", style.label).height;
  Margins margins;
  margins.top = spec.title.empty() ? style.pad + tick_height / 2
                                   : 2 * style.pad + TextSize(spec.title, style.title).height;
  margins.bottom = style.tick_length + style.pad / 2 + tick_height + style.pad +
                   (spec.x_label.empty() ? 0 : label_height + style.pad / 2);
  margins.left = style.pad + (spec.y_label.empty() ? 0 : label_height + style.pad) +
                 layout.y_ticks.max_label_width + style.pad / 2 + style.tick_length;
  const int last_label_width =
      layout.x_ticks.labels.empty() ? 0 : TextSize(layout.x_ticks.labels.back(), style.tick).width;
  margins.right = std::max(2 * style.pad, last_label_width / 2 + style.pad);
  if (layout.bar.grid != nullptr) {
    margins.right = 2 * style.pad + style.bar_width + style.tick_length + style.pad / 2 +
                    layout.bar.ticks.max_label_width + style.pad +
                    (layout.bar.grid->label.empty() ? 0 : label_height + style.pad);
  }
  return margins;
}

cv::Rect PlaceBox(const FigureSpec& spec, const AxisRanges& ranges, Margins margins) {
  if (spec.width - margins.left - margins.right < 8) margins.left = margins.right = 0;
  if (spec.height - margins.top - margins.bottom < 8) margins.top = margins.bottom = 0;
  cv::Rect box(margins.left, margins.top, std::max(1, spec.width - margins.left - margins.right),
               std::max(1, spec.height - margins.top - margins.bottom));
  if (spec.equal_aspect) {
    const double x_span = ranges.x_max - ranges.x_min, y_span = ranges.y_max - ranges.y_min;
    const double scale = std::min(box.width / x_span, box.height / y_span);  // pixels per unit
    const int width = std::clamp(static_cast<int>(std::lround(x_span * scale)), 1, box.width);
    const int height = std::clamp(static_cast<int>(std::lround(y_span * scale)), 1, box.height);
    box.x += (box.width - width) / 2;
    box.y += (box.height - height) / 2;
    box.width = width;
    box.height = height;
  }
  return box;
}

}  // namespace

Style MakeStyle(int width, int height) {
  const double factor = std::clamp(std::min(width, height) / 600.0, 0.6, 2.0);
  Style style;
  style.tick = {0.45 * factor, 1};
  style.legend = {0.45 * factor, 1};
  style.label = {0.55 * factor, 1};
  style.title = {0.65 * factor, factor >= 0.9 ? 2 : 1};
  style.pad = std::max(3, static_cast<int>(std::lround(8.0 * factor)));
  style.tick_length = std::max(3, static_cast<int>(std::lround(5.0 * factor)));
  style.bar_width = std::max(8, static_cast<int>(std::lround(16.0 * factor)));
  return style;
}

Layout ComputeLayout(const FigureSpec& spec, const AxisRanges& ranges, const Style& style) {
  Layout layout;
  layout.ranges = ranges;
  layout.bar.grid = FirstGrid(spec);
  if (layout.bar.grid != nullptr) {
    layout.bar.value_min = layout.bar.grid->value_min;
    layout.bar.value_max = layout.bar.grid->value_max;
    if (!(layout.bar.value_min < layout.bar.value_max)) {
      PadRange(0.0, &layout.bar.value_min, &layout.bar.value_max);
    }
  }
  // The margins depend on the tick labels, which depend on the box: settle in a few rounds.
  layout.box = cv::Rect(0, 0, spec.width, spec.height);
  for (int round = 0; round < 3; ++round) {
    layout.x_ticks = FittingTicks(ranges.x_min, ranges.x_max, layout.box.width, true, style);
    layout.y_ticks = FittingTicks(ranges.y_min, ranges.y_max, layout.box.height, false, style);
    if (layout.bar.grid != nullptr) {
      layout.bar.ticks =
          FittingTicks(layout.bar.value_min, layout.bar.value_max, layout.box.height, false, style);
    }
    layout.box = PlaceBox(spec, ranges, ComputeMargins(spec, style, layout));
  }
  layout.x_ticks = FittingTicks(ranges.x_min, ranges.x_max, layout.box.width, true, style);
  layout.y_ticks = FittingTicks(ranges.y_min, ranges.y_max, layout.box.height, false, style);
  if (layout.bar.grid != nullptr) {
    layout.bar.ticks =
        FittingTicks(layout.bar.value_min, layout.bar.value_max, layout.box.height, false, style);
    layout.bar.rect = cv::Rect(layout.box.x + layout.box.width + 2 * style.pad, layout.box.y,
                               style.bar_width, layout.box.height);
  }
  return layout;
}

PixelMapper::PixelMapper(const AxisRanges& ranges, cv::Size box)
    : ranges_(ranges), width_(box.width), height_(box.height) {}

double PixelMapper::X(double x) const {
  return (x - ranges_.x_min) / (ranges_.x_max - ranges_.x_min) * width_ - 0.5;
}

double PixelMapper::Y(double y) const {
  return (ranges_.y_max - y) / (ranges_.y_max - ranges_.y_min) * height_ - 0.5;
}

double PixelMapper::DataX(int column) const {
  return ranges_.x_min + (column + 0.5) / width_ * (ranges_.x_max - ranges_.x_min);
}

double PixelMapper::DataY(int row) const {
  return ranges_.y_max - (row + 0.5) / height_ * (ranges_.y_max - ranges_.y_min);
}

}  // namespace oasis::plot::internal
