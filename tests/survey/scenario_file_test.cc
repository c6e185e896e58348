#include "oasis/survey/scenario_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "oasis/survey/scenario.h"
#include "testing/program.h"

namespace oasis::survey {
namespace {

StatusOr<Scenario> Parse(const std::string& text, const std::string& source = "test.scenario") {
  std::istringstream in(text);
  return ParseScenario(in, source);
}

// Every field of Scenario, compared exactly.
void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.length_u, b.length_u);
  EXPECT_EQ(a.length_v, b.length_v);
  EXPECT_EQ(a.trackline_spacing, b.trackline_spacing);
  EXPECT_EQ(a.keyframe_spacing, b.keyframe_spacing);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.standoff, b.standoff);
  EXPECT_EQ(a.altitude, b.altitude);
  EXPECT_EQ(a.hull_tracklines, b.hull_tracklines);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.background_saliency, b.background_saliency);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (size_t i = 0; i < a.patches.size(); ++i) {
    SCOPED_TRACE("patch " + std::to_string(i));
    EXPECT_EQ(a.patches[i].u_min, b.patches[i].u_min);
    EXPECT_EQ(a.patches[i].v_min, b.patches[i].v_min);
    EXPECT_EQ(a.patches[i].u_max, b.patches[i].u_max);
    EXPECT_EQ(a.patches[i].v_max, b.patches[i].v_max);
    EXPECT_EQ(a.patches[i].saliency, b.patches[i].saliency);
  }
  EXPECT_EQ(a.saliency_noise, b.saliency_noise);
  EXPECT_EQ(a.footprint, b.footprint);
  EXPECT_EQ(a.registration_max, b.registration_max);
  EXPECT_EQ(a.registration_midpoint, b.registration_midpoint);
  EXPECT_EQ(a.registration_steepness, b.registration_steepness);
  EXPECT_EQ(a.links_per_keyframe, b.links_per_keyframe);
  EXPECT_EQ(a.sensors.odometry_sigma, b.sensors.odometry_sigma);
  EXPECT_EQ(a.sensors.depth_sigma, b.sensors.depth_sigma);
  EXPECT_EQ(a.sensors.attitude_sigma, b.sensors.attitude_sigma);
  EXPECT_EQ(a.sensors.registration_sigma, b.sensors.registration_sigma);
  EXPECT_EQ(a.uncertainty_threshold, b.uncertainty_threshold);
  EXPECT_EQ(a.plan_every, b.plan_every);
  EXPECT_EQ(a.lookahead, b.lookahead);
  EXPECT_EQ(a.det_every, b.det_every);
  EXPECT_EQ(a.pdn_trigger, b.pdn_trigger);
  EXPECT_EQ(a.active_slam, b.active_slam) << a.active_slam.ToConfig().ToString() << "\nagainst\n"
                                          << b.active_slam.ToConfig().ToString();
  EXPECT_EQ(a.false_registration_rate, b.false_registration_rate);
  EXPECT_EQ(a.screen_registrations, b.screen_registrations);
  EXPECT_EQ(a.link_oracle, b.link_oracle);
  EXPECT_EQ(a.horizon, b.horizon);
}

// Every field different from its default.
const char kFullFile[] =
    "# every key\n"
    "name = full\n"
    "kind = hull\n"
    "length_u = 21.5\n"
    "length_v = 7\n"
    "trackline_spacing = 1.25\n"
    "keyframe_spacing = 0.4\n"
    "depth = 2.5\n"
    "standoff = 1.75\n"
    "altitude = 2.25\n"
    "hull_tracklines = vertical\n"
    "speed = 0.3\n"
    "background_saliency = 0.05\n"
    "patch = 1, -0.5, 4, 2, 0.85\n"
    "patch = 9, 3, 12, 4.5, 0.7\n"
    "saliency_noise = 0.02\n"
    "footprint = 2.25\n"
    "registration_max = 0.95\n"
    "registration_midpoint = 0.45\n"
    "registration_steepness = 10\n"
    "links_per_keyframe = 3\n"
    "odometry_sigma = 0.03, 0.04, 0.006, 0.002, 0.003, 0.005\n"
    "depth_sigma = 0.02\n"
    "attitude_sigma = 0.003\n"
    "registration_sigma = 0.02, 0.03, 0.004\n"
    "uncertainty_threshold = 0.02\n"
    "plan_every = 6\n"
    "lookahead = 5\n"
    "det_every = 3\n"
    "pdn_trigger = 0.8\n"
    "alpha = 0.8\n"
    "max_revisit_distance = 50\n"
    "max_candidates_per_vertex = 25\n"
    "max_edge_length = 2.5\n"
    "near_radius = 3.5\n"
    "min_link_probability = 0.2\n"
    "iterations = 300\n"
    "budget_ms = 0\n"
    "fit_gp_every = 7\n"
    "expected_uncertainty_samples = 16\n"
    "kernel_form = isotropic\n"
    "false_registration_rate = 0.05\n"
    "screen_registrations = 0\n"
    "warm_start = 1\n"
    "link_oracle = 1\n"
    "horizon_length = 12.5\n";

Scenario FullScenario() {
  Scenario s;
  s.name = "full";
  s.kind = SurveyKind::kHull;
  s.length_u = 21.5;
  s.length_v = 7;
  s.trackline_spacing = 1.25;
  s.keyframe_spacing = 0.4;
  s.depth = 2.5;
  s.standoff = 1.75;
  s.altitude = 2.25;
  s.hull_tracklines = HullTracklines::kVertical;
  s.speed = 0.3;
  s.background_saliency = 0.05;
  s.patches = {{1, -0.5, 4, 2, 0.85}, {9, 3, 12, 4.5, 0.7}};
  s.saliency_noise = 0.02;
  s.footprint = 2.25;
  s.registration_max = 0.95;
  s.registration_midpoint = 0.45;
  s.registration_steepness = 10;
  s.links_per_keyframe = 3;
  s.sensors.odometry_sigma = {0.03, 0.04, 0.006, 0.002, 0.003, 0.005};
  s.sensors.depth_sigma = 0.02;
  s.sensors.attitude_sigma = 0.003;
  s.sensors.registration_sigma = {0.02, 0.03, 0.004};
  s.uncertainty_threshold = 0.02;
  s.plan_every = 6;
  s.lookahead = 5;
  s.det_every = 3;
  s.pdn_trigger = 0.8;
  RrgPlannerOptions& planner = s.active_slam.planner;
  planner.alpha = 0.8;
  planner.max_revisit_distance = 50;
  planner.max_candidates_per_vertex = 25;
  planner.max_edge_length = 2.5;
  planner.near_radius = 3.5;
  planner.min_link_probability = 0.2;
  planner.expected_uncertainty_samples = 16;
  s.active_slam.iterations = 300;
  s.active_slam.budget_ms = 0;
  s.active_slam.fit_gp_every = 7;
  s.active_slam.gp.kernel_form = KernelForm::kIsotropic;
  s.active_slam.warm_start = true;
  s.false_registration_rate = 0.05;
  s.screen_registrations = 0;
  s.link_oracle = 1;
  s.horizon = 12.5;
  return s;
}

TEST(ScenarioFile, FullFileSetsEveryField) {
  const StatusOr<Scenario> parsed = Parse(kFullFile);
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  ExpectSameScenario(*parsed, FullScenario());
}

// The keys of earlier releases read the same fields (with a warning naming the key to use).
TEST(ScenarioFile, TheKeysOfEarlierReleasesStillRead) {
  const StatusOr<Scenario> parsed = Parse(
      "threshold = 0.02\nd_upper = 50\nbeta = 25\nmax_edge = 2.5\nnear_radius = 3.5\n"
      "gp_refit_every = 7\nhorizon = 12.5\nspeed = 0.3\n");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_EQ(parsed->uncertainty_threshold, 0.02);
  EXPECT_EQ(parsed->active_slam.planner.max_revisit_distance, 50);
  EXPECT_EQ(parsed->active_slam.planner.max_candidates_per_vertex, 25);
  EXPECT_EQ(parsed->active_slam.planner.max_edge_length, 2.5);
  EXPECT_EQ(parsed->active_slam.fit_gp_every, 7);
  EXPECT_EQ(parsed->horizon, 12.5);
  EXPECT_EQ(parsed->speed, 0.3);  // the world's key, not the planner's vehicle_speed
  const StatusOr<Scenario> twice = Parse("beta = 25\nmax_candidates_per_vertex = 20\n");
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.status().message().find("repeats the key"), std::string::npos)
      << twice.status().message();
}

// A planner setting the simulator takes from the scenario is refused, naming the key.
TEST(ScenarioFile, RefusesThePlannerSettingsTheScenarioDerives) {
  for (const std::string& key : ScenarioDerivedPlannerKeys()) {
    if (key == "horizon_length" || key == "uncertainty_threshold" || key == "keyframe_spacing" ||
        key == "trackline_spacing" || key == "footprint" || key == "odometry_sigma" ||
        key == "registration_sigma" || key == "depth_sigma" || key == "attitude_sigma") {
      continue;  // the scenario's own keys of the same name
    }
    const StatusOr<Scenario> parsed = Parse(key + " = 1\n");
    ASSERT_FALSE(parsed.ok()) << key;
    EXPECT_NE(parsed.status().message().find("'" + key + "' is a planner setting the simulator takes"),
              std::string::npos)
        << parsed.status().message();
  }
}

// A key of an earlier release for a setting the scenario gives is refused under its written name.
TEST(ScenarioFile, AnEarlierKeyOfADerivedSettingIsNamedAsWritten) {
  const StatusOr<Scenario> parsed = Parse("links = 3\n", "old.scenario");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("old.scenario: line 1: key 'links' (the planner's "
                                           "'max_links_per_pose') is a planner setting"),
            std::string::npos)
      << parsed.status().message();
}

// A planner setting out of range names the line that gave it.
TEST(ScenarioFile, APlannerSettingOutOfRangeNamesItsLine) {
  const StatusOr<Scenario> parsed = Parse("name = x\nalpha = 1.5\n", "bad.scenario");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("bad.scenario: line 2: key 'alpha': "
                                           "RrgPlannerOptions.alpha must be in [0, 1], got 1.5"),
            std::string::npos)
      << parsed.status().message();
}

// A planner setting the simulator derives, set in code, is refused rather than replaced.
TEST(ScenarioFile, ValidateRefusesADerivedPlannerSettingSetInCode) {
  Scenario s;
  s.active_slam.footprint = 3.0;
  const Status status = s.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("planner key 'footprint' is taken from the scenario"),
            std::string::npos)
      << status.message();
  EXPECT_TRUE(Scenario().Validate().ok());
}

TEST(ScenarioFile, EmptyFileIsTheDefaultScenario) {
  const StatusOr<Scenario> parsed = Parse("# nothing\n\n");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  ExpectSameScenario(*parsed, Scenario());
}

TEST(ScenarioFile, CommentsWhitespaceAndCrlf) {
  const StatusOr<Scenario> parsed = Parse(
      "\xEF\xBB\xBF# header\r\n"
      "\r\n"
      "   # indented comment\r\n"
      "\tname\t=  spaced name  \r\n"
      "length_u=12# no spaces\r\n"
      "  odometry_sigma =0.1 ,0.2,  0.3,0.4 , 0.5,0.6   # trailing\r\n"
      "beta = +30\r\n"
      "patch = 0,0,1,1,1");  // no final line end
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_EQ(parsed->name, "spaced name");
  EXPECT_EQ(parsed->length_u, 12.0);
  EXPECT_EQ(parsed->sensors.odometry_sigma, (std::array<double, 6>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
  EXPECT_EQ(parsed->active_slam.planner.max_candidates_per_vertex, 30);
  ASSERT_EQ(parsed->patches.size(), 1u);
  EXPECT_EQ(parsed->patches[0].saliency, 1.0);
}

TEST(ScenarioFile, BaseAndOverrides) {
  const StatusOr<Scenario> parsed = Parse(
      "# starts from a built-in\n"
      "base = hull-patches\n"
      "name = my-hull\n"
      "max_revisit_distance = 80\n"
      "iterations = 50\n");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  Scenario expected = BuiltinScenario("hull-patches").value();
  expected.name = "my-hull";
  expected.active_slam.planner.max_revisit_distance = 80;
  expected.active_slam.iterations = 50;
  ExpectSameScenario(*parsed, expected);
}

TEST(ScenarioFile, BaseKeepsTheBuiltinName) {
  const StatusOr<Scenario> parsed = Parse("base = hull-large\nalpha = 0.5\n");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_EQ(parsed->name, "hull-large");
  EXPECT_EQ(parsed->kind, SurveyKind::kHull);
  EXPECT_EQ(parsed->active_slam.planner.alpha, 0.5);
  EXPECT_EQ(parsed->patches.size(), BuiltinScenario("hull-large")->patches.size());
}

TEST(ScenarioFile, FirstPatchReplacesTheBaseAndLaterOnesAppend) {
  const StatusOr<Scenario> parsed = Parse(
      "base = hull-large\n"
      "patch = 1, 2, 3, 4, 0.5\n"
      "alpha = 0.5\n"
      "patch = 5, 6, 7, 8, 0.25\n"
      "patch = 0, 0, 1, 1, 1\n");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  ASSERT_EQ(parsed->patches.size(), 3u);
  EXPECT_EQ(parsed->patches[0].u_min, 1.0);
  EXPECT_EQ(parsed->patches[0].v_min, 2.0);
  EXPECT_EQ(parsed->patches[0].u_max, 3.0);
  EXPECT_EQ(parsed->patches[0].v_max, 4.0);
  EXPECT_EQ(parsed->patches[0].saliency, 0.5);
  EXPECT_EQ(parsed->patches[1].u_min, 5.0);
  EXPECT_EQ(parsed->patches[1].saliency, 0.25);
  EXPECT_EQ(parsed->patches[2].saliency, 1.0);
}

TEST(ScenarioFile, WithoutPatchLinesTheBasePatchesStay) {
  const StatusOr<Scenario> parsed = Parse("base = basin-alternating\n");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  ExpectSameScenario(*parsed, BuiltinScenario("basin-alternating").value());
}

TEST(ScenarioFile, PatchesNoneClearsThem) {
  const StatusOr<Scenario> parsed = Parse("base = basin-band\npatches = none\n");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_TRUE(parsed->patches.empty());
}

TEST(ScenarioFile, FormatRoundTripsEveryBuiltinExactly) {
  for (const std::string& name : BuiltinScenarioNames()) {
    SCOPED_TRACE(name);
    const Scenario builtin = BuiltinScenario(name).value();
    const std::string text = FormatScenario(builtin);
    const StatusOr<Scenario> parsed = Parse(text, name + ".scenario");
    ASSERT_TRUE(parsed.ok()) << parsed.status().ToString() << "\n" << text;
    ExpectSameScenario(*parsed, builtin);
  }
}

TEST(ScenarioFile, FormatRoundTripsEveryFieldAndAwkwardNumbers) {
  ExpectSameScenario(Parse(FormatScenario(FullScenario())).value(), FullScenario());

  Scenario s = FullScenario();
  s.length_u = 0.1 + 0.2;
  s.length_v = 1.0 / 3.0;
  s.trackline_spacing = 1e-300;
  s.depth = 0.0;
  s.uncertainty_threshold = 4.9406564584124654e-324;  // the smallest subnormal
  s.active_slam.planner.max_revisit_distance = 1.7976931348623157e308;
  s.sensors.odometry_sigma = {std::nextafter(1.0, 2.0), 2.0 / 3.0, 1e-17, 123456789.123456789, 5e-5, 0.7};
  s.patches = {{-1.0 / 7.0, -0.0, 1e9, 2.5, 0.1 + 0.7}};
  const std::string text = FormatScenario(s);
  const StatusOr<Scenario> parsed = Parse(text);
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString() << "\n" << text;
  ExpectSameScenario(*parsed, s);
}

TEST(ScenarioFile, FormatWritesPatchesNoneForNoPatches) {
  Scenario s;
  s.name = "bare";
  const std::string text = FormatScenario(s);
  EXPECT_NE(text.find("patches = none"), std::string::npos) << text;
  // Read over a base with patches it still gives none.
  const StatusOr<Scenario> parsed = Parse("base = basin-band\n" + text);
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  ExpectSameScenario(*parsed, s);
}

// `horizon = trackline` is one trackline's length, whatever length_u the file or its base gives;
// it round-trips as the word, and a value that is neither a number nor the word is refused.
TEST(ScenarioFile, HorizonOfOneTrackline) {
  const StatusOr<Scenario> parsed = Parse("base = basin-band\nlength_u = 12.5\nhorizon = trackline\n");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_FALSE(parsed->horizon.has_value());
  EXPECT_EQ(parsed->HorizonLength(), 12.5);
  const std::string text = FormatScenario(*parsed);
  EXPECT_NE(text.find("horizon_length = trackline\n"), std::string::npos) << text;
  const StatusOr<Scenario> again = Parse(text);
  ASSERT_TRUE(again.ok()) << again.status().ToString();
  ExpectSameScenario(*again, *parsed);

  const StatusOr<Scenario> metres = Parse("horizon = 7\n");
  ASSERT_TRUE(metres.ok());
  EXPECT_EQ(metres->HorizonLength(), 7.0);
  const StatusOr<Scenario> bad = Parse("horizon = lane\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("'trackline'"), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("line 1"), std::string::npos) << bad.status().message();
}

struct Refusal {
  const char* what;
  std::string text;
  int line;
  std::vector<std::string> fragments;  // each must be in the message
};

TEST(ScenarioFile, RefusesMalformedLines) {
  const std::vector<Refusal> refusals = {
      {"unknown key", "name = x\nlenght_u = 3\n", 2, {"unknown key", "lenght_u"}},
      {"case matters", "Length_U = 3\n", 1, {"unknown key", "Length_U"}},
      {"missing '='", "# c\nlength_u 10\n", 2, {"length_u 10", "no '='"}},
      {"empty key", "= 3\n", 1, {"no key", "= 3"}},
      {"empty value", "\n\nlength_u =   # nothing\n", 3, {"length_u", "empty"}},
      {"trailing junk", "length_u = 1.5x\n", 1, {"length_u", "'1.5x'", "not a number"}},
      {"two numbers", "length_u = 1 2\n", 1, {"length_u", "'1 2'", "not a number"}},
      {"nan", "speed = nan\n", 1, {"speed", "'nan'", "finite"}},
      {"inf", "speed = -inf\n", 1, {"speed", "'-inf'", "finite"}},
      {"overflow", "speed = 1e999\n", 1, {"speed", "'1e999'", "not a number in the range of double"}},
      {"hex", "speed = 0x10\n", 1, {"speed", "'0x10'", "not a number"}},
      {"fractional int", "beta = 2.5\n", 1, {"beta", "'2.5'", "not an integer"}},
      {"int overflow", "iterations = 99999999999\n", 1, {"iterations", "'99999999999'", "range of int"}},
      {"text int", "det_every = two\n", 1, {"det_every", "'two'", "not an integer"}},
      {"bad kind", "kind = ocean\n", 1, {"kind", "'ocean'", "seafloor or hull"}},
      {"bad hull tracklines", "hull_tracklines = diagonal\n", 1, {"hull_tracklines", "'diagonal'", "horizontal or vertical"}},
      {"odometry count", "odometry_sigma = 1, 2, 3\n", 1, {"odometry_sigma", "'1, 2, 3'", "3 items", "expected 6"}},
      {"registration count", "registration_sigma = 1, 2, 3, 4\n", 1,
       {"registration_sigma", "4 items", "expected 3"}},
      {"trailing comma", "registration_sigma = 1, 2,\n", 1, {"registration_sigma", "empty item 3"}},
      {"bad item", "odometry_sigma = 1, 2, x, 4, 5, 6\n", 1, {"odometry_sigma", "item 3 'x'", "not a number"}},
      {"patch count", "patch = 1, 2, 3, 4\n", 1, {"patch", "'1, 2, 3, 4'", "expected 5"}},
      {"patch item", "patch = 1, 2, 3, 4, high\n", 1, {"patch", "item 5 'high'"}},
      {"twice", "length_u = 1\n\nlength_u = 2\n", 3, {"length_u", "lines 1 and 3"}},
      {"name twice", "name = a\nname = b\n", 2, {"name", "lines 1 and 2"}},
      {"base twice", "base = basin-band\nbase = hull-large\n", 2, {"base", "lines 1 and 2"}},
      {"base not first", "# c\nname = x\nbase = basin-band\n", 3, {"base", "first key", "line 2", "'name'"}},
      {"unknown base", "base = nope\n", 1, {"base", "'nope'", "basin-band", "hull-large"}},
      {"patches not none", "patches = 0\n", 1, {"patches", "'0'", "none"}},
      {"patches twice", "patches = none\npatches = none\n", 2, {"patches", "lines 1 and 2"}},
      {"patch after none", "patches = none\npatch = 0, 0, 1, 1, 1\n", 2, {"patch", "line 1"}},
      {"none after patch", "patch = 0, 0, 1, 1, 1\npatches = none\n", 2, {"patches", "line 1"}},
  };
  for (const Refusal& refusal : refusals) {
    SCOPED_TRACE(refusal.what);
    const StatusOr<Scenario> parsed = Parse(refusal.text, "bad.scenario");
    ASSERT_FALSE(parsed.ok());
    EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidArgument) << parsed.status().ToString();
    const std::string& message = parsed.status().message();
    EXPECT_EQ(message.rfind("bad.scenario: line " + std::to_string(refusal.line) + ": ", 0), 0u) << message;
    for (const std::string& fragment : refusal.fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << message;
    }
  }
}

TEST(ScenarioFile, ValidateErrorsComeThrough) {
  StatusOr<Scenario> parsed = Parse("name = narrow\ntrackline_spacing = -1\n", "bad.scenario");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(parsed.status().message(),
            "bad.scenario: scenario 'narrow': field 'trackline_spacing' must be > 0, got -1");

  parsed = Parse("base = basin-band\npatch = 3, 0, 1, 1, 0.5\n", "bad.scenario");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(parsed.status().message().rfind("bad.scenario: ", 0), 0u) << parsed.status().message();
  EXPECT_NE(parsed.status().message().find("patch 1"), std::string::npos) << parsed.status().message();

  parsed = Parse("false_registration_rate = 1.5\n", "bad.scenario");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("'false_registration_rate' must be in [0, 1], got 1.5"),
            std::string::npos)
      << parsed.status().message();
  parsed = Parse("screen_registrations = 2\n", "bad.scenario");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("'screen_registrations' must be 0 or 1, got 2"),
            std::string::npos)
      << parsed.status().message();
  parsed = Parse("link_oracle = 2\n", "bad.scenario");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("'link_oracle' must be 0 or 1, got 2"),
            std::string::npos)
      << parsed.status().message();

  parsed = Parse("max_edge = 4\n", "bad.scenario");  // near_radius 3 < max_edge
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("near_radius"), std::string::npos) << parsed.status().message();

  parsed = Parse("registration_sigma = 0.1, 0, 0.1\n", "bad.scenario");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("registration_sigma"), std::string::npos)
      << parsed.status().message();
}

TEST(ScenarioFile, ReadsAFile) {
  const std::string path = testing::WriteScratchFile("scenario_file_test_", "full.scenario", kFullFile);
  const StatusOr<Scenario> read = ReadScenarioFile(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ExpectSameScenario(*read, FullScenario());
}

TEST(ScenarioFile, FileErrorsStartWithThePath) {
  const std::string path =
      testing::WriteScratchFile("scenario_file_test_", "bad.scenario", "name = x\nlength_u = long\n");
  const StatusOr<Scenario> read = ReadScenarioFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(read.status().message().rfind(path + ": line 2: ", 0), 0u) << read.status().message();

  const std::string invalid =
      testing::WriteScratchFile("scenario_file_test_", "invalid.scenario", "speed = 0\n");
  const StatusOr<Scenario> read_invalid = ReadScenarioFile(invalid);
  ASSERT_FALSE(read_invalid.ok());
  EXPECT_EQ(read_invalid.status().message().rfind(invalid + ": scenario 'custom': field 'speed'", 0), 0u)
      << read_invalid.status().message();
}

TEST(ScenarioFile, MissingFileIsNotFound) {
  const std::string path = testing::ScratchFile("scenario_file_test_", "missing.scenario");
  const StatusOr<Scenario> read = ReadScenarioFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), StatusCode::kNotFound);
  EXPECT_NE(read.status().message().find(path), std::string::npos) << read.status().message();

  const StatusOr<Scenario> directory = ReadScenarioFile(OASIS_BINARY_DIR);
  ASSERT_FALSE(directory.ok());
  EXPECT_EQ(directory.status().code(), StatusCode::kNotFound);
}

TEST(ScenarioFile, TheExampleFileParses) {
  const std::string path = std::string(OASIS_SOURCE_DIR) + "/simulation/scenarios/example.scenario";
  const StatusOr<Scenario> read = ReadScenarioFile(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read->name, "example-basin");
  EXPECT_EQ(read->kind, SurveyKind::kSeafloor);
  EXPECT_EQ(read->length_u, 12.0);
  EXPECT_EQ(read->patches.size(), 2u);
  EXPECT_EQ(read->trackline_spacing, BuiltinScenario("basin-band")->trackline_spacing);
  // And it survives a round trip.
  ExpectSameScenario(Parse(FormatScenario(*read)).value(), *read);
}

TEST(Scenario, EveryBuiltinIsValid) {
  for (const std::string& name : BuiltinScenarioNames()) {
    SCOPED_TRACE(name);
    const StatusOr<Scenario> builtin = BuiltinScenario(name);
    ASSERT_TRUE(builtin.ok()) << builtin.status().ToString();
    EXPECT_EQ(builtin->name, name);
    EXPECT_TRUE(builtin->Validate().ok()) << builtin->Validate().ToString();
    EXPECT_FALSE(builtin->TracklineOffsets().empty());
  }
  EXPECT_TRUE(Scenario().Validate().ok()) << Scenario().Validate().ToString();
}

TEST(Scenario, UnknownBuiltinIsNotFoundListingTheNames) {
  const StatusOr<Scenario> unknown = BuiltinScenario("nope");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().code(), StatusCode::kNotFound);
  EXPECT_NE(unknown.status().message().find("nope"), std::string::npos);
  for (const std::string& name : BuiltinScenarioNames()) {
    EXPECT_NE(unknown.status().message().find(name), std::string::npos) << unknown.status().message();
  }
}

}  // namespace
}  // namespace oasis::survey
