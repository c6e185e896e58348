// A small seafloor survey for planner tests: keyframes on back-and-forth tracklines at the true
// poses (so every measurement is at its maximum-likelihood value), odometry, depth and attitude
// factors, a prior on the first keyframe, camera registrations between adjacent tracklines where
// the imagery is salient, and a planning problem at the end of the last trackline.
#pragma once

#include <memory>
#include <vector>

#include "oasis/core/pose_graph.h"
#include "oasis/planning/link_model.h"
#include "oasis/planning/planning_problem.h"
#include "oasis/planning/saliency_gp.h"
#include "oasis/planning/sensor_model.h"

namespace oasis::testing {

struct SurveyFixtureOptions {
  int tracklines = 3;
  int keyframes_per_trackline = 13;  // 0.5 m apart: 6 m tracklines
  double keyframe_spacing = 0.5;
  double trackline_spacing = 2.0;
  // Keyframes with x < salient_x_end have saliency 0.9 (0.1 elsewhere); 0 makes none salient.
  double salient_x_end = 2.5;
  double depth = -5.0;
  double footprint_radius = 2.5;
};

struct SurveyFixture {
  PoseGraph graph;
  std::vector<Pose3> keyframes;
  std::vector<double> saliency;
  PlanningProblem problem;  // snapshot of `graph`, trained GP, prior link model
};

// The down-looking camera: optical axis along the vehicle's −z.
Pose3 DownLookingCamera();
// The fixture's sensors (SensorModel's defaults, attitude 1/√1e5 rad) and their information.
SensorModel FixtureSensors();
Matrix6d OdometryInformation();
Eigen::Matrix<double, 5, 5> RegistrationInformation();

// The fixture's link model: a prior that expects registrations between moderately textured
// images, 0.05 + 0.9·smoothstep(√(S_t·S_v)) (more generous than DefaultLinkPrior, so that the
// planner tests' paths near the salient keyframes propose registrations).
std::shared_ptr<const LinkModel> GenerousLinkModel();
// A link model whose P_L is `probability` everywhere (a constant prior table).
std::shared_ptr<const LinkModel> ConstantLinkModel(double probability);

std::unique_ptr<SurveyFixture> MakeSurveyFixture(const SurveyFixtureOptions& options = {});

}  // namespace oasis::testing
