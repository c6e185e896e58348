// SpatialIndex: the snapshot's keyframe positions in a survey region's plane, hashed on a grid of
// cell size `cell` so that the keyframes within a radius are found without scanning them all.
#pragma once

#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "oasis/planning/planning_problem.h"

namespace oasis {

class SpatialIndex {
 public:
  // Indexes `positions` (world) by their region coordinates. cell > 0.
  SpatialIndex(const SurveyRegion& region, const std::vector<Eigen::Vector3d>& positions,
               double cell);

  // Indices of the positions within `radius` of `point` in the region's plane, ascending.
  std::vector<int> WithinRadius(const Eigen::Vector3d& point, double radius) const;

 private:
  static long long Key(long long i, long long j) {
    return static_cast<long long>((static_cast<unsigned long long>(i) << 32) ^
                                  (static_cast<unsigned long long>(j) & 0xffffffffULL));
  }

  SurveyRegion region_;
  double cell_;
  std::vector<Eigen::Vector2d> coordinates_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace oasis
