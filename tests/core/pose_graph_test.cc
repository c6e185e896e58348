#include "oasis/core/pose_graph.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "oasis/factors/depth_factor.h"
#include "oasis/factors/pose_prior_factor.h"
#include "oasis/factors/relative_pose_factor.h"
#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::RandomInformation;
using testing::RandomPose;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A chain of `n` nodes with noisy relative poses, a loop closure from the last to the first,
// and the first node fixed.
PoseGraph MakeLoop(int n, unsigned seed) {
  PoseGraph graph;
  std::vector<Pose3> truth;
  for (int i = 0; i < n; ++i) {
    truth.push_back(Pose3(Eigen::Vector3d(std::cos(0.5 * i), std::sin(0.5 * i), 0.1 * i),
                          Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * i, Eigen::Vector3d::UnitZ()))));
    EXPECT_TRUE(graph.AddNode(i, truth[i].Plus(0.05 * RandomPose(seed + i, 1.0).Minus(Pose3())))
                    .ok());
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const Pose3 noise = RandomPose(seed + 100 + i, 0.01);
    const Pose3 measured = truth[i].Inverse() * truth[j] * Pose3(noise.translation, Eigen::Quaterniond::Identity());
    EXPECT_TRUE(graph.AddRelativePose(i, j, measured, RandomInformation(seed + i, 6, 10, 100)).ok());
  }
  EXPECT_TRUE(graph.SetFixed(0).ok());
  return graph;
}

TEST(PoseGraphTest, RefusesDuplicateAndInvalidNodes) {
  PoseGraph graph;
  ASSERT_TRUE(graph.AddNode(7, Pose3()).ok());
  const Status duplicate = graph.AddNode(7, Pose3());
  EXPECT_EQ(duplicate.code(), StatusCode::kAlreadyExists);
  EXPECT_TRUE(Contains(duplicate.message(), "node 7")) << duplicate.message();
  Pose3 bad;
  bad.rotation.coeffs() << 0.0, 0.0, 0.0, 2.0;
  const Status not_unit = graph.AddNode(8, bad);
  EXPECT_EQ(not_unit.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(not_unit.message(), "node 8")) << not_unit.message();
  EXPECT_FALSE(graph.HasNode(8));
}

TEST(PoseGraphTest, RefusesFactorsOnMissingOrRepeatedNodes) {
  PoseGraph graph;
  ASSERT_TRUE(graph.AddNode(1, Pose3()).ok());
  auto missing = graph.AddRelativePose(1, 42, Pose3(), Matrix6d::Identity());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_TRUE(Contains(missing.status().message(), "node 42")) << missing.status().message();
  auto self = graph.AddRelativePose(1, 1, Pose3(), Matrix6d::Identity());
  EXPECT_EQ(self.status().code(), StatusCode::kInvalidArgument);
  auto factor = RelativePoseFactor::Create(Pose3(), Matrix6d::Identity());
  ASSERT_TRUE(factor.ok());
  auto wrong_count =
      graph.AddFactor(std::make_shared<RelativePoseFactor>(*factor), std::vector<NodeId>{1});
  EXPECT_EQ(wrong_count.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(graph.num_factors(), 0);
  EXPECT_EQ(graph.Estimate(99).status().code(), StatusCode::kNotFound);
  EXPECT_EQ(graph.SetFixed(99).code(), StatusCode::kNotFound);
}

TEST(PoseGraphTest, OptimizeNeedsNodesAndAGauge) {
  PoseGraph empty;
  EXPECT_EQ(empty.Optimize().status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(empty.TakeSnapshot().status().code(), StatusCode::kFailedPrecondition);

  PoseGraph graph;
  ASSERT_TRUE(graph.AddNode(0, Pose3()).ok());
  ASSERT_TRUE(graph.AddNode(1, Pose3()).ok());
  ASSERT_TRUE(graph.AddRelativePose(0, 1, RandomPose(3), Matrix6d::Identity()).ok());
  EXPECT_FALSE(graph.has_gauge());
  const auto no_gauge = graph.Optimize();
  EXPECT_EQ(no_gauge.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_TRUE(Contains(no_gauge.status().message(), "gauge")) << no_gauge.status().message();
  ASSERT_TRUE(graph.AddPrior(0, Pose3(), Matrix6d::Identity()).ok());
  EXPECT_TRUE(graph.has_gauge());
  EXPECT_TRUE(graph.Optimize().ok());
  SolveOptions bad_options;
  bad_options.max_iterations = 0;
  const auto invalid = graph.Optimize(bad_options);
  EXPECT_TRUE(Contains(invalid.status().message(), "max_iterations")) << invalid.status().message();
}

TEST(PoseGraphTest, OptimizationReachesAStationaryPointAndKeepsTheFixedNode) {
  PoseGraph graph = MakeLoop(12, 5);
  const Pose3 fixed_before = *graph.Estimate(0);
  const double cost_before = *graph.Cost();
  auto summary = graph.Optimize();
  ASSERT_TRUE(summary.ok()) << summary.status().ToString();
  EXPECT_TRUE(summary->usable);
  EXPECT_EQ(summary->termination, "CONVERGENCE");
  EXPECT_NEAR(summary->initial_cost, cost_before, 1e-9 * cost_before);
  EXPECT_NEAR(summary->final_cost, *graph.Cost(), 1e-9 * cost_before);
  EXPECT_LT(summary->final_cost, cost_before);
  EXPECT_EQ(graph.Estimate(0)->Minus(fixed_before).norm(), 0.0);

  // Stationarity: the gradient Σ Jᵀ r of the free nodes vanishes (relative to its start).
  auto snapshot = graph.TakeSnapshot();
  ASSERT_TRUE(snapshot.ok());
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(6 * graph.num_nodes());
  for (const auto& record : graph.factors()) {
    std::vector<Pose3> poses;
    for (NodeId id : record.nodes) poses.push_back(*graph.Estimate(id));
    const Eigen::VectorXd r = testing::Residual(*record.factor, poses);
    const auto J = testing::AnalyticJacobians(*record.factor, poses);
    for (size_t k = 0; k < record.nodes.size(); ++k) {
      gradient.segment<6>(6 * record.nodes[k]) += J[k].transpose() * r;
    }
  }
  EXPECT_LT(gradient.tail(6 * (graph.num_nodes() - 1)).lpNorm<Eigen::Infinity>(), 1e-5);
}

TEST(PoseGraphTest, ReoptimizationIsWarmStarted) {
  PoseGraph graph = MakeLoop(10, 11);
  ASSERT_TRUE(graph.Optimize().ok());
  const double optimum = *graph.Cost();
  const std::uint64_t revision = graph.revision();
  // A new node placed consistently adds no cost: the next solve starts at the previous optimum.
  const Pose3 step = RandomPose(4, 0.3);
  ASSERT_TRUE(graph.AddNode(10, *graph.Estimate(9) * step).ok());
  ASSERT_TRUE(graph.AddRelativePose(9, 10, step, Matrix6d::Identity()).ok());
  EXPECT_GT(graph.revision(), revision);
  auto summary = graph.Optimize();
  ASSERT_TRUE(summary.ok());
  EXPECT_NEAR(summary->initial_cost, optimum, 1e-9 * optimum);
  EXPECT_LE(summary->iterations, 2);
}

TEST(PoseGraphTest, SnapshotEqualsHandAssembledInformation) {
  // Mixed factors with non-diagonal information and a robust loss, away from the optimum.
  PoseGraph graph;
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(graph.AddNode(10 + i, RandomPose(i)).ok());
  ASSERT_TRUE(graph.AddRelativePose(10, 11, RandomPose(20, 0.5), RandomInformation(1, 6)).ok());
  ASSERT_TRUE(graph.AddRelativePose(11, 12, RandomPose(21, 0.5), RandomInformation(2, 6)).ok());
  ASSERT_TRUE(graph.AddRelativePose(12, 13, RandomPose(22, 0.5), RandomInformation(3, 6)).ok());
  ASSERT_TRUE(graph.AddRelativePose(13, 10, RandomPose(23, 0.5), RandomInformation(4, 6),
                                    RobustLoss::Huber(0.5)).ok());
  ASSERT_TRUE(graph.AddPrior(10, RandomPose(24), RandomInformation(5, 6)).ok());
  auto depth = DepthFactor::Create(-3.0, 4.0);
  ASSERT_TRUE(depth.ok()) << depth.status().ToString();
  ASSERT_TRUE(graph.AddFactor(std::make_shared<DepthFactor>(*depth), {12}).ok());
  ASSERT_TRUE(graph.SetMetadata(12, NodeMetadata{3.5, 0.25}).ok());

  auto snapshot = graph.TakeSnapshot();
  ASSERT_TRUE(snapshot.ok()) << snapshot.status().ToString();
  ASSERT_EQ((*snapshot)->num_nodes(), 4);
  EXPECT_TRUE((*snapshot)->has_gauge());
  EXPECT_EQ((*snapshot)->revision(), graph.revision());
  EXPECT_EQ((*snapshot)->metadata(2).local_saliency, 0.25);
  EXPECT_EQ((*snapshot)->mean(1).Minus(*graph.Estimate(11)).norm(), 0.0);

  // Reference: numeric Jacobians (central differences), weighted by the loss's ρ'(s).
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(24, 24);
  for (const auto& record : graph.factors()) {
    std::vector<Pose3> poses;
    std::vector<int> blocks;
    for (NodeId id : record.nodes) {
      poses.push_back(*graph.Estimate(id));
      blocks.push_back(static_cast<int>(id - 10));
    }
    const double weight = record.loss.Weight(testing::Residual(*record.factor, poses).squaredNorm());
    const auto J = testing::NumericJacobians(*record.factor, poses);
    for (size_t k = 0; k < J.size(); ++k)
      for (size_t l = 0; l < J.size(); ++l)
        expected.block<6, 6>(6 * blocks[k], 6 * blocks[l]) += weight * J[k].transpose() * J[l];
  }
  const Eigen::MatrixXd actual((*snapshot)->information());
  EXPECT_LT((actual - expected).norm(), 1e-6 * expected.norm());
  EXPECT_LT((actual - actual.transpose()).norm(), 1e-12 * expected.norm());
}

TEST(PoseGraphTest, SnapshotMarksFixedNodes) {
  PoseGraph graph = MakeLoop(5, 2);
  auto snapshot = graph.TakeSnapshot();
  ASSERT_TRUE(snapshot.ok());
  EXPECT_TRUE((*snapshot)->has_gauge());
  ASSERT_EQ((*snapshot)->fixed_node_indices().size(), 1u);
  EXPECT_EQ((*snapshot)->fixed_node_indices()[0], 0);
}

}  // namespace
}  // namespace oasis
