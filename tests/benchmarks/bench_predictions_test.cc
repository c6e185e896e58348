// bench_predictions as a program: a tiny survey prints and writes its prediction figures, and a
// bad flag is refused naming it.
#include <gtest/gtest.h>

#include <string>

#include "testing/program.h"

namespace oasis {
namespace {

using testing::ProgramRun;

TEST(BenchPredictionsTest, WritesThePooledFigures) {
  const std::string scenario = testing::WriteScratchFile(
      "bench_predictions_test_", "tiny.scenario",
      "base = basin-band\nname = tiny\nlength_u = 4\nlength_v = 1.8\nuncertainty_threshold = 2e-5\n");
  const std::string json = testing::ScratchFile("bench_predictions_test_", "figures.json");
  const ProgramRun run = testing::RunProgram(
      "bench_predictions", "--scenario_file=" + scenario + " --seeds=1,2 --iterations=3 --jobs=1 --json=" + json);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("reliability (all attempts, all seeds)"), std::string::npos) << run.output;
  const nlohmann::json figures = testing::ParseJson(testing::ReadFile(json));
  EXPECT_EQ(testing::JsonNumber(figures, "/iterations"), 3.0);
  EXPECT_GT(testing::JsonNumber(figures, "/events"), 0.0);
  EXPECT_GE(testing::JsonNumber(figures, "/expected_registrations"), 0.0);
  EXPECT_GT(testing::JsonNumber(figures, "/wall_seconds"), 0.0);
  const double chance = testing::JsonNumber(figures, "/calibrated_chance_within_tolerance");
  EXPECT_GE(chance, 0.0);
  EXPECT_LE(chance, 1.0);
  EXPECT_NE(run.output.find("calibrated predictions would leave every one of those bins within 0.10"),
            std::string::npos) << run.output;
}

TEST(BenchPredictionsTest, RefusesBadSeeds) {
  const ProgramRun run = testing::RunProgram("bench_predictions", "--seeds=1,x");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("x"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace oasis
