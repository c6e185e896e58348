#include "oasis/plugins/active_slam_settings.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

#include "testing/survey_fixture.h"

namespace oasis {
namespace {

// Every keyed field set away from its default (and valid).
ActiveSlamSettings EveryKeyChanged() {
  ActiveSlamSettings s;
  RrgPlannerOptions& p = s.planner;
  p.alpha = 0.7;
  p.uncertainty_threshold = 3e-5;
  p.max_revisit_distance = 25.0;
  p.max_candidates_per_vertex = 7;
  p.max_edge_length = 1.25;
  p.near_radius = 2.5;
  p.pose_spacing = 0.4;
  p.max_links_per_pose = 3;
  p.min_link_probability = 0.05;
  p.link_order = LinkOrder::kSaliency;
  p.utility = UtilityCriterion::kTrace;
  p.evaluator = RrgPlannerOptions::Evaluator::kReference;
  p.expected_uncertainty_samples = 16;
  p.ages_along_path = false;
  p.prune_dominated = false;
  p.prune_by_cost_bound = false;
  p.horizon_length = 12.5;
  p.seed = 4000000000u;  // beyond int
  s.budget_ms = 250.0;
  s.iterations = 30;
  s.gp.keyframe_spacing = 0.4;
  s.gp.trackline_spacing = 0.9;
  s.gp.survey_heading = 0.1 + 0.2;  // a value with no short decimal form
  s.gp.survey_plane = SurveyPlane::kVerticalLanes;
  s.gp.length_scale = 6.0;
  s.gp.cross_track_length_ratio = 0.5;
  s.gp.signal_variance = 0.4;
  s.gp.noise_variance = 0.02;
  s.gp.kernel_form = KernelForm::kIsotropic;
  s.gp.prior_mean = PriorMean::kTrainingMean;
  s.gp.constant_prior_mean = 0.25;
  s.gp.survey_origin = Eigen::Vector3d(512000.5, 4.2e6, -3.0);
  s.gp.batch_sharing_min_nonzeros = std::int64_t{1} << 40;
  s.fit_gp = false;
  s.fit_gp_every = 5;
  s.calibrate_saliency = false;
  s.warm_start = true;
  s.footprint = 1.6;
  s.min_link_age = 12.0;
  s.vehicle_speed = 0.25;
  s.sensors.odometry_sigma = {0.005, 0.005, 0.005, 0.001, 0.001, 0.002};
  s.sensors.registration_sigma = {0.01, 0.01, 0.005};
  s.sensors.depth_sigma = 0.0;
  s.sensors.attitude_sigma = 0.0;
  s.camera = CameraMount::kForward;
  s.region = std::array<double, 4>{-2.0, -1.5, 14.0, 7.0};
  s.region_margin = 1.0;
  return s;
}

StatusOr<ActiveSlamSettings> FromText(const std::string& text) {
  OASIS_ASSIGN_OR_RETURN(const PluginConfig config, PluginConfig::Parse(text));
  return ActiveSlamSettings::FromConfig(config);
}

TEST(ActiveSlamSettingsTest, TheDefaultsAreValidAndRoundTrip) {
  const ActiveSlamSettings defaults;
  ASSERT_TRUE(defaults.Validate().ok()) << defaults.Validate().ToString();
  const StatusOr<ActiveSlamSettings> read = ActiveSlamSettings::FromConfig(defaults.ToConfig());
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(*read, defaults);
  EXPECT_FALSE(defaults.ToConfig().Has("region"));  // absent: the keyframes' box
}

TEST(ActiveSlamSettingsTest, EveryKeyIsWrittenAndReadBackExactly) {
  const ActiveSlamSettings changed = EveryKeyChanged();
  ASSERT_TRUE(changed.Validate().ok()) << changed.Validate().ToString();
  const PluginConfig config = changed.ToConfig();
  // Through the text form, as a config file would carry it.
  const StatusOr<PluginConfig> reparsed = PluginConfig::Parse(config.ToString());
  ASSERT_TRUE(reparsed.ok()) << reparsed.status().ToString();
  const StatusOr<ActiveSlamSettings> read = ActiveSlamSettings::FromConfig(*reparsed);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(*read, changed);
  EXPECT_TRUE(reparsed->UnusedKeys().empty());
  EXPECT_EQ(read->gp.survey_heading, 0.1 + 0.2);
  EXPECT_EQ(read->sensors.registration_sigma[2], 0.005);
  ASSERT_TRUE(read->region.has_value());
  EXPECT_EQ((*read->region)[3], 7.0);

  // Each key holds a field of its own: every key's text differs from the default's.
  const PluginConfig defaults = ActiveSlamSettings().ToConfig();
  for (const auto& [key, text] : config.values()) {
    const bool same = defaults.Has(key) && *defaults.GetString(key) == text;
    EXPECT_FALSE(same) << "key '" << key << "' did not change: EveryKeyChanged misses its field";
  }
}

// The keys as a user writes them, each checked against the field it must set: a key read into
// the wrong field fails here, whatever the key table says.
TEST(ActiveSlamSettingsTest, HandWrittenKeysSetTheirOwnFields) {
  const StatusOr<ActiveSlamSettings> read = FromText(
      "alpha = 0.7\nuncertainty_threshold = 3e-5\nmax_revisit_distance = 25\n"
      "max_candidates_per_vertex = 7\nmax_edge_length = 1.25\nnear_radius = 2.5\n"
      "pose_spacing = 0.4\nmax_links_per_pose = 3\nmin_link_probability = 0.05\n"
      "link_order = saliency\nutility = trace\nevaluator = reference\n"
      "expected_uncertainty_samples = 16\nages_along_path = false\nprune_dominated = false\n"
      "prune_by_cost_bound = false\nhorizon_length = 12.5\nseed = 4000000000\n"
      "budget_ms = 250\niterations = 30\nkeyframe_spacing = 0.4\ntrackline_spacing = 0.9\n"
      "survey_heading = 0.30000000000000004\nsurvey_plane = vertical_lanes\nlength_scale = 6\n"
      "cross_track_length_ratio = 0.5\nsignal_variance = 0.4\nnoise_variance = 0.02\n"
      "kernel_form = isotropic\nprior_mean = training_mean\nconstant_prior_mean = 0.25\n"
      "survey_origin = 512000.5, 4.2e6, -3\nbatch_sharing_min_nonzeros = 1099511627776\n"
      "fit_gp = false\nfit_gp_every = 5\ncalibrate_saliency = false\nwarm_start = true\n"
      "footprint = 1.6\nmin_link_age = 12\nvehicle_speed = 0.25\n"
      "odometry_sigma = 0.005,0.005,0.005,0.001,0.001,0.002\n"
      "registration_sigma = 0.01,0.01,0.005\ndepth_sigma = 0\nattitude_sigma = 0\n"
      "camera = forward\nregion = -2,-1.5,14,7\nregion_margin = 1\n");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const ActiveSlamSettings expected = EveryKeyChanged();
  const RrgPlannerOptions& p = read->planner;
  const RrgPlannerOptions& e = expected.planner;
  EXPECT_EQ(p.alpha, e.alpha);
  EXPECT_EQ(p.uncertainty_threshold, e.uncertainty_threshold);
  EXPECT_EQ(p.max_revisit_distance, e.max_revisit_distance);
  EXPECT_EQ(p.max_candidates_per_vertex, e.max_candidates_per_vertex);
  EXPECT_EQ(p.max_edge_length, e.max_edge_length);
  EXPECT_EQ(p.near_radius, e.near_radius);
  EXPECT_EQ(p.pose_spacing, e.pose_spacing);
  EXPECT_EQ(p.max_links_per_pose, e.max_links_per_pose);
  EXPECT_EQ(p.min_link_probability, e.min_link_probability);
  EXPECT_EQ(p.link_order, e.link_order);
  EXPECT_EQ(p.utility, e.utility);
  EXPECT_EQ(p.evaluator, e.evaluator);
  EXPECT_EQ(p.expected_uncertainty_samples, e.expected_uncertainty_samples);
  EXPECT_EQ(p.ages_along_path, e.ages_along_path);
  EXPECT_EQ(p.prune_dominated, e.prune_dominated);
  EXPECT_EQ(p.prune_by_cost_bound, e.prune_by_cost_bound);
  EXPECT_EQ(p.horizon_length, e.horizon_length);
  EXPECT_EQ(p.seed, e.seed);
  EXPECT_EQ(read->budget_ms, expected.budget_ms);
  EXPECT_EQ(read->iterations, expected.iterations);
  const SaliencyGpOptions& g = read->gp;
  const SaliencyGpOptions& f = expected.gp;
  EXPECT_EQ(g.keyframe_spacing, f.keyframe_spacing);
  EXPECT_EQ(g.trackline_spacing, f.trackline_spacing);
  EXPECT_EQ(g.survey_heading, f.survey_heading);
  EXPECT_EQ(g.survey_plane, f.survey_plane);
  EXPECT_EQ(g.length_scale, f.length_scale);
  EXPECT_EQ(g.cross_track_length_ratio, f.cross_track_length_ratio);
  EXPECT_EQ(g.signal_variance, f.signal_variance);
  EXPECT_EQ(g.noise_variance, f.noise_variance);
  EXPECT_EQ(g.kernel_form, f.kernel_form);
  EXPECT_EQ(g.prior_mean, f.prior_mean);
  EXPECT_EQ(g.constant_prior_mean, f.constant_prior_mean);
  EXPECT_EQ(g.survey_origin, f.survey_origin);
  EXPECT_EQ(g.batch_sharing_min_nonzeros, f.batch_sharing_min_nonzeros);
  EXPECT_EQ(read->fit_gp, expected.fit_gp);
  EXPECT_EQ(read->fit_gp_every, expected.fit_gp_every);
  EXPECT_EQ(read->calibrate_saliency, expected.calibrate_saliency);
  EXPECT_EQ(read->warm_start, expected.warm_start);
  EXPECT_EQ(read->footprint, expected.footprint);
  EXPECT_EQ(read->min_link_age, expected.min_link_age);
  EXPECT_EQ(read->vehicle_speed, expected.vehicle_speed);
  EXPECT_EQ(read->sensors.odometry_sigma, expected.sensors.odometry_sigma);
  EXPECT_EQ(read->sensors.registration_sigma, expected.sensors.registration_sigma);
  EXPECT_EQ(read->sensors.depth_sigma, expected.sensors.depth_sigma);
  EXPECT_EQ(read->sensors.attitude_sigma, expected.sensors.attitude_sigma);
  EXPECT_EQ(read->camera, expected.camera);
  EXPECT_EQ(read->region, expected.region);
  EXPECT_EQ(read->region_margin, expected.region_margin);
  // And the text names every key there is.
  EXPECT_EQ(read->ToConfig().values().size(), ActiveSlamSettings::Keys().size());
}

TEST(ActiveSlamSettingsTest, KeysListEveryKeyOnceWithItsDefault) {
  const std::vector<ActiveSlamSettings::Key> keys = ActiveSlamSettings::Keys();
  const PluginConfig defaults = ActiveSlamSettings().ToConfig();
  const PluginConfig changed = EveryKeyChanged().ToConfig();
  std::set<std::string> names;
  for (const ActiveSlamSettings::Key& key : keys) {
    EXPECT_TRUE(names.insert(key.name).second) << key.name << " listed twice";
    EXPECT_FALSE(key.doc.empty()) << key.name;
    EXPECT_TRUE(changed.Has(key.name)) << key.name;
    if (defaults.Has(key.name)) {
      EXPECT_EQ(key.default_value, *defaults.GetString(key.name)) << key.name;
    } else {
      EXPECT_EQ(key.default_value, "") << key.name;
    }
  }
  EXPECT_EQ(names.size(), changed.values().size());
  EXPECT_EQ(names.count("max_candidates_per_vertex"), 1u);
  EXPECT_EQ(names.count("beta"), 0u);
}

TEST(ActiveSlamSettingsTest, ReadsOverTheBaseOnlyTheKeysGiven) {
  ActiveSlamSettings base;
  base.iterations = 200;
  base.planner.alpha = 0.5;
  const StatusOr<PluginConfig> config = PluginConfig::Parse("alpha = 0.75\n");
  ASSERT_TRUE(config.ok());
  const StatusOr<ActiveSlamSettings> read = ActiveSlamSettings::FromConfig(*config, base);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read->planner.alpha, 0.75);
  EXPECT_EQ(read->iterations, 200);
}

TEST(ActiveSlamSettingsTest, TheKeysOfEarlierReleasesStillReadTheSameSetting) {
  const StatusOr<ActiveSlamSettings> old_keys = FromText(
      "threshold = 2e-5\nd_upper = 12\nbeta = 9\nmax_edge = 1.5\nspacing = 0.25\nlinks = 4\n"
      "horizon = 8\nspeed = 0.3\n");
  const StatusOr<ActiveSlamSettings> new_keys = FromText(
      "uncertainty_threshold = 2e-5\nmax_revisit_distance = 12\nmax_candidates_per_vertex = 9\n"
      "max_edge_length = 1.5\npose_spacing = 0.25\nmax_links_per_pose = 4\n"
      "horizon_length = 8\nvehicle_speed = 0.3\n");
  ASSERT_TRUE(old_keys.ok()) << old_keys.status().ToString();
  ASSERT_TRUE(new_keys.ok()) << new_keys.status().ToString();
  EXPECT_EQ(*old_keys, *new_keys);
  EXPECT_EQ(old_keys->planner.max_candidates_per_vertex, 9);

  const StatusOr<PluginConfig> old_config = PluginConfig::Parse("beta = 9\n");
  ASSERT_TRUE(old_config.ok());
  EXPECT_EQ(ActiveSlamSettings::GivenKey(*old_config, "max_candidates_per_vertex"), "beta");
  EXPECT_EQ(ActiveSlamSettings::GivenKey(*old_config, "alpha"), std::nullopt);
  const StatusOr<ActiveSlamSettings> both = FromText("beta = 9\nmax_candidates_per_vertex = 9\n");
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.status().message().find("'beta'"), std::string::npos);
  EXPECT_NE(both.status().message().find("'max_candidates_per_vertex'"), std::string::npos);
}

TEST(ActiveSlamSettingsTest, BadValuesNameTheKeyAndText) {
  const struct {
    const char* text;
    const char* expected;  // in the message
  } cases[] = {
      {"alpha = 0.5x\n", "config key 'alpha': '0.5x'"},
      {"alpha = 1.5\n", "alpha"},
      {"max_candidates_per_vertex = 2.5\n", "'max_candidates_per_vertex': '2.5'"},
      {"seed = -1\n", "config key 'seed': '-1' is not an integer in [0, 4294967295]"},
      {"seed = 4294967296\n", "'4294967296'"},
      {"budget_ms = 1e13\n", "budget_ms must be in [0, 1e9] (milliseconds), got 1e+13"},
      {"region = 0,0,10,10,\n", "'region': expected 4 comma-separated numbers"},
      {"survey_origin = 1,2\n", "'survey_origin'"},
      {"fit_gp = maybe\n", "'fit_gp': 'maybe'"},
      {"link_order = nearest\n", "config key 'link_order': link order must be gain or saliency"},
      {"survey_plane = diagonal\n", "'diagonal'"},
      {"camera = sideways\n", "'camera'"},
      {"odometry_sigma = 1,2,3\n", "'odometry_sigma': expected 6 comma-separated numbers"},
      {"registration_sigma = 0.1,x,0.1\n", "'registration_sigma': 'x'"},
      {"odometry_sigma = 0.1,0.1,0,0.1,0.1,0.1\n", "odometry_sigma[2]"},
      {"region = 0,0,-3,4\n", "region[2]"},
      {"budget_ms = 0\niterations = 0\n", "budget"},
      {"fit_gp_every = 0\n", "ActiveSlamSettings.fit_gp_every must be >= 1, got 0"},
      {"vehicle_speed = -0.5\n", "vehicle_speed must be finite and >= 0 (m/s), got -0.5"},
      {"region_margin = -1\n", "region_margin"},
  };
  for (const auto& c : cases) {
    const StatusOr<ActiveSlamSettings> read = FromText(c.text);
    ASSERT_FALSE(read.ok()) << c.text;
    EXPECT_EQ(read.status().code(), StatusCode::kInvalidArgument) << c.text;
    EXPECT_NE(read.status().message().find(c.expected), std::string::npos)
        << c.text << " gave: " << read.status().message();
  }
  // Spaces around list items are read as around any value.
  const StatusOr<ActiveSlamSettings> spaced = FromText("registration_sigma = 0.1, 0.2 ,0.3\n");
  ASSERT_TRUE(spaced.ok()) << spaced.status().ToString();
  EXPECT_EQ(spaced->sensors.registration_sigma[1], 0.2);
}

TEST(ActiveSlamSettingsTest, EveryEnumNameRoundTrips) {
  for (const LinkOrder v : {LinkOrder::kGainTimesSaliency, LinkOrder::kSaliency}) {
    EXPECT_EQ(*ParseLinkOrder(ToString(v)), v);
  }
  for (const UtilityCriterion v : {UtilityCriterion::kDeterminant, UtilityCriterion::kTrace}) {
    EXPECT_EQ(*ParseUtilityCriterion(ToString(v)), v);
  }
  for (const auto v : {RrgPlannerOptions::Evaluator::kReduced, RrgPlannerOptions::Evaluator::kReference}) {
    EXPECT_EQ(*ParseEvaluator(ToString(v)), v);
  }
  for (const SurveyPlane v :
       {SurveyPlane::kHorizontal, SurveyPlane::kVertical, SurveyPlane::kVerticalLanes}) {
    EXPECT_EQ(*ParseSurveyPlane(ToString(v)), v);
  }
  for (const KernelForm v : {KernelForm::kIsotropic, KernelForm::kProduct}) {
    EXPECT_EQ(*ParseKernelForm(ToString(v)), v);
  }
  for (const PriorMean v : {PriorMean::kConstant, PriorMean::kTrainingMean}) {
    EXPECT_EQ(*ParsePriorMean(ToString(v)), v);
  }
  for (const CameraMount v : {CameraMount::kDown, CameraMount::kForward}) {
    EXPECT_EQ(*ParseCameraMount(ToString(v)), v);
  }
}

TEST(ActiveSlamSettingsTest, TheProblemCarriesTheSettingsModels) {
  auto fixture = testing::MakeSurveyFixture();
  ActiveSlamSettings settings = EveryKeyChanged();
  settings.sensors.depth_sigma = 0.01;
  PlanningInputs inputs;
  inputs.snapshot = fixture->problem.snapshot;
  inputs.current_node = fixture->problem.current_node;
  inputs.lookahead = fixture->problem.lookahead;
  inputs.saliency = fixture->problem.saliency;
  inputs.link_model = fixture->problem.link_model;
  const StatusOr<PlanningProblem> problem = MakePlanningProblem(settings, inputs);
  ASSERT_TRUE(problem.ok()) << problem.status().ToString();
  EXPECT_EQ(problem->current_node, fixture->problem.current_node);
  EXPECT_EQ(problem->footprint_radius, 1.6);
  EXPECT_EQ(problem->min_link_age, 12.0);
  EXPECT_EQ(problem->vehicle_speed, 0.25);
  EXPECT_EQ(problem->odometry_step_length, 0.4);
  EXPECT_EQ(problem->odometry_information, settings.sensors.OdometryInformation());
  EXPECT_EQ(problem->registration_information, settings.sensors.RegistrationInformation());
  EXPECT_EQ(problem->depth_information, 1.0 / (0.01 * 0.01));
  EXPECT_EQ(problem->attitude_information.norm(), 0.0);
  EXPECT_TRUE(problem->T_v_c.rotation.isApprox(CameraExtrinsic(CameraMount::kForward).rotation));
  // vertical_lanes: the region's u axis is down the hull, its v axis along it at the heading.
  EXPECT_TRUE(problem->region.axis_u.isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_EQ(problem->region.length_u, 14.0);
  EXPECT_EQ(problem->region.length_v, 7.0);

  // Without a region: the keyframes' box grown by the margin, through the current pose.
  settings = ActiveSlamSettings();
  settings.region_margin = 1.0;
  const StatusOr<PlanningProblem> boxed = MakePlanningProblem(settings, inputs);
  ASSERT_TRUE(boxed.ok());
  const InformationSnapshot& snapshot = *fixture->problem.snapshot;
  double x_min = 1e300, x_max = -1e300;
  for (int i = 0; i < snapshot.num_nodes(); ++i) {
    x_min = std::min(x_min, snapshot.position(i).x());
    x_max = std::max(x_max, snapshot.position(i).x());
  }
  EXPECT_NEAR(boxed->region.origin.x(), x_min - 1.0, 1e-12);
  EXPECT_NEAR(boxed->region.length_u, x_max - x_min + 2.0, 1e-12);
  const int current = *snapshot.IndexOf(inputs.current_node);
  EXPECT_NEAR(boxed->region.origin.z(), snapshot.position(current).z(), 1e-12);

  inputs.current_node = 9999;
  EXPECT_EQ(MakePlanningProblem(settings, inputs).status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace oasis
