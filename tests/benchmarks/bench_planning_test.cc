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
  const std::string table = testing::ReadFile(json);
  EXPECT_NE(table.find("\"poses\": 400"), std::string::npos) << table;
  const double error = testing::JsonNumber(table, "max_rel_error");
  EXPECT_LE(error, 1e-9) << table;  // the first row's
  EXPECT_GT(testing::JsonNumber(table, "naive_ms"), 0.0) << table;
  EXPECT_GT(testing::JsonNumber(table, "fast_ms"), 0.0) << table;
  EXPECT_GT(testing::JsonNumber(table, "expected_registrations_per_candidate"), 1.0) << table;
}

TEST(BenchCandidateEvalTest, RefusesASizeThatIsNotWholeTracklinePairs) {
  const ProgramRun run = testing::RunProgram("bench_candidate_eval", "--poses=1000,150");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("'150'"), std::string::npos) << run.output;
}

TEST(BenchPlanningEventTest, PrintsEveryPlanningEvent) {
  const std::string scenario = testing::WriteScratchFile(
      "bench_planning_test_", "tiny.scenario",
      "base = basin-band\nname = tiny\nlength_u = 4\nlength_v = 1.2\niterations = 3\n"
      "threshold = 2e-5\n");
  const std::string json = testing::ScratchFile("bench_planning_test_", "planning_event.json");
  const ProgramRun run = testing::RunProgram(
      "bench_planning_event", "--scenario_file=" + scenario + " --budget_ms=0 --json=" + json);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("propagated"), std::string::npos) << run.output;
  const std::string table = testing::ReadFile(json);
  EXPECT_NE(table.find("\"events\": [{"), std::string::npos) << table;
  EXPECT_EQ(testing::JsonNumber(table, "budget_ms"), 0.0) << table;
  EXPECT_EQ(testing::JsonNumber(table, "iterations"), 3.0) << table;
}

TEST(BenchPlanningEventTest, RefusesAnUnknownScenario) {
  const ProgramRun run = testing::RunProgram("bench_planning_event", "--scenario=atlantis");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("atlantis"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace oasis
