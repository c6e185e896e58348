// The survey simulator end to end on small scenarios: determinism by seed, each strategy's
// decision rule (open-loop never revisits, DET on its schedule, PDN only above the threshold, the
// proposed planner at its planning events) and the files a run writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "oasis/survey/nominal_policy.h"
#include "oasis/base/number_text.h"
#include "oasis/survey/picture_data.h"
#include "oasis/survey/survey_output.h"
#include "oasis/survey/survey_simulator.h"
#include "testing/numeric_jacobian.h"
#include "testing/program.h"

namespace oasis::survey {
namespace {

using testing::ValueOrDie;

// 6 m × 1.8 m, four tracklines, salient along the first; an iteration budget only, so the
// proposed planner is deterministic.
Scenario SmallScenario() {
  Scenario s = ValueOrDie(BuiltinScenario("basin-band"));
  s.name = "small";
  s.length_u = 6.0;
  s.length_v = 1.8;
  s.patches = {{-1.0, -1.0, 7.0, 0.3, 0.85}};
  s.uncertainty_threshold = 2e-5;
  s.active_slam.iterations = 5;
  s.active_slam.budget_ms = 0.0;
  s.plan_every = 3.0;
  return s;
}

SurveyResult Simulate(const Scenario& scenario, Strategy strategy, unsigned seed) {
  auto simulator = ValueOrDie(SurveySimulator::Create(scenario, strategy, seed));
  return ValueOrDie(simulator->Run());
}

TEST(SurveySimulatorTest, SameSeedSameSurveyOtherSeedOtherNoise) {
  const Scenario scenario = SmallScenario();
  const SurveyResult a = Simulate(scenario, Strategy::kProposed, 7);
  const SurveyResult b = Simulate(scenario, Strategy::kProposed, 7);
  const SurveyResult c = Simulate(scenario, Strategy::kProposed, 8);
  ASSERT_EQ(a.keyframes.size(), b.keyframes.size());
  ASSERT_FALSE(a.planning_events.empty());
  for (size_t i = 0; i < a.keyframes.size(); ++i) {
    EXPECT_EQ(a.keyframes[i].true_position, b.keyframes[i].true_position) << "keyframe " << i;
    EXPECT_EQ(a.keyframes[i].uncertainty, b.keyframes[i].uncertainty) << "keyframe " << i;
  }
  ASSERT_EQ(a.planning_events.size(), b.planning_events.size());
  for (size_t i = 0; i < a.planning_events.size(); ++i) {
    EXPECT_EQ(a.planning_events[i].action, b.planning_events[i].action);
    EXPECT_EQ(a.planning_events[i].predicted_uncertainty, b.planning_events[i].predicted_uncertainty);
  }
  EXPECT_NE(a.keyframes.back().true_position, c.keyframes.back().true_position);
}

// One registration in five a false match, on the DET survey of basin-band (many loop closures):
// without screening the map takes them in (or breaks: SLAM stops with an error); with it, none
// gets in and the trajectory stays within centimetres.
TEST(SurveySimulatorTest, ScreeningKeepsFalseRegistrationsOut) {
  Scenario scenario = ValueOrDie(BuiltinScenario("basin-band"));
  scenario.false_registration_rate = 0.2;
  scenario.screen_registrations = 0;
  auto unscreened = ValueOrDie(SurveySimulator::Create(scenario, Strategy::kDeterministic, 1))->Run();
  if (unscreened.ok()) {
    EXPECT_GT(unscreened->Summarize().false_loop_closures, 0);
    EXPECT_EQ(unscreened->Summarize().rejected_registrations, 0);
  } else {  // broken: the information became singular
    EXPECT_EQ(unscreened.status().code(), StatusCode::kNumericalFailure) << unscreened.status().ToString();
  }
  scenario.screen_registrations = 1;
  const SurveyResult screened = Simulate(scenario, Strategy::kDeterministic, 1);
  const SurveySummary summary = screened.Summarize();
  EXPECT_EQ(summary.false_loop_closures, 0);
  EXPECT_GT(summary.rejected_registrations, 0);
  EXPECT_GT(summary.loop_closures, 50);
  EXPECT_LT(summary.final_rmse_m, 0.15);
  int false_matches = 0;
  for (const RegistrationRecord& r : screened.registrations) false_matches += r.false_match;
  EXPECT_GT(false_matches, 5);  // they were there to refuse
}

TEST(SurveySimulatorTest, OpenLoopFollowsThePolicyOnly) {
  const Scenario scenario = SmallScenario();
  const SurveyResult result = Simulate(scenario, Strategy::kOpenLoop, 1);
  EXPECT_TRUE(result.revisits.empty());
  EXPECT_TRUE(result.planning_events.empty());
  for (const KeyframeRecord& k : result.keyframes) EXPECT_EQ(k.mode, Mode::kExplore);
  // The policy's length, up to the steps back onto it after loop closures move the estimate.
  const NominalPolicy policy{World(scenario)};
  EXPECT_NEAR(result.Summarize().path_length_m, policy.length(), 0.02 * policy.length());
  // Uncertainty grows without revisits once the salient first trackline is left behind.
  EXPECT_GT(result.keyframes.back().uncertainty, result.keyframes[12].uncertainty);
}

TEST(SurveySimulatorTest, DeterministicRevisitsRetraceEveryOtherTrackline) {
  Scenario scenario = SmallScenario();
  scenario.det_every = 2;
  const SurveyResult result = Simulate(scenario, Strategy::kDeterministic, 1);
  // Four tracklines: after the 2nd (the 4th is the survey's end, where nothing is left to do).
  ASSERT_EQ(result.revisits.size(), 1u);
  EXPECT_NEAR(result.revisits[0].planned_length, 2.0 * scenario.length_u, 1e-9);
  const KeyframeRecord& start = result.keyframes[result.revisits[0].start_keyframe];
  EXPECT_NEAR(start.path_length, 2.0 * scenario.length_u + scenario.trackline_spacing, 0.3);
  double revisited = 0.0;
  for (size_t i = 1; i < result.keyframes.size(); ++i) {
    if (result.keyframes[i].mode == Mode::kRevisit) {
      revisited += result.keyframes[i].path_length - result.keyframes[i - 1].path_length;
    }
  }
  EXPECT_NEAR(revisited, 2.0 * scenario.length_u, 0.1);
  scenario.det_every = 1;
  EXPECT_EQ(Simulate(scenario, Strategy::kDeterministic, 1).revisits.size(), 3u);
}

TEST(SurveySimulatorTest, PdnRevisitsOnlyAboveTheThreshold) {
  Scenario scenario = SmallScenario();
  const SurveyResult result = Simulate(scenario, Strategy::kPdn, 1);
  ASSERT_FALSE(result.revisits.empty()) << "the threshold is low enough to be exceeded";
  for (const RevisitRecord& revisit : result.revisits) {
    EXPECT_GT(revisit.uncertainty_at_start, scenario.uncertainty_threshold);
  }
  scenario.uncertainty_threshold = 1.0;  // never exceeded
  EXPECT_TRUE(Simulate(scenario, Strategy::kPdn, 1).revisits.empty());
}

TEST(SurveySimulatorTest, ProposedPlansAtTracklineEndsAndRecordsOutcomes) {
  const Scenario scenario = SmallScenario();
  const SurveyResult result = Simulate(scenario, Strategy::kProposed, 1);
  // Events at the ends of the first three tracklines and every plan_every metres between.
  ASSERT_GE(result.planning_events.size(), 3u);
  int resolved = 0;
  for (size_t i = 0; i < result.planning_events.size(); ++i) {
    const PlanningEventRecord& event = result.planning_events[i];
    SCOPED_TRACE("event " + std::to_string(i));
    EXPECT_GT(event.candidates_propagated, 0);
    EXPECT_GE(event.candidates_processed, 1);
    EXPECT_EQ(event.iterations, scenario.active_slam.iterations);
    EXPECT_TRUE(event.action == "explore" || event.action == "revisit");
    EXPECT_GT(event.predicted_uncertainty, 0.0);
    const bool outcome = std::isfinite(event.actual_uncertainty);
    // An outcome, or replaced by the next event before its look-ahead ended, or the last.
    EXPECT_TRUE(outcome || event.superseded || i + 1 == result.planning_events.size());
    EXPECT_FALSE(outcome && event.superseded);
    if (outcome) {
      ++resolved;
      // The planned path, to within closures that move the estimate (the look-ahead is shorter
      // within `lookahead` of the survey's end).
      EXPECT_GE(event.actual_length, 0.9 * event.predicted_length) << event.predicted_length;
    }
  }
  EXPECT_GE(resolved, 1);
}

// With link_oracle the scenario's registration model reaches the planner: every event plans (none
// falls back to exploring), and the registrations the events expect are not the learned models'.
TEST(SurveySimulatorTest, TheLinkOracleReachesThePlanner) {
  Scenario scenario = SmallScenario();
  const SurveyResult learned = Simulate(scenario, Strategy::kProposed, 1);
  scenario.link_oracle = 1;
  const SurveyResult oracle = Simulate(scenario, Strategy::kProposed, 1);
  ASSERT_FALSE(oracle.planning_events.empty());
  double learned_expected = 0.0, oracle_expected = 0.0;
  for (const PlanningEventRecord& event : learned.planning_events) {
    learned_expected += event.expected_registrations;
  }
  for (const PlanningEventRecord& event : oracle.planning_events) {
    EXPECT_EQ(event.fallback_reason, "") << "keyframe " << event.keyframe;
    oracle_expected += event.expected_registrations;
  }
  EXPECT_GT(oracle_expected, 0.0);
  EXPECT_NE(oracle_expected, learned_expected);
}

TEST(SurveySimulatorTest, WritesTheSummaryTablesAndPictureData) {
  const Scenario scenario = SmallScenario();
  auto simulator = ValueOrDie(SurveySimulator::Create(scenario, Strategy::kProposed, 1));
  const SurveyResult result = ValueOrDie(simulator->Run());
  const std::string dir = testing::ScratchFile("survey_simulator_test_", "out");
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(WriteSurveyFiles(result, dir).ok());
  ASSERT_TRUE(WritePictureData(result, simulator->world(), *simulator->final_saliency(), dir).ok());
  for (const char* file : {"summary.json", "trajectory.csv", "uncertainty.csv", "track.csv", "loop_closures.csv",
                           "saliency_map.csv", "pictures.json"}) {
    EXPECT_TRUE(testing::FileExists(dir + "/" + file)) << file;
  }
  const nlohmann::json summary = testing::ParseJson(testing::ReadFile(dir + "/summary.json"));
  const SurveySummary expected = result.Summarize();
  EXPECT_EQ(testing::JsonNumber(summary, "/path_length_m"), expected.path_length_m);
  EXPECT_EQ(testing::JsonNumber(summary, "/exploration_max_uncertainty_fraction"),
            expected.exploration_max_uncertainty_fraction);
  EXPECT_EQ(testing::JsonNumber(summary, "/exploration_mean_uncertainty_fraction"),
            expected.exploration_mean_uncertainty_fraction);
  EXPECT_EQ(testing::JsonNumber(summary, "/final_uncertainty_fraction"),
            expected.final_uncertainty_fraction);
  EXPECT_EQ(testing::JsonNumber(summary, "/loop_closures"), expected.loop_closures);
  EXPECT_EQ(testing::JsonNumber(summary, "/revisits"), expected.revisits);
  ASSERT_EQ(testing::JsonAt(summary, "/planning_events").size(), result.planning_events.size());
  ASSERT_FALSE(result.planning_events.empty());
  const PlanningEventRecord& first = result.planning_events.front();
  EXPECT_EQ(testing::JsonNumber(summary, "/planning_events/0/candidates_propagated"),
            first.candidates_propagated);
  for (const char* key : {"/planning_events/0/seconds_to_best",
                          "/planning_events/0/predicted_length_m",
                          "/planning_events/0/actual_uncertainty"}) {
    testing::JsonAt(summary, key);  // present (a number, or null when not known)
  }
  const std::string trajectory = testing::ReadFile(dir + "/trajectory.csv");
  EXPECT_EQ(static_cast<size_t>(std::count(trajectory.begin(), trajectory.end(), '\n')),
            result.keyframes.size() + 1);
}

// A front end whose every image is salient and every registration "succeeds" with a NaN
// bearing (as OpenCV's decomposition of a degenerate homography once gave).
class NanBearingImagery final : public KeyframeImagery {
 public:
  const char* name() const override { return "nan-bearing"; }
  StatusOr<double> Capture(NodeId, const Pose3&) override { return 0.9; }
  StatusOr<KeyframeRegistration> Register(NodeId, NodeId) override {
    ++registrations_;
    KeyframeRegistration registration;
    registration.success = true;
    registration.measurement.azimuth = std::nan("");
    return registration;
  }
  ImageryTimings timings() const override { return {}; }
  int registrations_ = 0;
};

// Such a measurement is dropped, as a failed registration: the survey finishes.
TEST(SurveySimulatorTest, ANonFiniteRegistrationIsDroppedAndTheSurveyGoesOn) {
  auto imagery = std::make_unique<NanBearingImagery>();
  const NanBearingImagery* front_end = imagery.get();
  auto simulator = SurveySimulator::Create(SmallScenario(), Strategy::kDeterministic, 1, std::move(imagery));
  ASSERT_TRUE(simulator.ok()) << simulator.status().ToString();
  const StatusOr<SurveyResult> result = (*simulator)->Run();
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_GT(front_end->registrations_, 0) << "the check proves nothing";
  EXPECT_EQ(static_cast<int>(result->registrations.size()), front_end->registrations_);
  for (const RegistrationRecord& record : result->registrations) EXPECT_FALSE(record.success);
  EXPECT_EQ(result->Summarize().loop_closures, 0);
  // The whole nominal policy was surveyed, not stopped at the first such registration.
  EXPECT_GE(result->Summarize().path_length_m, 0.98 * NominalPolicy{World(SmallScenario())}.length());
}

TEST(SurveySimulatorTest, RefusesAnInvalidScenario) {
  Scenario scenario = SmallScenario();
  scenario.keyframe_spacing = -0.5;
  const auto simulator = SurveySimulator::Create(scenario, Strategy::kOpenLoop, 1);
  ASSERT_FALSE(simulator.ok());
  EXPECT_NE(simulator.status().message().find("keyframe_spacing"), std::string::npos);
}

TEST(SurveySimulatorTest, HullSurveyRunsInItsVerticalPlane) {
  Scenario scenario = ValueOrDie(BuiltinScenario("hull-patches"));
  scenario.length_u = 6.0;
  scenario.length_v = 1.5;
  scenario.active_slam.iterations = 10;
  scenario.active_slam.budget_ms = 0.0;
  const SurveyResult result = Simulate(scenario, Strategy::kProposed, 1);
  ASSERT_FALSE(result.planning_events.empty());
  for (const KeyframeRecord& k : result.keyframes) {
    EXPECT_NEAR(k.true_position.y(), -scenario.standoff, 0.3) << "keyframe " << k.id;
    EXPECT_LE(k.true_position.z(), -scenario.depth + 0.3);
  }
}

// The rows of a CSV text after its header (checked), each split at commas.
std::vector<std::vector<std::string>> CsvRows(const std::string& text, const std::string& header) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, header);
  while (std::getline(lines, line)) {
    std::vector<std::string> row;
    for (std::string_view item : SplitList(line)) row.emplace_back(item);
    rows.push_back(std::move(row));
  }
  return rows;
}

double Number(const std::string& text) {
  const std::optional<double> number = ParseNumber(text);
  EXPECT_TRUE(number.has_value()) << "'" << text << "'";
  return number.value_or(std::nan(""));
}

TEST(SurveySimulatorTest, PictureDataIsInTheMapsCoordinates) {
  const Scenario scenario = SmallScenario();
  auto simulator = ValueOrDie(SurveySimulator::Create(scenario, Strategy::kProposed, 1));
  const SurveyResult result = ValueOrDie(simulator->Run());
  const World& world = simulator->world();

  const auto track = CsvRows(TrackCsv(result, world),
                             "id,time_s,path_length_m,mode,true_map_x,true_map_y,final_map_x,final_map_y,true_v");
  ASSERT_EQ(track.size(), result.keyframes.size());
  for (size_t k = 0; k < track.size(); k += 7) {
    const KeyframeRecord& keyframe = result.keyframes[k];
    ASSERT_EQ(track[k].size(), 9u);
    EXPECT_EQ(Number(track[k][0]), keyframe.id);
    EXPECT_EQ(track[k][3], ToString(keyframe.mode));
    const Eigen::Vector2d truth = world.MapOf(keyframe.true_position);
    const Eigen::Vector2d estimate = world.MapOf(keyframe.final_estimate);
    EXPECT_NEAR(Number(track[k][4]), truth.x(), 1e-8);
    EXPECT_NEAR(Number(track[k][5]), truth.y(), 1e-8);
    EXPECT_NEAR(Number(track[k][6]), estimate.x(), 1e-8);
    EXPECT_NEAR(Number(track[k][7]), estimate.y(), 1e-8);
    EXPECT_NEAR(Number(track[k][8]), world.ChartOf(keyframe.true_position).y(), 1e-8);
  }

  const auto closures = CsvRows(LoopClosuresCsv(result), "target,current,false_match,rejected");
  const auto successes = std::count_if(result.registrations.begin(), result.registrations.end(),
                                       [](const RegistrationRecord& r) { return r.success; });
  ASSERT_GT(successes, 0);
  EXPECT_EQ(static_cast<long>(closures.size()), successes);

  // Every cell of the grid once, row by row; the true saliency is the world's at the cell centre.
  const MapGrid grid = PictureMapGrid(world);
  const auto cells = CsvRows(ValueOrDie(SaliencyMapCsv(world, *simulator->final_saliency())),
                             "map_x,map_y,true_saliency,predicted_saliency");
  ASSERT_EQ(cells.size(), static_cast<size_t>(grid.nx) * grid.ny);
  for (size_t k = 0; k < cells.size(); k += 97) {
    const int i = static_cast<int>(k) % grid.nx, j = static_cast<int>(k) / grid.nx;
    EXPECT_NEAR(Number(cells[k][0]), grid.Centre(i, j).x(), 1e-9);
    EXPECT_NEAR(Number(cells[k][1]), grid.Centre(i, j).y(), 1e-9);
    const Eigen::Vector2d chart = world.ChartOf(world.PositionOnMap(grid.Centre(i, j)));
    EXPECT_NEAR(Number(cells[k][2]), world.TrueSaliency(chart.x(), chart.y()), 1e-9);
    EXPECT_GE(Number(cells[k][3]), 0.0);
    EXPECT_LE(Number(cells[k][3]), 1.0);
  }
  // The grid covers the chart with its margin: the chart's corners are inside it.
  for (const auto& [u, v] : {std::pair{0.0, 0.0}, std::pair{scenario.length_u, scenario.length_v}}) {
    const Eigen::Vector2d corner = world.MapOf(world.PositionAt(u, v));
    EXPECT_GT(corner.x(), grid.x0);
    EXPECT_LT(corner.x(), grid.x0 + grid.nx * grid.cell);
    EXPECT_GT(corner.y(), grid.y0);
    EXPECT_LT(corner.y(), grid.y0 + grid.ny * grid.cell);
  }

  const nlohmann::json pictures = testing::ParseJson(PicturesJson(result, world));
  EXPECT_EQ(testing::JsonNumber(pictures, "/map_cells/0"), grid.nx);
  EXPECT_EQ(testing::JsonNumber(pictures, "/map_cells/1"), grid.ny);
  EXPECT_EQ(testing::JsonAt(pictures, "/map_x_label"), world.MapLabel(0));
  EXPECT_EQ(testing::JsonNumber(pictures, "/reliability_min_attempts"), kReliabilityMinAttempts);
}

}  // namespace
}  // namespace oasis::survey
