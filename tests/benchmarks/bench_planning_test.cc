// The planning benchmarks as programs: a small run of each writes its table (and the evaluators
// agree to 1e-9 in it), and bad flags are refused naming the value. Speed is not asserted here:
// the benchmarks print it.
#include <gtest/gtest.h>

#include <string>

#include "testing/program.h"

namespace oasis {
namespace {

using testing::ProgramRun;

TEST(BenchCandidateEvalTest, SmallGraphsAgreeWithTheReference) {
  const std::string json = testing::ScratchFile("bench_planning_test_", "candidate_eval.json");
  const ProgramRun run = testing::RunProgram(
      "bench_candidate_eval",
      "--poses=200,400 --candidates=80 --naive_candidates=4 --fast_repeats=1 --json=" + json);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json table = testing::ParseJson(testing::ReadFile(json));
  ASSERT_EQ(table["rows"].size(), 2u) << table.dump();
  EXPECT_EQ(testing::JsonNumber(table, "/rows/1/poses"), 400.0);
  for (const std::string row : {"/rows/0/", "/rows/1/"}) {
    SCOPED_TRACE(row);
    EXPECT_LE(testing::JsonNumber(table, row + "max_rel_error"), 1e-9);
    EXPECT_GT(testing::JsonNumber(table, row + "naive_ms"), 0.0);
    EXPECT_GT(testing::JsonNumber(table, row + "fast_ms"), 0.0);
    EXPECT_GT(testing::JsonNumber(table, row + "expected_registrations_per_candidate"), 1.0);
    // The horizon after every candidate, with registrations along it, agrees with the reference.
    EXPECT_GT(testing::JsonNumber(table, row + "horizon_steps"), 10.0);
    EXPECT_GT(testing::JsonNumber(table, row + "horizon_expected_registrations"), 1.0);
    EXPECT_GT(testing::JsonNumber(table, row + "horizon_ms"), 0.0);
    EXPECT_LE(testing::JsonNumber(table, row + "horizon_max_rel_error"), 1e-9);
  }
}

TEST(BenchCandidateEvalTest, RefusesASizeThatIsNotWholeTracklinePairs) {
  const ProgramRun run = testing::RunProgram("bench_candidate_eval", "--poses=1000,150");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("'150'"), std::string::npos) << run.output;
}

// A chain of relative poses: an event's new vertices do not move the old ones (the program must
// see that), so a factor carried from the last event would be exact. With loop closures the old
// vertices move and it is not, though close.
TEST(BenchStaleLinearizationTest, ExactOnAChainAndCloseWithLoopClosures) {
  std::string chain;
  for (int i = 0; i < 40; ++i) {
    chain += "VERTEX_SE3:QUAT " + std::to_string(i) + " " + std::to_string(0.5 * i) +
             " 0 -5 0 0 0 1\n";
  }
  const std::string information = " 100 0 0 0 0 0 100 0 0 0 0 100 0 0 0 400 0 0 400 0 400\n";
  for (int i = 0; i + 1 < 40; ++i) {
    chain += "EDGE_SE3:QUAT " + std::to_string(i) + " " + std::to_string(i + 1) +
             " 0.5 0.01 0 0 0 0.01 0.99995" + information;
  }
  const std::string file = testing::WriteScratchFile("bench_planning_test_", "chain.g2o", chain);
  const std::string json = testing::ScratchFile("bench_planning_test_", "stale_chain.json");
  ProgramRun run = testing::RunProgram(
      "bench_stale_linearization", "--graph=" + file + " --first=10 --step=10 --json=" + json);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  nlohmann::json table = testing::ParseJson(testing::ReadFile(json));
  // (Up to the optimizer's tolerance: re-optimizing moves the old vertices by well under 1e-6 m.)
  EXPECT_LE(testing::JsonNumber(table, "/largest_shift_m"), 1e-6);
  EXPECT_LE(testing::JsonNumber(table, "/largest_current_uncertainty_relative_error"), 1e-7);
  EXPECT_LE(testing::JsonNumber(table, "/largest_marginal_relative_error"), 1e-7);

  const std::string survey = testing::ScratchFile("bench_planning_test_", "stale_survey.json");
  run = testing::RunProgram("bench_stale_linearization",
                            "--poses=240 --first=80 --step=40 --json=" + survey);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  table = testing::ParseJson(testing::ReadFile(survey));
  EXPECT_GT(testing::JsonNumber(table, "/largest_shift_m"), 1e-3);
  EXPECT_GT(testing::JsonNumber(table, "/largest_marginal_relative_error"), 0.0);
  const double error = testing::JsonNumber(table, "/largest_current_uncertainty_relative_error");
  EXPECT_GT(error, 0.0);
  EXPECT_LT(error, 0.01);
}

TEST(BenchStaleLinearizationTest, RefusesAFirstEventOutOfRange) {
  const ProgramRun run = testing::RunProgram("bench_stale_linearization", "--poses=100 --first=1");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("--first must be in [2, 100]"), std::string::npos) << run.output;
}

TEST(BenchPlanningEventTest, PrintsEveryPlanningEvent) {
  const std::string scenario = testing::WriteScratchFile(
      "bench_planning_test_", "tiny.scenario",
      "base = basin-band\nname = tiny\nlength_u = 4\nlength_v = 1.2\niterations = 3\n"
      "uncertainty_threshold = 2e-5\n");
  const std::string json = testing::ScratchFile("bench_planning_test_", "planning_event.json");
  const ProgramRun run = testing::RunProgram(
      "bench_planning_event", "--scenario_file=" + scenario + " --budget_ms=0 --json=" + json);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("propagated"), std::string::npos) << run.output;
  const nlohmann::json table = testing::ParseJson(testing::ReadFile(json));
  EXPECT_GT(testing::JsonAt(table, "/events").size(), 0u) << table.dump();
  EXPECT_EQ(testing::JsonNumber(table, "/events/0/iterations"), 3.0);
  EXPECT_EQ(testing::JsonNumber(table, "/budget_ms"), 0.0);
  EXPECT_EQ(testing::JsonNumber(table, "/iterations"), 3.0);
}

TEST(BenchPlanningEventTest, RefusesAnUnknownScenario) {
  const ProgramRun run = testing::RunProgram("bench_planning_event", "--scenario=atlantis");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("atlantis"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace oasis
