#include "oasis/plugins/active_slam_plugin.h"

#include <gtest/gtest.h>

#include "oasis/plugins/plugin_host.h"
#include "oasis/plugins/plugin_loader.h"
#include "oasis/plugins/plugin_registry.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

PluginConfig SmallEventConfig() {
  auto config = PluginConfig::Parse(
      "iterations = 10\nbudget_ms = 0\nd_upper = 12\nmax_edge = 1.5\nnear_radius = 1.6\n"
      "footprint = 2.5\nthreshold = 0.0004\nseed = 3\n");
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
  auto lanes = PluginConfig::Parse("survey_plane = vertical_lanes\nmin_link_age = 12\n");
  ASSERT_TRUE(lanes.ok());
  EXPECT_TRUE(plugin.Initialize(*lanes).ok());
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
