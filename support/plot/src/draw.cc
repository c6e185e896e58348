// Drawing primitives: clipped solid/dashed lines, discs and text on an OpenCV image.
#include "draw.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <utility>

namespace oasis::plot::internal {
namespace {

constexpr int kShift = 4;  // sub-pixel bits of cv::line / cv::circle coordinates
constexpr double kSubpixel = 1 << kShift;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Point Fixed(cv::Point2d point) {
  return cv::Point(static_cast<int>(std::lround(point.x * kSubpixel)),
                   static_cast<int>(std::lround(point.y * kSubpixel)));
}

// Liang-Barsky: the parameters [t0, t1] of a + t (b - a) inside the rectangle; false if outside.
bool ClipParameters(cv::Point2d a, cv::Point2d b, double x_min, double y_min, double x_max,
                    double y_max, double* t0, double* t1) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - x_min, x_max - a.x, a.y - y_min, y_max - a.y};
  *t0 = 0.0;
  *t1 = 1.0;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0.0) {
      if (r > *t1) return false;
      *t0 = std::max(*t0, r);
    } else {
      if (r < *t0) return false;
      *t1 = std::min(*t1, r);
    }
  }
  return *t0 <= *t1;
}

double Magnitude(cv::Point2d point) { return std::max(std::abs(point.x), std::abs(point.y)); }

// Draws a -> b clipped to the canvas (with a margin for the line's width). For dashes, `phase`
// is the pattern position at a and is advanced by the segment's length. The clipped ends are
// computed from the endpoint nearer the canvas, so a far-away other end (an outlier mapped to
// 1e200 pixels) costs no precision.
void DrawClipped(cv::Mat& canvas, cv::Point2d a, cv::Point2d b, const cv::Scalar& color,
                 int thickness, bool dashed, double* phase) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (!std::isfinite(length)) return;
  const double start_phase = *phase;
  *phase += length;
  const bool reversed = Magnitude(a) > Magnitude(b);
  const cv::Point2d origin = reversed ? b : a, other = reversed ? a : b;
  const double margin = thickness + 2.0;
  double u0 = 0.0, u1 = 1.0;
  if (!ClipParameters(origin, other, -margin, -margin, canvas.cols - 1 + margin,
                      canvas.rows - 1 + margin, &u0, &u1)) {
    return;
  }
  const cv::Point2d direction = other - origin;
  cv::Point2d from = origin + u0 * direction, to = origin + u1 * direction;
  double offset = u0 * length;  // from a to `from` along the segment (only for the dash phase)
  if (reversed) {
    std::swap(from, to);
    offset = (1.0 - u1) * length;
  }
  const double visible = std::hypot(to.x - from.x, to.y - from.y);
  if (!dashed || visible == 0.0) {
    cv::line(canvas, Fixed(from), Fixed(to), color, thickness, cv::LINE_AA, kShift);
    return;
  }
  const double dash = 6.0 + 2.0 * thickness, gap = 4.0 + 1.5 * thickness, period = dash + gap;
  const double pattern_start = std::fmod(start_phase + offset, period);
  const cv::Point2d unit = (to - from) / visible;
  double s = 0.0;
  for (int guard = 0; s < visible && guard < 100000; ++guard) {
    const double within = std::fmod(pattern_start + s, period);
    if (within < dash) {
      const double e = std::min(visible, s + (dash - within));
      cv::line(canvas, Fixed(from + s * unit), Fixed(from + e * unit), color, thickness,
               cv::LINE_AA, kShift);
      s = e + 1e-9;
    } else {
      s += period - within;
    }
  }
}

bool Finite(cv::Point2d point) { return std::isfinite(point.x) && std::isfinite(point.y); }

}  // namespace

cv::Scalar Bgr(Color color) { return cv::Scalar(color.b, color.g, color.r); }

void DrawPolyline(cv::Mat& canvas, const std::vector<cv::Point2d>& points, const cv::Scalar& color,
                  int thickness, bool dashed) {
  double phase = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!Finite(points[i - 1]) || !Finite(points[i])) {
      phase = 0.0;
      continue;
    }
    DrawClipped(canvas, points[i - 1], points[i], color, thickness, dashed, &phase);
  }
}

void DrawLine(cv::Mat& canvas, cv::Point2d a, cv::Point2d b, const cv::Scalar& color, int thickness,
              bool dashed) {
  if (!Finite(a) || !Finite(b)) return;
  double phase = 0.0;
  DrawClipped(canvas, a, b, color, thickness, dashed, &phase);
}

void DrawDisc(cv::Mat& canvas, cv::Point2d center, int radius, const cv::Scalar& color) {
  if (!Finite(center)) return;
  if (center.x < -radius - 1 || center.y < -radius - 1 || center.x > canvas.cols + radius ||
      center.y > canvas.rows + radius) {
    return;
  }
  cv::circle(canvas, Fixed(center), static_cast<int>(radius * kSubpixel), color, cv::FILLED,
             cv::LINE_AA, kShift);
}

cv::Size TextSize(const std::string& text, const TextStyle& style) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, style.scale, style.thickness, &baseline);
  return cv::Size(size.width, size.height + baseline);
}

void DrawText(cv::Mat& canvas, const std::string& text, cv::Point top_left, const TextStyle& style,
              const cv::Scalar& color) {
  if (text.empty()) return;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, style.scale, style.thickness, &baseline);
  cv::putText(canvas, text, cv::Point(top_left.x, top_left.y + size.height), kFont, style.scale,
              color, style.thickness, cv::LINE_AA);
}

void DrawTextUpwards(cv::Mat& canvas, const std::string& text, cv::Point top_left,
                     const TextStyle& style) {
  if (text.empty()) return;
  const cv::Size size = TextSize(text, style);
  cv::Mat flat(size.height, size.width, canvas.type(), cv::Scalar::all(255));
  DrawText(flat, text, cv::Point(0, 0), style, cv::Scalar::all(0));
  cv::Mat turned;
  cv::rotate(flat, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  // Darkest-of compositing keeps whatever is already drawn under the text's white background.
  const cv::Rect target =
      cv::Rect(top_left, turned.size()) & cv::Rect(0, 0, canvas.cols, canvas.rows);
  if (target.empty()) return;
  const cv::Rect source(target.tl() - top_left, target.size());
  cv::Mat destination = canvas(target);
  cv::min(destination, turned(source), destination);
}

}  // namespace oasis::plot::internal
