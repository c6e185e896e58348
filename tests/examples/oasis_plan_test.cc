// The oasis_plan program end to end: a plan written as JSON, determinism for a seed and an
// iteration budget, and refused inputs (exit 1, the line or id named, nothing written).
//
// The survey is small (3 tracklines × 13 keyframes 0.5 m apart, as tests/testing/survey_fixture)
// and the budgets short, so that the whole file runs in a few seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "oasis/core/g2o_io.h"
#include "testing/program.h"

namespace oasis {
namespace {

constexpr int kTracklines = 3;
constexpr int kPerTrackline = 13;
constexpr double kSpacing = 0.5;
constexpr double kTracklineSpacing = 2.0;
constexpr double kDepth = -5.0;

using testing::FileExists;
using testing::ProgramRun;
using testing::ReadFile;

ProgramRun RunPlan(const std::string& arguments) {
  return testing::RunProgram("oasis_plan", arguments);
}

std::string ScratchFile(const std::string& name) {
  return testing::ScratchFile("oasis_plan_test_", name);
}

std::string WriteFile(const std::string& name, const std::string& contents) {
  return testing::WriteScratchFile("oasis_plan_test_", name, contents);
}

Pose3 TruePose(int index) {
  const int line = index / kPerTrackline;
  const int along = index % kPerTrackline;
  const bool forward = line % 2 == 0;
  const double yaw = forward ? 0.0 : M_PI;
  return Pose3(Eigen::Vector3d((forward ? along : kPerTrackline - 1 - along) * kSpacing,
                               line * kTracklineSpacing, kDepth),
               Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
}

// The survey at its true poses: odometry, and loop closures between keyframes of adjacent
// tracklines above each other. No FIX line: the program fixes the first vertex.
std::string SurveyGraph() {
  G2oGraph graph;
  const int n = kTracklines * kPerTrackline;
  for (int i = 0; i < n; ++i) graph.vertices.push_back({i, TruePose(i), 0});
  Vector6d odometry_sigma;
  odometry_sigma << 0.02, 0.02, 0.02, 0.005, 0.005, 0.005;
  const Matrix6d odometry = odometry_sigma.cwiseInverse().cwiseAbs2().asDiagonal();
  for (int i = 1; i < n; ++i) {
    graph.edges.push_back({i - 1, i, TruePose(i - 1).Inverse() * TruePose(i), odometry, 0});
  }
  for (int i = 0; i < n; i += 3) {
    for (int j = i + 1; j < n; ++j) {
      const bool next_line = j / kPerTrackline == i / kPerTrackline + 1;
      const double distance = (TruePose(i).translation - TruePose(j).translation).norm();
      if (next_line && distance < kTracklineSpacing + 1e-6) {
        graph.edges.push_back({i, j, TruePose(i).Inverse() * TruePose(j), 4.0 * odometry, 0});
      }
    }
  }
  const std::string path = ScratchFile("survey.g2o");
  EXPECT_TRUE(WriteG2oFile(path, graph).ok());
  return path;
}

// Salient (0.9) where x > 3.5, near the end of the survey; 0.1 elsewhere.
std::string SaliencyCsv() {
  std::ostringstream csv;
  csv << "node_id,saliency\n# keyframe saliency\n";
  for (int i = 0; i < kTracklines * kPerTrackline; ++i) {
    csv << i << "," << (TruePose(i).translation.x() > 3.5 ? 0.9 : 0.1) << "\n";
  }
  return WriteFile("saliency.csv", csv.str());
}

// From the last keyframe (6, 4) across to the next trackline, then back along it.
std::string LookaheadCsv() {
  return WriteFile("lookahead.csv",
                   "x,y,z\n6,4.5,-5\n6,5,-5\n6,5.5,-5\n6,6,-5\n"
                   "5.5,6,-5,0,0,1,0\n5,6,-5,0,0,1,0\n4.5,6,-5,0,0,1,0\n");
}

class OasisPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    graph_ = SurveyGraph();
    saliency_ = SaliencyCsv();
    lookahead_ = LookaheadCsv();
  }

  // The inputs and a small event: 10 iterations, revisits of at most 12 m.
  std::string Arguments(const std::string& json) const {
    return "--graph=" + graph_ + " --saliency=" + saliency_ + " --lookahead=" + lookahead_ +
           " --iterations=10 --budget_ms=0 --max_revisit_distance=12 --seed=3 --json=" + json;
  }

  std::string graph_, saliency_, lookahead_;
};

TEST_F(OasisPlanTest, WritesThePlanAsJson) {
  const std::string json_path = ScratchFile("plan.json");
  const ProgramRun run = RunPlan(Arguments(json_path));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("propagated"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("action "), std::string::npos) << run.output;
  const nlohmann::json json = testing::ParseJson(ReadFile(json_path));
  const nlohmann::json action = testing::JsonAt(json, "/action");
  EXPECT_TRUE(action == "explore" || action == "revisit") << action;
  EXPECT_EQ(testing::JsonAt(json, "/status"), "iterations done");
  EXPECT_EQ(testing::JsonNumber(json, "/stats/iterations"), 10.0);
  for (const char* key :
       {"/predicted_uncertainty", "/predicted_length_m", "/revisit_distance_m",
        "/explore_uncertainty", "/threshold", "/stats/candidates_propagated",
        "/stats/candidates_processed", "/stats/vertices", "/stats/edges", "/stats/total_seconds",
        "/stats/seconds_to_best"}) {
    EXPECT_GE(testing::JsonNumber(json, key), 0.0) << key;
  }
  EXPECT_TRUE(testing::JsonAt(json, "/revisit_path").is_array());
  // The selected path ends at the last look-ahead pose.
  const nlohmann::json path = testing::JsonAt(json, "/path");
  ASSERT_TRUE(path.is_array() && !path.empty()) << path;
  EXPECT_EQ(path.back(), nlohmann::json::array({4.5, 6, -5})) << path;
}

TEST_F(OasisPlanTest, SameSeedAndIterationsGiveTheSamePlan) {
  const std::string first_path = ScratchFile("first.json");
  const std::string second_path = ScratchFile("second.json");
  const ProgramRun first = RunPlan(Arguments(first_path));
  const ProgramRun second = RunPlan(Arguments(second_path));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_EQ(second.exit_code, 0) << second.output;
  nlohmann::json a = testing::ParseJson(ReadFile(first_path));
  nlohmann::json b = testing::ParseJson(ReadFile(second_path));
  ASSERT_FALSE(testing::JsonAt(a, "/path").empty()) << a;
  // Everything but the timings agrees.
  for (nlohmann::json* plan : {&a, &b}) {
    (*plan)["stats"].erase("total_seconds");
    (*plan)["stats"].erase("seconds_to_best");
  }
  EXPECT_EQ(a, b);
}

TEST_F(OasisPlanTest, TimeBudgetEndsTheEventAfterOptimizing) {
  const std::string json_path = ScratchFile("timed.json");
  const ProgramRun run =
      RunPlan("--graph=" + graph_ + " --saliency=" + saliency_ + " --lookahead=" + lookahead_ +
              " --budget_ms=300 --max_revisit_distance=12 --optimize --json=" + json_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("optimized: CONVERGENCE"), std::string::npos) << run.output;
  EXPECT_EQ(testing::JsonAt(testing::ParseJson(ReadFile(json_path)), "/status"), "timeout");
}

TEST_F(OasisPlanTest, RefusesABadSaliencyFileNamingTheLine) {
  struct Case {
    std::string contents;
    std::string expected;  // in the message
  };
  const Case cases[] = {
      {"node_id,saliency\n0,0.5\n1,nan\n", "line 3: node 1: saliency 'nan' is not in [0, 1]"},
      {"0,0.5\n# comment\n\n1,1.5\n", "line 4: node 1: saliency '1.5' is not in [0, 1]"},
      {"0,0.5\n99,0.5\n", "line 2: node 99 is not a vertex"},
      {"0,0.5\n1,0.2\n0,0.3\n", "line 3: node 0 is listed twice (first on line 1)"},
      {"0,abc\n", "line 1: node 0: saliency 'abc' is not a number"},
      {"0,0.5,1\n", "line 1: expected 'node_id,saliency'"},
      {"node_id,saliency\n", "no saliency values"},
  };
  for (const Case& bad : cases) {
    const std::string saliency = WriteFile("bad_saliency.csv", bad.contents);
    const std::string json_path = ScratchFile("bad_saliency.json");
    const ProgramRun run =
        RunPlan("--graph=" + graph_ + " --saliency=" + saliency + " --lookahead=" + lookahead_ +
                " --iterations=10 --json=" + json_path);
    EXPECT_EQ(run.exit_code, 1) << bad.contents << run.output;
    EXPECT_NE(run.output.find(bad.expected), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(saliency), std::string::npos) << run.output;
    EXPECT_FALSE(FileExists(json_path)) << bad.contents;
  }
}

TEST_F(OasisPlanTest, RefusesAnUnknownCurrentNode) {
  const std::string json_path = ScratchFile("unknown_current.json");
  const ProgramRun run = RunPlan(Arguments(json_path) + " --current=1234");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("--current"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("node 1234 is not a vertex"), std::string::npos) << run.output;
  EXPECT_FALSE(FileExists(json_path));
  const ProgramRun not_an_id = RunPlan(Arguments(json_path) + " --current=last");
  EXPECT_EQ(not_an_id.exit_code, 1) << not_an_id.output;
  EXPECT_NE(not_an_id.output.find("'last'"), std::string::npos) << not_an_id.output;
  EXPECT_FALSE(FileExists(json_path));
  // The first vertex anchors the gauge (no FIX line): it has no uncertainty to plan for.
  const ProgramRun fixed = RunPlan(Arguments(json_path) + " --current=0");
  EXPECT_EQ(fixed.exit_code, 1) << fixed.output;
  EXPECT_NE(fixed.output.find("node 0 is fixed"), std::string::npos) << fixed.output;
  EXPECT_FALSE(FileExists(json_path));
}

TEST_F(OasisPlanTest, RefusesAnEmptyOrMalformedLookahead) {
  const std::string json_path = ScratchFile("bad_lookahead.json");
  struct Case {
    std::string contents;
    std::string expected;
  };
  const Case cases[] = {
      {"x,y,z\n# nothing\n\n", "empty look-ahead"},
      {"", "empty look-ahead"},
      {"6,4.5,-5\n6,5\n", "line 2: expected x,y,z or x,y,z,qx,qy,qz,qw"},
      {"6,4.5,-5\n6,inf,-5\n", "line 2: field y: 'inf' is not a finite number"},
      {"6,4.5,-5,0,0,0.5,0.5\n", "line 1: quaternion"},
      {"6,4.5,-5\n6,4.5,-5\n", "line 2: look-ahead pose is within 1 mm of the one before it"},
      {"6,4,-5\n", "line 1: the first look-ahead pose is within 1 mm of the current pose"},
  };
  for (const Case& bad : cases) {
    const std::string lookahead = WriteFile("bad_lookahead.csv", bad.contents);
    const ProgramRun run =
        RunPlan("--graph=" + graph_ + " --saliency=" + saliency_ + " --lookahead=" + lookahead +
                " --iterations=10 --json=" + json_path);
    EXPECT_EQ(run.exit_code, 1) << bad.contents << run.output;
    EXPECT_NE(run.output.find(bad.expected), std::string::npos) << run.output;
    EXPECT_FALSE(FileExists(json_path)) << bad.contents;
  }
}

// Bool settings are gflags bools (--nofit_gp), and a seed takes the whole unsigned range.
TEST_F(OasisPlanTest, TakesBoolFlagsAndLargeSeeds) {
  const std::string json_path = ScratchFile("bool_flags.json");
  const ProgramRun run = RunPlan(Arguments(json_path) + " --nofit_gp --seed=4000000000");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("(fitted)"), std::string::npos) << run.output;
  EXPECT_TRUE(FileExists(json_path));
}

TEST_F(OasisPlanTest, RefusesAZeroBudget) {
  const std::string json_path = ScratchFile("zero_budget.json");
  const std::string inputs =
      "--graph=" + graph_ + " --saliency=" + saliency_ + " --lookahead=" + lookahead_;
  // (Without a budget flag the event has the settings' default, 1000 ms.)
  for (const std::string budget : {"--budget_ms=0", "--budget_ms=0 --iterations=0"}) {
    const ProgramRun run = RunPlan(inputs + " " + budget + " --json=" + json_path);
    EXPECT_EQ(run.exit_code, 1) << budget << run.output;
    EXPECT_NE(run.output.find("need a positive time or iteration budget"), std::string::npos)
        << run.output;
    EXPECT_FALSE(FileExists(json_path));
  }
  const ProgramRun negative = RunPlan(inputs + " --budget_ms=-5 --json=" + json_path);
  EXPECT_EQ(negative.exit_code, 1) << negative.output;
  EXPECT_NE(negative.output.find("budget_ms must be in [0, 1e9] (milliseconds), got -5"), std::string::npos)
      << negative.output;
}

TEST_F(OasisPlanTest, RefusesInvalidOptionsNamingThem) {
  const std::string json_path = ScratchFile("bad_option.json");
  struct Case {
    std::string flags;
    std::string expected;
  };
  const Case cases[] = {
      // Each flag is the setting's key, and the message names it.
      {"--alpha=2", "flags: RrgPlannerOptions.alpha must be in [0, 1], got 2"},
      {"--max_candidates_per_vertex=0", "max_candidates_per_vertex must be >= 1, got 0"},
      {"--near_radius=1 --max_edge_length=2", "near_radius must be >= max_edge_length, got 1"},
      {"--uncertainty_threshold=-1", "uncertainty_threshold must be positive, got -1"},
      {"--uncertainty_threshold=high", "'uncertainty_threshold': 'high' is not a finite number"},
      {"--odometry_sigma=0.1,0.1", "'odometry_sigma': expected 6 comma-separated numbers"},
      {"--registration_sigma=0.1,0,0.1", "registration_sigma[1] must be finite and > 0, got 0"},
      {"--camera=up", "'camera': camera must be down or forward, got 'up'"},
      {"--region=0,0,0,5", "region[2] must be finite and > 0 (a length), got 0"},
      {"--length_scale=-1", "length_scale must be finite and > 0, got -1"},
      {"--max_revisit_distance=0", "max_revisit_distance must be positive, got 0"},
      // The flags of earlier releases still set their setting.
      {"--beta=0", "max_candidates_per_vertex must be >= 1, got 0"},
      {"--threshold=-1", "uncertainty_threshold must be positive, got -1"},
      {"--beta=3 --max_candidates_per_vertex=3",
       "config keys 'beta' and 'max_candidates_per_vertex' name the same setting"},
      {"--budget_ms=1e13", "budget_ms must be in [0, 1e9] (milliseconds), got 1e+13"},
      {"--seed=-1", "'seed': '-1' is not an integer in [0, 4294967295]"},
  };
  for (const Case& bad : cases) {
    const ProgramRun run = RunPlan(Arguments(json_path) + " " + bad.flags);
    EXPECT_EQ(run.exit_code, 1) << bad.flags << run.output;
    EXPECT_NE(run.output.find(bad.expected), std::string::npos) << bad.flags << ": " << run.output;
    EXPECT_FALSE(FileExists(json_path)) << bad.flags;
  }
}

TEST_F(OasisPlanTest, RefusesMissingOrMalformedInputFiles) {
  const std::string json_path = ScratchFile("missing.json");
  const ProgramRun no_graph = RunPlan("--saliency=" + saliency_ + " --lookahead=" + lookahead_ +
                                      " --iterations=10 --json=" + json_path);
  EXPECT_EQ(no_graph.exit_code, 1) << no_graph.output;
  EXPECT_NE(no_graph.output.find("--graph is required"), std::string::npos) << no_graph.output;
  const ProgramRun missing =
      RunPlan("--graph=/nonexistent/graph.g2o --saliency=" + saliency_ + " --lookahead=" +
              lookahead_ + " --iterations=10 --json=" + json_path);
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/graph.g2o"), std::string::npos) << missing.output;
  const std::string bad_graph = WriteFile("bad.g2o",
                                          "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n"
                                          "VERTEX_SE3:QUAT 1 1 0 0 0 0 0 x\n");
  const ProgramRun malformed = RunPlan("--graph=" + bad_graph + " --saliency=" + saliency_ +
                                       " --lookahead=" + lookahead_ + " --iterations=10 --json=" +
                                       json_path);
  EXPECT_EQ(malformed.exit_code, 1) << malformed.output;
  EXPECT_NE(malformed.output.find("line 2"), std::string::npos) << malformed.output;
  EXPECT_FALSE(FileExists(json_path));
}

}  // namespace
}  // namespace oasis
