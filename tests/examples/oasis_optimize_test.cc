// The oasis_optimize program end to end: exit codes, messages and that a refused input writes
// nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "testing/program.h"
#include "testing/shared_data.h"

namespace oasis {
namespace {

using testing::FileExists;
using testing::JsonNumber;
using testing::ProgramRun;

ProgramRun RunOptimize(const std::string& arguments) {
  return testing::RunProgram("oasis_optimize", arguments);
}

std::string ScratchFile(const std::string& name) {
  return testing::ScratchFile("oasis_optimize_test_", name);
}

std::string WriteFile(const std::string& name, const std::string& contents) {
  return testing::WriteScratchFile("oasis_optimize_test_", name, contents);
}

TEST(OasisOptimizeTest, RefusesAMalformedFileWithTheLineAndWritesNothing) {
  const std::string input = WriteFile("bad.g2o",
                                      "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n"
                                      "VERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n"
                                      "EDGE_SE3:QUAT 0 1 1 0 0 0 0 0 1 1 0 0 0 0 0 1 0 0 0\n");
  const std::string output = ScratchFile("bad_out.g2o");
  const std::string json = ScratchFile("bad_out.json");
  const ProgramRun run = RunOptimize("--input=" + input + " --output=" + output + " --json=" + json);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("line 3"), std::string::npos) << run.output;
  EXPECT_FALSE(FileExists(output));
  EXPECT_FALSE(FileExists(json));
}

TEST(OasisOptimizeTest, RefusesMissingInputAndUnknownOptions) {
  EXPECT_EQ(RunOptimize("").exit_code, 1);
  const ProgramRun missing = RunOptimize("--input=/nonexistent/graph.g2o");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("/nonexistent/graph.g2o"), std::string::npos) << missing.output;
  const ProgramRun bad_init = RunOptimize("--input=x.g2o --init=magic");
  EXPECT_EQ(bad_init.exit_code, 1);
  EXPECT_NE(bad_init.output.find("magic"), std::string::npos) << bad_init.output;
}

TEST(OasisOptimizeTest, OptimizesAndWritesEveryOutput) {
  OASIS_REQUIRE_SHARED_FILE(input, "posegraphs/tinyGrid3D.g2o");
  const std::string output = ScratchFile("tiny_out.g2o");
  const std::string tum = ScratchFile("tiny_out.txt");
  const std::string json = ScratchFile("tiny_out.json");
  const ProgramRun run = RunOptimize("--input=" + input + " --output=" + output + " --tum=" + tum +
                              " --json=" + json);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("CONVERGENCE"), std::string::npos) << run.output;
  ASSERT_TRUE(FileExists(output));
  ASSERT_TRUE(FileExists(tum));
  std::stringstream summary;
  summary << std::ifstream(json).rdbuf();
  const nlohmann::json first = testing::ParseJson(summary.str());
  EXPECT_EQ(JsonNumber(first, "/num_nodes"), 9.0);
  EXPECT_EQ(JsonNumber(first, "/num_edges"), 11.0);
  EXPECT_EQ(testing::JsonAt(first, "/termination"), "CONVERGENCE");
  EXPECT_GT(JsonNumber(first, "/iterations"), 0.0);
  for (const char* key : {"/initial_cost", "/solve_seconds", "/total_seconds"}) {
    EXPECT_GE(JsonNumber(first, key), 0.0) << key;
  }
  // The optimized graph reads back at the optimum: it starts where the first run ended.
  const double optimum = JsonNumber(first, "/final_cost");
  const ProgramRun again = RunOptimize("--input=" + output + " --init=odometry --json=" + json);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::stringstream second;
  second << std::ifstream(json).rdbuf();
  const nlohmann::json again_json = testing::ParseJson(second.str());
  EXPECT_NEAR(JsonNumber(again_json, "/initial_cost"), optimum, 1e-9 * optimum);
  EXPECT_NEAR(JsonNumber(again_json, "/final_cost"), optimum, 1e-9 * optimum);
}

TEST(OasisOptimizeTest, CubicleNeedsExplicitRepair) {
  OASIS_REQUIRE_SHARED_FILE(input, "posegraphs/cubicle.g2o");
  const std::string output = ScratchFile("cubicle_out.g2o");
  const ProgramRun strict = RunOptimize("--input=" + input + " --output=" + output);
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  EXPECT_NE(strict.output.find("5021"), std::string::npos) << strict.output;
  // The message names the file once (not once per layer that passed it on).
  const size_t first = strict.output.find(input);
  ASSERT_NE(first, std::string::npos) << strict.output;
  EXPECT_EQ(strict.output.find(input, first + 1), std::string::npos) << strict.output;
  EXPECT_NE(strict.output.find("line "), std::string::npos) << strict.output;
  EXPECT_FALSE(FileExists(output));
  const ProgramRun repaired =
      RunOptimize("--input=" + input + " --information=repair --max_iterations=3 --output=" + output);
  EXPECT_EQ(repaired.exit_code, 0) << repaired.output;
  EXPECT_NE(repaired.output.find("repaired 5021"), std::string::npos) << repaired.output;
  EXPECT_TRUE(FileExists(output));
}

}  // namespace
}  // namespace oasis
