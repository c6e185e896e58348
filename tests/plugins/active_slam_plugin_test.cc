#include "oasis/plugins/active_slam_plugin.h"

#include <gtest/gtest.h>

#include <cmath>

#include "oasis/plugins/plugin_host.h"
#include "oasis/plugins/plugin_loader.h"
#include "oasis/plugins/plugin_registry.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

PluginConfig SmallEventConfig() {
  auto config = PluginConfig::Parse(
      "iterations = 10\nbudget_ms = 0\nmax_revisit_distance = 12\nmax_edge_length = 1.5\n"
      "near_radius = 1.6\n"
      "footprint = 2.5\nuncertainty_threshold = 0.0004\nseed = 3\n");
  EXPECT_TRUE(config.ok()) << config.status().ToString();
  return *config;
}

TEST(ActiveSlamPluginTest, IsABuiltinPlugin) {
  PluginRegistry registry;
  ASSERT_TRUE(RegisterBuiltinPlugins(&registry).ok());
  EXPECT_TRUE(registry.Contains("active_slam"));
  auto plugin = registry.Create("active_slam");
  ASSERT_TRUE(plugin.ok());
  EXPECT_EQ((*plugin)->name(), "active_slam");
}

TEST(ActiveSlamPluginTest, PlansThroughTheHostOnTheLatestSnapshot) {
  auto fixture = testing::MakeSurveyFixture();
  PluginRegistry registry;
  ASSERT_TRUE(RegisterBuiltinPlugins(&registry).ok());
  PluginHost host;
  auto plugin = registry.Create("active_slam");
  ASSERT_TRUE(plugin.ok());
  ASSERT_TRUE(host.Add(std::move(plugin).value(), SmallEventConfig()).ok());
  ASSERT_TRUE(host.StartAll().ok());
  ActiveSlamPlugin* active = host.Find<ActiveSlamPlugin>("active_slam");
  ASSERT_NE(active, nullptr);
  const NodeId current = fixture->problem.current_node;
  EXPECT_EQ(active->Plan(current, fixture->problem.lookahead).status().code(),
            StatusCode::kFailedPrecondition);

  host.Dispatch(fixture->problem.snapshot);
  ASSERT_EQ(host.num_enabled(), 1) << host.states()[0].ToString();
  ASSERT_NE(active->saliency(), nullptr);
  auto plan = active->Plan(current, fixture->problem.lookahead);
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  EXPECT_EQ(plan->stats.iterations, 10);
  EXPECT_FALSE(plan->path.empty());
  EXPECT_GT(plan->explore_uncertainty, 0.0);
  EXPECT_EQ(active->Plan(9999, fixture->problem.lookahead).status().code(), StatusCode::kNotFound);
  EXPECT_EQ(active->Plan(current, {}).status().code(), StatusCode::kInvalidArgument);

  ASSERT_TRUE(active->RecordRegistrationAttempt(0.9, 0.9, true).ok());
  EXPECT_EQ(active->link_model().num_attempts(), 1);
  EXPECT_FALSE(active->RecordRegistrationAttempt(1.5, 0.9, true).ok());
  ASSERT_TRUE(host.StopAll().ok());
}

// The host's policy after the look-ahead reaches the planner: with a horizon, the plan scores the
// exploration along it (with the registrations it expects there) in place of a straight line, and
// a bad pose in it is refused by name.
TEST(ActiveSlamPluginTest, PassesThePolicyAfterTheLookaheadToTheHorizon) {
  auto fixture = testing::MakeSurveyFixture();
  auto config = PluginConfig::Parse(
      "iterations = 10\nbudget_ms = 0\nmax_revisit_distance = 12\nmax_edge_length = 1.5\n"
      "near_radius = 1.6\n"
      "footprint = 2.5\nthreshold = 0.0004\nseed = 3\nhorizon = 3\n");
  ASSERT_TRUE(config.ok()) << config.status().ToString();
  ActiveSlamPlugin plugin;
  ASSERT_TRUE(plugin.Initialize(*config).ok());
  ASSERT_TRUE(plugin.Start().ok());
  ASSERT_TRUE(plugin.OnSnapshot(fixture->problem.snapshot).ok());
  const NodeId current = fixture->problem.current_node;
  const std::vector<Pose3>& lookahead = fixture->problem.lookahead;
  auto straight = plugin.Plan(current, lookahead);
  ASSERT_TRUE(straight.ok()) << straight.status().ToString();
  const Pose3& last = lookahead.back();
  const std::vector<Pose3> policy = {
      Pose3(Eigen::Vector3d(0.0, last.translation.y(), last.translation.z()), last.rotation)};
  auto along = plugin.Plan(current, lookahead, policy);
  ASSERT_TRUE(along.ok()) << along.status().ToString();
  EXPECT_GT(straight->explore_horizon_uncertainty, 0.0);
  // The same ground, with the registrations over the salient keyframes it passes.
  EXPECT_LT(along->explore_horizon_uncertainty, straight->explore_horizon_uncertainty);

  auto repeated = plugin.Plan(current, lookahead, std::vector<Pose3>{last});
  ASSERT_FALSE(repeated.ok());
  EXPECT_EQ(repeated.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(repeated.status().message().find("after_lookahead[0]"), std::string::npos)
      << repeated.status().message();
  ASSERT_TRUE(plugin.Stop().ok());
}

// A link oracle set on the plugin reaches every later plan: with every registration certain to
// fail the plan expects none, with every one certain to succeed it expects more than the learned
// models do; cleared, the learned plan comes back.
TEST(ActiveSlamPluginTest, ALinkOracleReplacesTheLearnedProbabilitiesInItsPlans) {
  auto fixture = testing::MakeSurveyFixture();
  ActiveSlamPlugin plugin;
  ASSERT_TRUE(plugin.Initialize(SmallEventConfig()).ok());
  ASSERT_TRUE(plugin.Start().ok());
  ASSERT_TRUE(plugin.OnSnapshot(fixture->problem.snapshot).ok());
  const NodeId current = fixture->problem.current_node;
  const std::vector<Pose3>& lookahead = fixture->problem.lookahead;
  auto learned = plugin.Plan(current, lookahead);
  ASSERT_TRUE(learned.ok()) << learned.status().ToString();
  ASSERT_GT(learned->expected_registrations, 0.0) << "the checks below would prove little";

  plugin.SetLinkOracle([](const Eigen::Vector3d&, NodeId) { return 0.0; });
  auto never = plugin.Plan(current, lookahead);
  ASSERT_TRUE(never.ok()) << never.status().ToString();
  EXPECT_EQ(never->expected_registrations, 0.0);
  EXPECT_EQ(never->action, PlanAction::kExplore);

  plugin.SetLinkOracle([](const Eigen::Vector3d&, NodeId) { return 1.0; });
  auto always = plugin.Plan(current, lookahead);
  ASSERT_TRUE(always.ok()) << always.status().ToString();
  EXPECT_GT(always->expected_registrations, learned->expected_registrations);

  plugin.SetLinkOracle(nullptr);
  auto again = plugin.Plan(current, lookahead);
  ASSERT_TRUE(again.ok()) << again.status().ToString();
  EXPECT_EQ(again->expected_registrations, learned->expected_registrations);
  EXPECT_EQ(again->predicted_uncertainty, learned->predicted_uncertainty);
  ASSERT_TRUE(plugin.Stop().ok());
}

// An attempt with the new keyframe's position is scored as a prediction before it is learned:
// the P_L the planner would have used there (GP from the latest snapshot, link model and
// calibration before the outcome) goes into the reliability diagram, the raw P_L into the
// calibration. Without a position (or before a snapshot) only the link model learns.
TEST(ActiveSlamPluginTest, ScoresEachAttemptAsAPredictionBeforeLearningIt) {
  auto fixture = testing::MakeSurveyFixture();
  ActiveSlamPlugin plugin;
  ASSERT_TRUE(plugin.Initialize(SmallEventConfig()).ok());
  ActiveSlamPlugin::RegistrationAttempt attempt;
  attempt.target_saliency = 0.9;
  attempt.virtual_saliency = 0.9;
  attempt.position = fixture->keyframes[2].translation;
  attempt.success = true;
  ASSERT_TRUE(plugin.RecordRegistrationAttempt(attempt).ok());  // no snapshot yet
  EXPECT_EQ(plugin.link_reliability().predictions(), 0);
  EXPECT_EQ(plugin.link_model().num_attempts(), 1);

  ASSERT_TRUE(plugin.OnSnapshot(fixture->problem.snapshot).ok());
  const SaliencyPrediction at = *plugin.saliency()->Predict(attempt.position);
  const double relative_variance = plugin.saliency()->RelativeVariance(at);
  const double predicted = *plugin.link_model().LinkProbability(0.9, at.mean, at.variance);
  ASSERT_TRUE(plugin.RecordRegistrationAttempt(attempt).ok());
  ASSERT_EQ(plugin.link_reliability().predictions(), 1);
  EXPECT_NEAR(plugin.link_reliability().predicted_sum(), predicted, 1e-12);  // identity so far
  EXPECT_EQ(plugin.link_reliability().successes(), 1);
  EXPECT_EQ(plugin.link_calibration().predictions(), 1);
  EXPECT_EQ(plugin.link_model().num_attempts(), 2);

  // Failures at the same place: the link model learns them, and the calibration pulls what is
  // still predicted there further down.
  attempt.success = false;
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(plugin.RecordRegistrationAttempt(attempt).ok());
  const double raw_now = *plugin.link_model().LinkProbability(0.9, at.mean, at.variance);
  EXPECT_LT(raw_now, predicted);
  EXPECT_LT(plugin.link_calibration().Calibrate(raw_now, relative_variance), raw_now);
  EXPECT_EQ(plugin.link_reliability().predictions(), 31);
  EXPECT_EQ(plugin.link_reliability().successes(), 1);

  attempt.target_saliency = 1.5;  // refused by name, nothing recorded
  const Status refused = plugin.RecordRegistrationAttempt(attempt);
  EXPECT_NE(refused.message().find("target_saliency must be in [0, 1], got 1.5"), std::string::npos)
      << refused.message();
  EXPECT_EQ(plugin.link_reliability().predictions(), 31);
  EXPECT_EQ(plugin.link_model().num_attempts(), 32);
}

// Each snapshot scores the previous snapshot's GP at the keyframes new in it against their
// saliency (SaliencyCalibration); the predictions P_L is taken over are recalibrated by them,
// unless calibrate_saliency is off.
TEST(ActiveSlamPluginTest, ScoresTheGpAtEachNewKeyframeAndRecalibratesItsPredictions) {
  testing::SurveyFixtureOptions two_lines;
  two_lines.tracklines = 2;
  auto before = testing::MakeSurveyFixture(two_lines);
  auto after = testing::MakeSurveyFixture();  // the same survey with a third trackline
  const int new_keyframes = after->problem.snapshot->num_nodes() - before->problem.snapshot->num_nodes();
  ASSERT_GT(new_keyframes, 0);

  for (const bool calibrate : {true, false}) {
    SCOPED_TRACE(calibrate ? "calibrate_saliency on" : "calibrate_saliency off");
    PluginConfig config = SmallEventConfig();
    ASSERT_TRUE(config.Set("calibrate_saliency", calibrate ? "true" : "false").ok());
    ActiveSlamPlugin plugin;
    ASSERT_TRUE(plugin.Initialize(config).ok());
    double relative_variance = 0.0;
    EXPECT_EQ(plugin.PredictSaliency(Eigen::Vector3d::Zero(), &relative_variance).status().code(),
              StatusCode::kFailedPrecondition);
    ASSERT_TRUE(plugin.OnSnapshot(before->problem.snapshot).ok());
    EXPECT_EQ(plugin.saliency_calibration().observations(), 0);
    const std::shared_ptr<const SaliencyGp> gp_before = plugin.saliency();

    // What the calibration must have learned: the first GP at the third trackline's keyframes.
    SaliencyCalibration expected;
    const InformationSnapshot& snapshot = *after->problem.snapshot;
    for (int i = before->problem.snapshot->num_nodes(); i < snapshot.num_nodes(); ++i) {
      const SaliencyPrediction at = *gp_before->Predict(snapshot.position(i));
      ASSERT_TRUE(expected.Record(at, gp_before->RelativeVariance(at), snapshot.metadata(i).local_saliency).ok());
    }
    ASSERT_TRUE(plugin.OnSnapshot(after->problem.snapshot).ok());
    ASSERT_TRUE(plugin.OnSnapshot(after->problem.snapshot).ok());  // nothing new: nothing scored
    EXPECT_EQ(plugin.saliency_calibration().observations(), new_keyframes);
    for (int c = 0; c < expected.options().contexts; ++c) {
      EXPECT_EQ(plugin.saliency_calibration().means(c), expected.means(c)) << "context " << c;
      EXPECT_EQ(plugin.saliency_calibration().excess_variances(c), expected.excess_variances(c));
    }

    const Eigen::Vector3d position = after->keyframes[30].translation + Eigen::Vector3d(0.2, 6.0, 0.0);  // unknown ground, as the third trackline was to the first GP
    auto predicted = plugin.PredictSaliency(position, &relative_variance);
    ASSERT_TRUE(predicted.ok());
    const SaliencyPrediction raw = *plugin.saliency()->Predict(position);
    EXPECT_EQ(relative_variance, plugin.saliency()->RelativeVariance(raw));
    ASSERT_EQ(expected.ContextOf(relative_variance), expected.ContextOf(1.0));
    const SaliencyPrediction recalibrated = expected.Calibrate(raw, relative_variance);
    ASSERT_GT(std::abs(recalibrated.mean - raw.mean), 1e-3) << "the check below would prove nothing";
    const SaliencyPrediction want = calibrate ? recalibrated : raw;
    EXPECT_EQ(predicted->mean, want.mean);
    EXPECT_EQ(predicted->variance, want.variance);
  }
}

TEST(ActiveSlamPluginTest, BadConfigNamesTheKey) {
  ActiveSlamPlugin plugin;
  auto config = PluginConfig::Parse("alpha = 3\n");
  ASSERT_TRUE(config.ok());
  const Status alpha = plugin.Initialize(*config);
  EXPECT_NE(alpha.message().find("alpha"), std::string::npos) << alpha.message();
  auto sigma = PluginConfig::Parse("odometry_sigma = 1,2,3\n");
  ASSERT_TRUE(sigma.ok());
  const Status odometry = plugin.Initialize(*sigma);
  EXPECT_NE(odometry.message().find("odometry_sigma"), std::string::npos) << odometry.message();
  auto no_budget = PluginConfig::Parse("budget_ms = 0\niterations = 0\n");
  ASSERT_TRUE(no_budget.ok());
  EXPECT_FALSE(plugin.Initialize(*no_budget).ok());
  auto plane = PluginConfig::Parse("survey_plane = diagonal\n");
  ASSERT_TRUE(plane.ok());
  const Status bad_plane = plugin.Initialize(*plane);
  EXPECT_NE(bad_plane.message().find("survey_plane"), std::string::npos) << bad_plane.message();
  EXPECT_NE(bad_plane.message().find("diagonal"), std::string::npos) << bad_plane.message();
  auto age = PluginConfig::Parse("min_link_age = -3\n");
  ASSERT_TRUE(age.ok());
  const Status bad_age = plugin.Initialize(*age);
  EXPECT_NE(bad_age.message().find("min_link_age"), std::string::npos) << bad_age.message();
  auto speed = PluginConfig::Parse("vehicle_speed = -0.5\n");
  ASSERT_TRUE(speed.ok());
  const Status bad_speed = plugin.Initialize(*speed);
  EXPECT_NE(bad_speed.message().find("vehicle_speed"), std::string::npos) << bad_speed.message();
  EXPECT_NE(bad_speed.message().find("-0.5"), std::string::npos) << bad_speed.message();
  auto order = PluginConfig::Parse("link_order = nearest\n");
  ASSERT_TRUE(order.ok());
  const Status bad_order = plugin.Initialize(*order);
  EXPECT_NE(bad_order.message().find("'link_order'"), std::string::npos) << bad_order.message();
  EXPECT_NE(bad_order.message().find("nearest"), std::string::npos) << bad_order.message();
  auto lanes = PluginConfig::Parse("survey_plane = vertical_lanes\nmin_link_age = 12\nlink_order = saliency\n");
  ASSERT_TRUE(lanes.ok());
  EXPECT_TRUE(plugin.Initialize(*lanes).ok());
  auto warm = PluginConfig::Parse("warm_start = yes\n");
  ASSERT_TRUE(warm.ok());
  EXPECT_TRUE(plugin.Initialize(*warm).ok());
  auto sometimes = PluginConfig::Parse("warm_start = sometimes\n");
  ASSERT_TRUE(sometimes.ok());
  const Status bad_warm = plugin.Initialize(*sometimes);
  EXPECT_NE(bad_warm.message().find("warm_start"), std::string::npos) << bad_warm.message();
  auto refit = PluginConfig::Parse("fit_gp_every = 0\n");
  ASSERT_TRUE(refit.ok());
  const Status bad_refit = plugin.Initialize(*refit);
  EXPECT_NE(bad_refit.message().find("fit_gp_every"), std::string::npos) << bad_refit.message();
}

TEST(ActiveSlamPluginTest, LoadsAsASharedLibraryModule) {
  PluginLoader loader;
  PluginRegistry registry;
  const Status loaded = loader.Load(OASIS_ACTIVE_SLAM_MODULE_PATH, &registry);
  ASSERT_TRUE(loaded.ok()) << loaded.ToString();
  EXPECT_TRUE(registry.Contains("active_slam"));
  auto plugin = registry.Create("active_slam");
  ASSERT_TRUE(plugin.ok());
  EXPECT_TRUE((*plugin)->Initialize(SmallEventConfig()).ok());
}

}  // namespace
}  // namespace oasis
