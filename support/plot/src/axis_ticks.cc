// Axis range padding and 1-2-5 tick steps with their labels.
#include "axis_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace oasis::plot::internal {
namespace {

constexpr int kMaxTicks = 200;

// 1, 2 or 5 times a power of ten, the nearest such step to `raw` (> 0).
double NiceStep(double raw) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalized = raw / magnitude;
  if (normalized < 1.5) return magnitude;
  if (normalized < 3.5) return 2.0 * magnitude;
  if (normalized < 7.5) return 5.0 * magnitude;
  return 10.0 * magnitude;
}

}  // namespace

void PadRange(double fraction, double* min, double* max) {
  const double span = *max - *min;
  if (span > 0.0 && std::isfinite(span)) {
    *min -= fraction * span;
    *max += fraction * span;
    return;
  }
  const double value = *min;
  const double half = value != 0.0 ? 0.05 * std::abs(value) : 0.5;
  *min = value - half;
  *max = value + half;
}

std::vector<double> NiceTicks(double min, double max, int target_count, double* step) {
  *step = 0.0;
  std::vector<double> ticks;
  const double span = max - min;
  if (!std::isfinite(min) || !std::isfinite(max) || !(span > 0.0) || !std::isfinite(span)) {
    return ticks;
  }
  *step = NiceStep(span / std::max(1, target_count));
  const double first = std::ceil(min / *step - 1e-9);
  for (int k = 0; k < kMaxTicks; ++k) {
    double value = (first + k) * *step;
    if (value > max + 1e-9 * *step) break;
    if (std::abs(value) < 1e-9 * *step) value = 0.0;  // no "-0"
    ticks.push_back(value);
  }
  return ticks;
}

std::vector<std::string> TickLabels(const std::vector<double>& ticks, double step) {
  std::vector<std::string> labels;
  if (ticks.empty() || !(step > 0.0)) return labels;
  double largest = 0.0;
  for (double tick : ticks) largest = std::max(largest, std::abs(tick));
  // Digits after the point that the step needs (a 1-2-5 step has one significant digit).
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  const bool scientific = largest >= 1e6 || decimals > 4;
  int significant = 0;  // scientific: digits after the mantissa's point
  if (scientific && largest > 0.0) {
    significant = static_cast<int>(std::floor(std::log10(largest)) - std::floor(std::log10(step)));
    significant = std::clamp(significant, 0, 6);
  }
  char text[64];
  for (double tick : ticks) {
    if (scientific && tick != 0.0) {
      std::snprintf(text, sizeof(text), "%.*e", significant, tick);
    } else {
      std::snprintf(text, sizeof(text), "%.*f", scientific ? 0 : decimals, tick);
    }
    labels.emplace_back(text);
  }
  return labels;
}

}  // namespace oasis::plot::internal
