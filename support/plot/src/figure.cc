// Figure: the settings and elements a caller adds, and the PNG output of one figure or a row.
#include "oasis/plot/figure.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <utility>

#include "figure_spec.h"
#include "render.h"

namespace oasis::plot {
namespace {

using internal::ElementData;
using internal::ElementKind;

constexpr int kMaxLineWidth = 64;  // pixels; thicknesses and radii are clamped to [1, this]

int ClampWidth(int pixels) { return std::clamp(pixels, 1, kMaxLineWidth); }

}  // namespace

Figure::Figure(int width_pixels, int height_pixels)
    : width_(width_pixels), height_(height_pixels) {}

Figure& Figure::SetTitle(std::string title) {
  title_ = std::move(title);
  return *this;
}

Figure& Figure::SetXLabel(std::string label) {
  x_label_ = std::move(label);
  return *this;
}

Figure& Figure::SetYLabel(std::string label) {
  y_label_ = std::move(label);
  return *this;
}

Figure& Figure::SetXRange(double min, double max) {
  fixed_x_ = true;
  x_min_ = min;
  x_max_ = max;
  return *this;
}

Figure& Figure::SetYRange(double min, double max) {
  fixed_y_ = true;
  y_min_ = min;
  y_max_ = max;
  return *this;
}

Figure& Figure::SetEqualAspect(bool equal) {
  equal_aspect_ = equal;
  return *this;
}

Figure& Figure::AddLine(std::string label, std::vector<double> x, std::vector<double> y,
                        Color color, int thickness, bool dashed) {
  auto element = std::make_shared<Element>();
  ElementData& data = element->data;
  data.kind = ElementKind::kLine;
  data.label = std::move(label);
  data.x = std::move(x);
  data.y = std::move(y);
  data.color = color;
  data.thickness = ClampWidth(thickness);
  data.dashed = dashed;
  elements_.push_back(std::move(element));
  return *this;
}

Figure& Figure::AddPoints(std::string label, std::vector<double> x, std::vector<double> y,
                          Color color, int radius) {
  auto element = std::make_shared<Element>();
  ElementData& data = element->data;
  data.kind = ElementKind::kPoints;
  data.label = std::move(label);
  data.x = std::move(x);
  data.y = std::move(y);
  data.color = color;
  data.radius = ClampWidth(radius);
  elements_.push_back(std::move(element));
  return *this;
}

Figure& Figure::AddSegments(std::string label, std::vector<Segment> segments, Color color,
                            int thickness) {
  auto element = std::make_shared<Element>();
  ElementData& data = element->data;
  data.kind = ElementKind::kSegments;
  data.label = std::move(label);
  data.segments = std::move(segments);
  data.color = color;
  data.thickness = ClampWidth(thickness);
  elements_.push_back(std::move(element));
  return *this;
}

Figure& Figure::AddHorizontalLine(std::string label, double y, Color color, bool dashed) {
  auto element = std::make_shared<Element>();
  ElementData& data = element->data;
  data.kind = ElementKind::kHorizontalLine;
  data.label = std::move(label);
  data.level = y;
  data.color = color;
  data.thickness = 1;
  data.dashed = dashed;
  elements_.push_back(std::move(element));
  return *this;
}

Figure& Figure::AddGrid(std::string label, Grid grid, double value_min, double value_max) {
  auto element = std::make_shared<Element>();
  ElementData& data = element->data;
  data.kind = ElementKind::kGrid;
  data.label = std::move(label);
  data.grid = std::move(grid);
  data.value_min = value_min;
  data.value_max = value_max;
  elements_.push_back(std::move(element));
  return *this;
}

Status Figure::WritePng(const std::string& path) const {
  OASIS_ASSIGN_OR_RETURN(const cv::Mat image, internal::RenderFigure(FigureAccess::Spec(*this)));
  return internal::WritePngImage(image, path);
}

Status WritePngRow(const std::vector<const Figure*>& figures, const std::string& path) {
  if (figures.empty()) return InvalidArgumentError("no figures to write to " + path);
  std::vector<cv::Mat> images;
  int height = 0;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const std::string context = "figure " + std::to_string(i);
    if (figures[i] == nullptr) return InvalidArgumentError(context + " is null");
    StatusOr<cv::Mat> image = internal::RenderFigure(FigureAccess::Spec(*figures[i]));
    if (!image.ok()) return image.status().WithContext(context);
    height = std::max(height, image->rows);
    images.push_back(std::move(image).value());
  }
  for (cv::Mat& image : images) {
    if (image.rows < height) {
      cv::Mat padded;
      cv::copyMakeBorder(image, padded, 0, height - image.rows, 0, 0, cv::BORDER_CONSTANT,
                         cv::Scalar::all(255));
      image = padded;
    }
  }
  cv::Mat row;
  try {
    cv::hconcat(images, row);
  } catch (const cv::Exception& error) {
    return InternalError("cannot compose the row of figures for " + path + ": " + error.what());
  }
  return internal::WritePngImage(row, path);
}

internal::FigureSpec FigureAccess::Spec(const Figure& figure) {
  internal::FigureSpec spec;
  spec.width = figure.width_;
  spec.height = figure.height_;
  spec.title = figure.title_;
  spec.x_label = figure.x_label_;
  spec.y_label = figure.y_label_;
  spec.fixed_x = figure.fixed_x_;
  spec.fixed_y = figure.fixed_y_;
  spec.equal_aspect = figure.equal_aspect_;
  spec.x_min = figure.x_min_;
  spec.x_max = figure.x_max_;
  spec.y_min = figure.y_min_;
  spec.y_max = figure.y_max_;
  for (const auto& element : figure.elements_) spec.elements.push_back(&element->data);
  return spec;
}

}  // namespace oasis::plot
