#include "oasis/survey/world.h"

#include <algorithm>
#include <cmath>

#include "oasis/planning/camera_mount.h"

namespace oasis::survey {

World::World(Scenario scenario) : scenario_(std::move(scenario)) {}

Eigen::Vector3d World::PositionAt(double u, double v) const {
  if (scenario_.kind == SurveyKind::kSeafloor) return Eigen::Vector3d(u, v, -scenario_.depth);
  return Eigen::Vector3d(u, -scenario_.standoff, -(scenario_.depth + v));
}

Eigen::Vector2d World::ChartOf(const Eigen::Vector3d& position) const {
  if (scenario_.kind == SurveyKind::kSeafloor) return position.head<2>();
  return Eigen::Vector2d(position.x(), -position.z() - scenario_.depth);
}

Eigen::Quaterniond World::NominalRotation() const {
  if (scenario_.kind == SurveyKind::kSeafloor) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
}

Pose3 World::CameraExtrinsic() const {
  return oasis::CameraExtrinsic(scenario_.kind == SurveyKind::kSeafloor ? CameraMount::kDown
                                                                        : CameraMount::kForward);
}

SurveyRegion World::Region(double margin) const {
  SurveyRegion region;
  const double u0 = -margin, v0 = -margin;
  region.length_u = scenario_.length_u + 2.0 * margin;
  region.length_v = scenario_.length_v + 2.0 * margin;
  region.origin = PositionAt(u0, v0);
  region.axis_u = Eigen::Vector3d::UnitX();
  // Chart v grows along world y (seafloor) or downwards (hull).
  region.axis_v = scenario_.kind == SurveyKind::kSeafloor ? Eigen::Vector3d::UnitY()
                                                          : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
  return region;
}

double World::TrueSaliency(double u, double v) const {
  for (auto it = scenario_.patches.rbegin(); it != scenario_.patches.rend(); ++it) {
    if (u >= it->u_min && u <= it->u_max && v >= it->v_min && v <= it->v_max) return it->saliency;
  }
  return scenario_.background_saliency;
}

double World::RegistrationProbability(double saliency_a, double saliency_b) const {
  const double s = std::min(saliency_a, saliency_b);
  return scenario_.registration_max /
         (1.0 + std::exp(-scenario_.registration_steepness * (s - scenario_.registration_midpoint)));
}

bool World::Overlap(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return (ChartOf(a) - ChartOf(b)).norm() < scenario_.footprint;
}

}  // namespace oasis::survey
