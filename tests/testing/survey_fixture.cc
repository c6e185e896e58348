#include "testing/survey_fixture.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "oasis/factors/attitude_factor.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/factors/depth_factor.h"
#include "oasis/planning/camera_mount.h"
#include "oasis/planning/saliency_gp_fit.h"
#include "oasis/plugins/active_slam_settings.h"

namespace oasis::testing {

Pose3 DownLookingCamera() { return CameraExtrinsic(CameraMount::kDown); }

SensorModel FixtureSensors() {
  SensorModel sensors;
  sensors.odometry_sigma = {0.05, 0.05, 0.01, 0.002, 0.002, 0.01};  // per 0.5 m step
  sensors.registration_sigma = {0.02, 0.02, 0.01};
  sensors.depth_sigma = 0.01;
  sensors.attitude_sigma = 0.0031622776601683794;  // 1/√1e5
  return sensors;
}

Matrix6d OdometryInformation() { return FixtureSensors().OdometryInformation(); }

Eigen::Matrix<double, 5, 5> RegistrationInformation() {
  return FixtureSensors().RegistrationInformation();
}

std::unique_ptr<SurveyFixture> MakeSurveyFixture(const SurveyFixtureOptions& options) {
  auto fixture = std::make_unique<SurveyFixture>();
  const int per_line = options.keyframes_per_trackline;
  for (int line = 0; line < options.tracklines; ++line) {
    for (int k = 0; k < per_line; ++k) {
      const int along = line % 2 == 0 ? k : per_line - 1 - k;
      fixture->keyframes.push_back(
          Pose3(Eigen::Vector3d(along * options.keyframe_spacing, line * options.trackline_spacing,
                                options.depth),
                Eigen::Quaterniond::Identity()));
      fixture->saliency.push_back(
          fixture->keyframes.back().translation.x() < options.salient_x_end ? 0.9 : 0.1);
    }
  }
  PoseGraph& graph = fixture->graph;
  const int n = static_cast<int>(fixture->keyframes.size());
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(graph.AddNode(i, fixture->keyframes[i], NodeMetadata{double(i), fixture->saliency[i]})
                    .ok());
    auto depth = DepthFactor::Create(options.depth, FixtureSensors().DepthInformation());
    auto attitude = AttitudeFactor::Create(0.0, 0.0, FixtureSensors().AttitudeInformation());
    EXPECT_TRUE(graph.AddFactor(std::make_shared<DepthFactor>(*depth), {i}).ok());
    EXPECT_TRUE(graph.AddFactor(std::make_shared<AttitudeFactor>(*attitude), {i}).ok());
    if (i > 0) {
      const Pose3 step = fixture->keyframes[i - 1].Inverse() * fixture->keyframes[i];
      const double length = std::max(step.translation.norm(), 1e-3);
      EXPECT_TRUE(graph.AddRelativePose(i - 1, i, step,
                                        OdometryInformation() * (options.keyframe_spacing / length))
                      .ok());
    }
  }
  EXPECT_TRUE(graph.AddPrior(0, fixture->keyframes[0], Matrix6d::Identity() * 1e6).ok());
  // Registrations between salient keyframes of adjacent tracklines facing each other.
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const int line_i = i / per_line, line_j = j / per_line;
      if (line_j != line_i + 1 || fixture->saliency[i] < 0.5 || fixture->saliency[j] < 0.5) continue;
      const Eigen::Vector3d offset = fixture->keyframes[j].translation - fixture->keyframes[i].translation;
      if (std::abs(offset.x()) > 1e-9) continue;
      auto measured = CameraRegistrationFactor::Predict(fixture->keyframes[i], fixture->keyframes[j],
                                                        DownLookingCamera());
      EXPECT_TRUE(measured.ok());
      auto factor = CameraRegistrationFactor::Create(*measured, RegistrationInformation(),
                                                     DownLookingCamera());
      EXPECT_TRUE(graph.AddFactor(std::make_shared<CameraRegistrationFactor>(*factor), {i, j}).ok());
    }
  }

  auto snapshot = graph.TakeSnapshot();
  EXPECT_TRUE(snapshot.ok()) << snapshot.status().ToString();
  PlanningInputs inputs;
  inputs.snapshot = *snapshot;
  inputs.current_node = n - 1;
  // The nominal policy: across to the next trackline, then along it.
  const Pose3& last = fixture->keyframes.back();
  const double direction = options.tracklines % 2 == 0 ? 1.0 : -1.0;  // next line's heading in x
  for (int k = 1; k <= 4; ++k) {
    inputs.lookahead.emplace_back(last.translation + Eigen::Vector3d(0.0, 0.5 * k, 0.0),
                                  last.rotation);
  }
  for (int k = 1; k <= 4; ++k) {
    inputs.lookahead.emplace_back(
        inputs.lookahead[3].translation + Eigen::Vector3d(direction * 0.5 * k, 0.0, 0.0),
        last.rotation);
  }

  ActiveSlamSettings settings;
  settings.gp.keyframe_spacing = options.keyframe_spacing;
  settings.gp.trackline_spacing = options.trackline_spacing;
  std::vector<Eigen::Vector3d> positions;
  for (const Pose3& keyframe : fixture->keyframes) positions.push_back(keyframe.translation);
  auto fitted = FitSaliencyGpHyperparameters(settings.gp, positions, fixture->saliency,
                                             SaliencyGpFitOptions{});
  EXPECT_TRUE(fitted.ok()) << fitted.status().ToString();
  auto gp = SaliencyGp::Create(*fitted);
  EXPECT_TRUE(gp.ok());
  EXPECT_TRUE(gp->Train(positions, fixture->saliency).ok());
  inputs.saliency = std::make_shared<SaliencyGp>(std::move(gp).value());
  inputs.link_model = GenerousLinkModel();

  settings.camera = CameraMount::kDown;
  settings.footprint = options.footprint_radius;
  settings.sensors = FixtureSensors();
  // The tracklines' rectangle, in the plane of the current pose.
  settings.region = std::array<double, 4>{0.0, 0.0, (per_line - 1) * options.keyframe_spacing,
                                          options.tracklines * options.trackline_spacing};
  auto problem = MakePlanningProblem(settings, std::move(inputs));
  if (!problem.ok()) {
    ADD_FAILURE() << problem.status().ToString();
    return fixture;
  }
  fixture->problem = std::move(problem).value();
  return fixture;
}

std::shared_ptr<const LinkModel> GenerousLinkModel() {
  LinkModelOptions options;
  auto table = SampleLinkPrior(options.bins, [](double a, double b) {
    const double x = std::sqrt(std::clamp(a, 0.0, 1.0) * std::clamp(b, 0.0, 1.0));
    return 0.05 + 0.9 * x * x * (3.0 - 2.0 * x);
  });
  EXPECT_TRUE(table.ok());
  options.prior_table = *table;
  auto model = LinkModel::Create(options);
  EXPECT_TRUE(model.ok());
  return std::make_shared<LinkModel>(std::move(model).value());
}

std::shared_ptr<const LinkModel> ConstantLinkModel(double probability) {
  LinkModelOptions options;
  options.prior_table = Eigen::MatrixXd::Constant(options.bins, options.bins, probability);
  auto model = LinkModel::Create(options);
  EXPECT_TRUE(model.ok());
  return std::make_shared<LinkModel>(std::move(model).value());
}

}  // namespace oasis::testing
