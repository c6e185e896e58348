// The colours: the series cycle (tab10-like) and the viridis-like map of grids, interpolated
// linearly between public anchor colours of the viridis map.
#include <algorithm>
#include <array>
#include <cmath>

#include "oasis/plot/figure.h"

namespace oasis::plot {
namespace {

constexpr std::array<Color, 10> kSeriesCycle = {{
    {31, 119, 180},   // blue
    {255, 127, 14},   // orange
    {44, 160, 44},    // green
    {214, 39, 40},    // red
    {148, 103, 189},  // purple
    {140, 86, 75},    // brown
    {227, 119, 194},  // pink
    {127, 127, 127},  // gray
    {188, 189, 34},   // olive
    {23, 190, 207},   // cyan
}};

// Viridis at fractions 0, 1/8, ..., 1.
constexpr std::array<Color, 9> kMapAnchors = {{
    {68, 1, 84},
    {71, 44, 122},
    {59, 81, 139},
    {44, 113, 142},
    {33, 144, 141},
    {39, 173, 129},
    {92, 200, 99},
    {170, 220, 50},
    {253, 231, 37},
}};

std::uint8_t Mix(std::uint8_t a, std::uint8_t b, double weight) {
  return static_cast<std::uint8_t>(std::lround(a + (b - a) * weight));
}

}  // namespace

Color SeriesColor(int index) {
  const int size = static_cast<int>(kSeriesCycle.size());
  return kSeriesCycle[((index % size) + size) % size];
}

Color MapColor(double fraction) {
  if (!(fraction > 0.0)) return kMapAnchors.front();  // also NaN
  if (fraction >= 1.0) return kMapAnchors.back();
  const double position = fraction * (kMapAnchors.size() - 1);
  const int below = std::min(static_cast<int>(position), static_cast<int>(kMapAnchors.size()) - 2);
  const double weight = position - below;
  const Color& a = kMapAnchors[below];
  const Color& b = kMapAnchors[below + 1];
  return Color{Mix(a.r, b.r, weight), Mix(a.g, b.g, weight), Mix(a.b, b.b, weight)};
}

}  // namespace oasis::plot
