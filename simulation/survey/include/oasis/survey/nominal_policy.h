// NominalPolicy: the open-loop exploration policy — boustrophedon tracklines over the chart,
// as a polyline of world positions with arc length s. Trackline k runs along u at v = k·Δh,
// forward on even k and backward on odd k, joined by short cross-track legs.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "oasis/survey/world.h"

namespace oasis::survey {

class NominalPolicy {
 public:
  explicit NominalPolicy(const World& world);

  double length() const { return arc_.back(); }
  int num_tracklines() const { return static_cast<int>(trackline_end_.size()); }
  // Arc lengths where trackline k starts and ends.
  double TracklineStart(int k) const { return trackline_start_[k]; }
  double TracklineEnd(int k) const { return trackline_end_[k]; }
  // The trackline that s lies on or, on a cross-track leg, the one just finished.
  int TracklineAt(double s) const;

  // The position at arc length s, clamped to [0, length()].
  Eigen::Vector3d PointAt(double s) const;
  // The policy's corners strictly between s and s_end, then the point at s_end: the waypoints of
  // the policy from s to s_end (straight between them).
  std::vector<Eigen::Vector3d> PathBetween(double s, double s_end) const;

 private:
  std::vector<Eigen::Vector3d> corners_;
  std::vector<double> arc_;  // arc length at each corner
  std::vector<double> trackline_start_, trackline_end_;
};

}  // namespace oasis::survey
