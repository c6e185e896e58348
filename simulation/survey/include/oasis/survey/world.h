// World: the simulated truth of a scenario — where the vehicle is for a chart position, what its
// camera sees (the true saliency map) and whether two images really register (the true
// registration model). The SLAM side and the planner never read it; they see only the sensors.
#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "oasis/base/pose3.h"
#include "oasis/planning/planning_problem.h"
#include "oasis/planning/saliency_gp.h"
#include "oasis/survey/scenario.h"

namespace oasis::survey {

class World {
 public:
  // `scenario` must be valid (Scenario::Validate).
  explicit World(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }

  // The vehicle's position when its camera looks at chart point (u, v) (scenario.h's layout).
  Eigen::Vector3d PositionAt(double u, double v) const;
  // The chart point a vehicle at `position` looks at (the inverse of PositionAt, projecting).
  Eigen::Vector2d ChartOf(const Eigen::Vector3d& position) const;
  // The attitude the vehicle holds: level, heading 0 (seafloor) or facing the hull (+90°).
  Eigen::Quaterniond NominalRotation() const;
  // T_v_c: the camera looks down (seafloor) or forward at the hull.
  Pose3 CameraExtrinsic() const;
  // How the tracklines lie for the saliency GP's metric (docs: SurveyPlane).
  SurveyPlane GpSurveyPlane() const;
  // Pictures show the survey as seen by the camera: the seafloor from above (world x, y) or the
  // hull face-on (world x, z). MapOf gives a position's picture coordinates, PositionOnMap the
  // vehicle position imaging a picture point, MapLabel the axes' names.
  Eigen::Vector2d MapOf(const Eigen::Vector3d& position) const;
  Eigen::Vector3d PositionOnMap(const Eigen::Vector2d& map_point) const;
  std::string MapLabel(int axis) const;
  // The imaged surface (rendered imagery): the point of the seafloor (`altitude` below the
  // survey depth) or of the hull plane (world y = 0) at picture coordinates `map_point`, and the
  // distance from the nominal camera to it.
  Eigen::Vector3d SurfacePoint(const Eigen::Vector2d& map_point) const;
  double CameraRange() const;
  // The true saliency of the surface at picture coordinates `map_point`.
  double TrueSaliencyOnMap(const Eigen::Vector2d& map_point) const;

  // The true local saliency at chart point (u, v): the last patch containing it, else the
  // background.
  double TrueSaliency(double u, double v) const;
  // The true local saliency of what a vehicle at `position` images (TrueSaliency at ChartOf).
  double TrueSaliencyAt(const Eigen::Vector3d& position) const;
  // The true probability that images of true saliencies s_a and s_b register (when they overlap).
  double RegistrationProbability(double saliency_a, double saliency_b) const;
  // Whether images taken at true vehicle positions a and b overlap (chart distance < footprint).
  bool Overlap(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

 private:
  Scenario scenario_;
};

}  // namespace oasis::survey
