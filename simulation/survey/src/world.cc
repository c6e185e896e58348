#include "oasis/survey/world.h"

#include <algorithm>
#include <cmath>

#include "oasis/planning/camera_mount.h"

namespace oasis::survey {

World::World(Scenario scenario) : scenario_(std::move(scenario)) {}

namespace {

bool VerticalLanes(const Scenario& scenario) {
  return scenario.kind == SurveyKind::kHull && scenario.hull_tracklines == HullTracklines::kVertical;
}

}  // namespace

Eigen::Vector3d World::PositionAt(double u, double v) const {
  if (scenario_.kind == SurveyKind::kSeafloor) return Eigen::Vector3d(u, v, -scenario_.depth);
  if (VerticalLanes(scenario_)) return Eigen::Vector3d(v, -scenario_.standoff, -(scenario_.depth + u));
  return Eigen::Vector3d(u, -scenario_.standoff, -(scenario_.depth + v));
}

Eigen::Vector2d World::ChartOf(const Eigen::Vector3d& position) const {
  if (scenario_.kind == SurveyKind::kSeafloor) return position.head<2>();
  if (VerticalLanes(scenario_)) return Eigen::Vector2d(-position.z() - scenario_.depth, position.x());
  return Eigen::Vector2d(position.x(), -position.z() - scenario_.depth);
}

SurveyPlane World::GpSurveyPlane() const {
  if (scenario_.kind == SurveyKind::kSeafloor) return SurveyPlane::kHorizontal;
  return VerticalLanes(scenario_) ? SurveyPlane::kVerticalLanes : SurveyPlane::kVertical;
}

Eigen::Vector2d World::MapOf(const Eigen::Vector3d& position) const {
  if (scenario_.kind == SurveyKind::kSeafloor) return position.head<2>();
  return Eigen::Vector2d(position.x(), position.z());
}

Eigen::Vector3d World::PositionOnMap(const Eigen::Vector2d& map_point) const {
  if (scenario_.kind == SurveyKind::kSeafloor) return Eigen::Vector3d(map_point.x(), map_point.y(), -scenario_.depth);
  return Eigen::Vector3d(map_point.x(), -scenario_.standoff, map_point.y());
}

std::string World::MapLabel(int axis) const {
  if (scenario_.kind == SurveyKind::kSeafloor) return axis == 0 ? "x (m)" : "y (m)";
  return axis == 0 ? "x, along the hull (m)" : "z, up (m)";
}

Eigen::Vector3d World::SurfacePoint(const Eigen::Vector2d& map_point) const {
  if (scenario_.kind == SurveyKind::kSeafloor) {
    return Eigen::Vector3d(map_point.x(), map_point.y(), -(scenario_.depth + scenario_.altitude));
  }
  return Eigen::Vector3d(map_point.x(), 0.0, map_point.y());
}

double World::CameraRange() const {
  return scenario_.kind == SurveyKind::kSeafloor ? scenario_.altitude : scenario_.standoff;
}

double World::TrueSaliencyOnMap(const Eigen::Vector2d& map_point) const {
  const Eigen::Vector2d chart = ChartOf(PositionOnMap(map_point));
  return TrueSaliency(chart.x(), chart.y());
}

Eigen::Quaterniond World::NominalRotation() const {
  if (scenario_.kind == SurveyKind::kSeafloor) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
}

Pose3 World::CameraExtrinsic() const {
  return oasis::CameraExtrinsic(scenario_.kind == SurveyKind::kSeafloor ? CameraMount::kDown
                                                                        : CameraMount::kForward);
}

double World::TrueSaliency(double u, double v) const {
  for (auto it = scenario_.patches.rbegin(); it != scenario_.patches.rend(); ++it) {
    if (u >= it->u_min && u <= it->u_max && v >= it->v_min && v <= it->v_max) return it->saliency;
  }
  return scenario_.background_saliency;
}

double World::TrueSaliencyAt(const Eigen::Vector3d& position) const {
  const Eigen::Vector2d chart = ChartOf(position);
  return TrueSaliency(chart.x(), chart.y());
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
