#include "oasis/core/initialization.h"

#include <gtest/gtest.h>

#include "oasis/core/g2o_io.h"
#include "oasis/core/g2o_pose_graph.h"
#include "testing/numeric_jacobian.h"
#include "testing/shared_data.h"

namespace oasis {
namespace {

using testing::RandomPose;

// n random poses, noise-free relative measurements on a chain plus random chords, node 0 fixed,
// every estimate reset to the identity (far from the truth).
struct ExactGraph {
  PoseGraph graph;
  std::vector<Pose3> truth;
};

ExactGraph MakeExactGraph(int n) {
  ExactGraph result;
  for (int i = 0; i < n; ++i) {
    result.truth.push_back(RandomPose(300 + i, 5.0));
    EXPECT_TRUE(result.graph.AddNode(i, i == 0 ? result.truth[0] : Pose3()).ok());
  }
  auto link = [&](int a, int b) {
    EXPECT_TRUE(result.graph
                    .AddRelativePose(a, b, result.truth[a].Inverse() * result.truth[b],
                                     testing::RandomInformation(a * n + b, 6, 1.0, 50.0))
                    .ok());
  };
  for (int i = 0; i + 1 < n; ++i) link(i, i + 1);
  for (int i = 0; i + 3 < n; i += 2) link(i + 3, i);
  EXPECT_TRUE(result.graph.SetFixed(0).ok());
  return result;
}

double MaxError(const PoseGraph& graph, const std::vector<Pose3>& truth) {
  double error = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    error = std::max(error, graph.Estimate(static_cast<NodeId>(i))->Minus(truth[i]).norm());
  }
  return error;
}

TEST(InitializationTest, ChordalRecoversNoiseFreeGraphsExactly) {
  ExactGraph exact = MakeExactGraph(15);
  auto report = Initialize(InitializationMethod::kChordal, &exact.graph);
  ASSERT_TRUE(report.ok()) << report.status().ToString();
  EXPECT_EQ(report->gauge_node, 0);
  EXPECT_EQ(report->initialized_nodes, 14);
  EXPECT_LT(MaxError(exact.graph, exact.truth), 1e-9);
}

TEST(InitializationTest, SpanningTreeChainsMeasurementsExactly) {
  ExactGraph exact = MakeExactGraph(10);
  ASSERT_TRUE(Initialize(InitializationMethod::kSpanningTree, &exact.graph).ok());
  EXPECT_LT(MaxError(exact.graph, exact.truth), 1e-9);
}

TEST(InitializationTest, AsGivenKeepsTheEstimate) {
  ExactGraph exact = MakeExactGraph(6);
  ASSERT_TRUE(Initialize(InitializationMethod::kAsGiven, &exact.graph).ok());
  EXPECT_EQ(exact.graph.Estimate(3)->Minus(Pose3()).norm(), 0.0);
}

TEST(InitializationTest, UnconnectedNodesKeepTheirEstimate) {
  ExactGraph exact = MakeExactGraph(6);
  const Pose3 lonely = RandomPose(9);
  ASSERT_TRUE(exact.graph.AddNode(100, lonely).ok());
  auto report = Initialize(InitializationMethod::kChordal, &exact.graph);
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report->unconnected_nodes, 1);
  EXPECT_EQ(exact.graph.Estimate(100)->Minus(lonely).norm(), 0.0);
}

TEST(InitializationTest, ParsesMethodNames) {
  EXPECT_EQ(*ParseInitializationMethod("chordal"), InitializationMethod::kChordal);
  EXPECT_EQ(*ParseInitializationMethod("odometry"), InitializationMethod::kAsGiven);
  const auto bad = ParseInitializationMethod("magic");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("magic"), std::string::npos);
}

// Optimizes a shared dataset from the file's guess and from chordal; both reach the same optimum.
void ExpectSameOptimum(const std::string& path, double relative_tolerance) {
  auto g2o = ReadG2oFile(path);
  ASSERT_TRUE(g2o.ok()) << g2o.status().ToString();
  double costs[2];
  int k = 0;
  for (InitializationMethod method :
       {InitializationMethod::kAsGiven, InitializationMethod::kChordal}) {
    auto graph = PoseGraphFromG2o(*g2o);
    ASSERT_TRUE(graph.ok()) << graph.status().ToString();
    ASSERT_TRUE(Initialize(method, &graph.value()).ok());
    auto summary = graph->Optimize();
    ASSERT_TRUE(summary.ok());
    EXPECT_EQ(summary->termination, "CONVERGENCE");
    EXPECT_LT(summary->final_cost, summary->initial_cost);
    costs[k++] = summary->final_cost;
  }
  EXPECT_NEAR(costs[0], costs[1], relative_tolerance * costs[0]);
}

TEST(InitializationTest, TinyGrid3DReachesTheSameOptimumFromBothStarts) {
  OASIS_REQUIRE_SHARED_FILE(path, "posegraphs/tinyGrid3D.g2o");
  ExpectSameOptimum(path, 1e-6);
}

TEST(InitializationTest, SmallGrid3DReachesTheSameOptimumFromBothStarts) {
  OASIS_REQUIRE_SHARED_FILE(path, "posegraphs/smallGrid3D.g2o");
  ExpectSameOptimum(path, 1e-6);
}

}  // namespace
}  // namespace oasis
