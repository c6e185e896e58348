#include "oasis/survey/nominal_policy.h"

#include <algorithm>

namespace oasis::survey {

NominalPolicy::NominalPolicy(const World& world) {
  const Scenario& scenario = world.scenario();
  const std::vector<double> offsets = scenario.TracklineOffsets();
  for (size_t k = 0; k < offsets.size(); ++k) {
    const bool forward = k % 2 == 0;
    const double u_begin = forward ? 0.0 : scenario.length_u;
    const double u_end = forward ? scenario.length_u : 0.0;
    const Eigen::Vector3d begin = world.PositionAt(u_begin, offsets[k]);
    const Eigen::Vector3d end = world.PositionAt(u_end, offsets[k]);
    if (corners_.empty()) {
      corners_.push_back(begin);
      arc_.push_back(0.0);
    } else {
      arc_.push_back(arc_.back() + (begin - corners_.back()).norm());
      corners_.push_back(begin);
    }
    trackline_start_.push_back(arc_.back());
    arc_.push_back(arc_.back() + (end - begin).norm());
    corners_.push_back(end);
    trackline_end_.push_back(arc_.back());
  }
}

int NominalPolicy::TracklineAt(double s) const {
  int k = 0;
  while (k + 1 < num_tracklines() && s >= trackline_start_[k + 1]) ++k;
  return k;
}

Eigen::Vector3d NominalPolicy::PointAt(double s) const {
  s = std::clamp(s, 0.0, length());
  const auto upper = std::upper_bound(arc_.begin(), arc_.end(), s);
  if (upper == arc_.end()) return corners_.back();
  const size_t i = static_cast<size_t>(upper - arc_.begin());  // arc_[i - 1] <= s < arc_[i]
  const double t = (s - arc_[i - 1]) / (arc_[i] - arc_[i - 1]);
  return corners_[i - 1] + t * (corners_[i] - corners_[i - 1]);
}

std::vector<Eigen::Vector3d> NominalPolicy::PathBetween(double s, double s_end) const {
  std::vector<Eigen::Vector3d> path;
  s_end = std::min(s_end, length());
  for (size_t i = 0; i < arc_.size(); ++i) {
    if (arc_[i] > s + 1e-9 && arc_[i] < s_end - 1e-9) path.push_back(corners_[i]);
  }
  path.push_back(PointAt(s_end));
  return path;
}

}  // namespace oasis::survey
