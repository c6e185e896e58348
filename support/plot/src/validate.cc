// Checking a figure before it is drawn: its size, fixed ranges and each element's data shape.
#include <cmath>
#include <cstdint>
#include <sstream>

#include "render.h"

namespace oasis::plot::internal {
namespace {

constexpr int kMaxPixels = 10000;  // per side

std::string Number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

Status CheckRange(const char* axis, double min, double max) {
  const std::string range = std::string(axis) + " range [" + Number(min) + ", " + Number(max) + "]";
  if (!std::isfinite(min) || !std::isfinite(max)) {
    return InvalidArgumentError(range + " is not finite");
  }
  if (!(min < max)) return InvalidArgumentError(range + " is empty (min must be < max)");
  return Status::Ok();
}

Status CheckElement(const ElementData& element, int index) {
  const std::string name = DescribeElement(element, index);
  switch (element.kind) {
    case ElementKind::kLine:
    case ElementKind::kPoints:
      if (element.x.size() != element.y.size()) {
        return InvalidArgumentError(name + ": x has " + std::to_string(element.x.size()) +
                                    " values but y has " + std::to_string(element.y.size()));
      }
      return Status::Ok();
    case ElementKind::kGrid: {
      const Grid& grid = element.grid;
      if (grid.nx <= 0 || grid.ny <= 0) {
        return InvalidArgumentError(
            name + ": nx and ny must be positive (nx = " + std::to_string(grid.nx) +
            ", ny = " + std::to_string(grid.ny) + ")");
      }
      const std::int64_t expected = static_cast<std::int64_t>(grid.nx) * grid.ny;
      if (static_cast<std::int64_t>(grid.values.size()) != expected) {
        return InvalidArgumentError(name + ": has " + std::to_string(grid.values.size()) +
                                    " values, expected nx * ny = " + std::to_string(expected));
      }
      if (!std::isfinite(grid.x0) || !std::isfinite(grid.y0) || !std::isfinite(grid.dx) ||
          !std::isfinite(grid.dy) || !(grid.dx > 0.0) || !(grid.dy > 0.0)) {
        return InvalidArgumentError(
            name + ": x0, y0 must be finite and dx, dy finite and > 0 (x0 = " + Number(grid.x0) +
            ", y0 = " + Number(grid.y0) + ", dx = " + Number(grid.dx) +
            ", dy = " + Number(grid.dy) + ")");
      }
      if (!std::isfinite(element.value_min) || !std::isfinite(element.value_max) ||
          element.value_min > element.value_max) {
        return InvalidArgumentError(name + ": value range [" + Number(element.value_min) + ", " +
                                    Number(element.value_max) + "] is not finite or min > max");
      }
      return Status::Ok();
    }
    case ElementKind::kSegments:
    case ElementKind::kHorizontalLine:
      return Status::Ok();
  }
  return Status::Ok();
}

}  // namespace

std::string DescribeElement(const ElementData& element, int index) {
  const char* kind = "line";
  switch (element.kind) {
    case ElementKind::kLine:
      kind = "line";
      break;
    case ElementKind::kPoints:
      kind = "points";
      break;
    case ElementKind::kSegments:
      kind = "segments";
      break;
    case ElementKind::kHorizontalLine:
      kind = "horizontal line";
      break;
    case ElementKind::kGrid:
      kind = "grid";
      break;
  }
  if (element.label.empty()) return std::string(kind) + " #" + std::to_string(index + 1);
  return std::string(kind) + " '" + element.label + "'";
}

Status ValidateFigure(const FigureSpec& spec) {
  if (spec.width < 1 || spec.height < 1 || spec.width > kMaxPixels || spec.height > kMaxPixels) {
    return InvalidArgumentError("figure size " + std::to_string(spec.width) + " x " +
                                std::to_string(spec.height) + " pixels is out of range (1 to " +
                                std::to_string(kMaxPixels) + " per side)");
  }
  if (spec.fixed_x) OASIS_RETURN_IF_ERROR(CheckRange("x", spec.x_min, spec.x_max));
  if (spec.fixed_y) OASIS_RETURN_IF_ERROR(CheckRange("y", spec.y_min, spec.y_max));
  for (std::size_t i = 0; i < spec.elements.size(); ++i) {
    OASIS_RETURN_IF_ERROR(CheckElement(*spec.elements[i], static_cast<int>(i)));
  }
  return Status::Ok();
}

}  // namespace oasis::plot::internal
