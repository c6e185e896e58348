#include "oasis/planning/spatial_index.h"

#include <algorithm>
#include <cmath>

namespace oasis {

SpatialIndex::SpatialIndex(const SurveyRegion& region, const std::vector<Eigen::Vector3d>& positions,
                           double cell)
    : region_(region), cell_(cell) {
  coordinates_.reserve(positions.size());
  for (size_t k = 0; k < positions.size(); ++k) {
    coordinates_.push_back(region_.CoordinatesOf(positions[k]));
    const long long i = static_cast<long long>(std::floor(coordinates_.back().x() / cell_));
    const long long j = static_cast<long long>(std::floor(coordinates_.back().y() / cell_));
    cells_[Key(i, j)].push_back(static_cast<int>(k));
  }
}

std::vector<int> SpatialIndex::WithinRadius(const Eigen::Vector3d& point, double radius) const {
  const Eigen::Vector2d center = region_.CoordinatesOf(point);
  const long long i0 = static_cast<long long>(std::floor((center.x() - radius) / cell_));
  const long long i1 = static_cast<long long>(std::floor((center.x() + radius) / cell_));
  const long long j0 = static_cast<long long>(std::floor((center.y() - radius) / cell_));
  const long long j1 = static_cast<long long>(std::floor((center.y() + radius) / cell_));
  std::vector<int> found;
  for (long long i = i0; i <= i1; ++i) {
    for (long long j = j0; j <= j1; ++j) {
      auto it = cells_.find(Key(i, j));
      if (it == cells_.end()) continue;
      for (int k : it->second) {
        if ((coordinates_[k] - center).squaredNorm() < radius * radius) found.push_back(k);
      }
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace oasis
