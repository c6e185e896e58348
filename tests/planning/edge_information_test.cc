#include "oasis/planning/edge_information.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <map>

#include "oasis/core/snapshot_builder.h"
#include "oasis/factors/attitude_factor.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/factors/depth_factor.h"
#include "oasis/factors/relative_pose_factor.h"
#include "oasis/planning/path_evaluator.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

using testing::MakeSurveyFixture;

struct EdgeCase {
  std::unique_ptr<testing::SurveyFixture> fixture;
  std::unique_ptr<CovarianceRecovery> covariance;
  std::unique_ptr<LinkProposer> proposer;
};

EdgeCase MakeEdgeCase() {
  EdgeCase edge_case;
  edge_case.fixture = MakeSurveyFixture();
  auto covariance = CovarianceRecovery::Create(edge_case.fixture->problem.snapshot);
  EXPECT_TRUE(covariance.ok());
  edge_case.covariance = std::make_unique<CovarianceRecovery>(std::move(covariance).value());
  auto proposer = LinkProposer::Create(&edge_case.fixture->problem, edge_case.covariance.get(), 2, 0.1);
  EXPECT_TRUE(proposer.ok());
  edge_case.proposer = std::make_unique<LinkProposer>(std::move(proposer).value());
  return edge_case;
}

// From the last keyframe toward the salient keyframes (x < 2.5 m) of the last trackline.
StatusOr<EdgeInformation> EdgeTowardTheSalientKeyframes(const EdgeCase& edge_case, double spacing) {
  const Pose3 tail = edge_case.fixture->keyframes.back();
  const Pose3 head(tail.translation + Eigen::Vector3d(-1.7, -0.6, 0.0), tail.rotation);
  return ComputeEdgeInformation(tail, head, spacing, edge_case.fixture->problem, *edge_case.proposer);
}

TEST(EdgeInformationTest, InterpolatesPosesAtMostSpacingApart) {
  const Pose3 tail(Eigen::Vector3d(0, 0, 0), Eigen::Quaterniond::Identity());
  const Pose3 head(Eigen::Vector3d(1.2, 0.5, 0),
                   Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ())));
  const std::vector<Pose3> poses = InterpolatePoses(tail, head, 0.5);
  ASSERT_EQ(poses.size(), 3u);  // 1.3 m in steps of ≤ 0.5 m
  EXPECT_EQ(poses.back().translation, head.translation);
  Pose3 previous = tail;
  for (const Pose3& pose : poses) {
    EXPECT_LE((pose.translation - previous.translation).norm(), 0.5 + 1e-12);
    previous = pose;
  }
}

TEST(EdgeInformationTest, RefusesDegenerateEdges) {
  EdgeCase edge_case = MakeEdgeCase();
  const Pose3 pose = edge_case.fixture->keyframes.back();
  EXPECT_EQ(ComputeEdgeInformation(pose, pose, 0.5, edge_case.fixture->problem, *edge_case.proposer)
                .status()
                .code(),
            StatusCode::kInvalidArgument);
}

// Λ_slam + Λ_edge must equal the snapshot of the graph with the edge's factors really added:
// odometry, depth and attitude on the virtual poses, registrations weighted by P_L.
TEST(EdgeInformationTest, EqualsTheSnapshotOfTheReallyExtendedGraph) {
  EdgeCase edge_case = MakeEdgeCase();
  const PlanningProblem& problem = edge_case.fixture->problem;
  const Pose3 tail = edge_case.fixture->keyframes.back();
  // Virtual poses 0.25 m apart while the odometry information is per 0.5 m: the scaling counts.
  auto edge = EdgeTowardTheSalientKeyframes(edge_case, 0.25);
  ASSERT_TRUE(edge.ok()) << edge.status().ToString();
  ASSERT_EQ(edge->num_poses(), 8);
  EXPECT_GT(edge->links.size(), 0u);
  EXPECT_GT(edge->expected_registrations(), 0.0);

  auto evaluator = ReferencePathEvaluator::Create(problem.snapshot, problem.current_node,
                                                  UtilityCriterion::kDeterminant);
  ASSERT_TRUE(evaluator.ok());
  const Eigen::MatrixXd planned(evaluator->PathInformation({&*edge}));

  PoseGraph& graph = edge_case.fixture->graph;
  const NodeId first_virtual = graph.num_nodes();
  for (int k = 0; k < edge->num_poses(); ++k) {
    ASSERT_TRUE(graph.AddNode(first_virtual + k, edge->poses[k]).ok());
    const NodeId previous = k == 0 ? problem.current_node : first_virtual + k - 1;
    const Pose3& from = k == 0 ? tail : edge->poses[k - 1];
    const double step = (edge->poses[k].translation - from.translation).norm();
    ASSERT_TRUE(graph.AddRelativePose(previous, first_virtual + k, from.Inverse() * edge->poses[k],
                                      problem.odometry_information *
                                          (problem.odometry_step_length / step))
                    .ok());
    auto depth = DepthFactor::Create(edge->poses[k].translation.z(), problem.depth_information);
    auto attitude = AttitudeFactor::Create(0.0, 0.0, problem.attitude_information);
    ASSERT_TRUE(graph.AddFactor(std::make_shared<DepthFactor>(*depth), {first_virtual + k}).ok());
    ASSERT_TRUE(graph.AddFactor(std::make_shared<AttitudeFactor>(*attitude), {first_virtual + k}).ok());
  }
  for (const ExpectedLink& link : edge->links) {
    const Pose3& target = problem.snapshot->mean(link.link.target_index);
    const Pose3& pose = edge->poses[link.edge_pose - 1];
    auto measured = CameraRegistrationFactor::Predict(target, pose, problem.T_v_c);
    ASSERT_TRUE(measured.ok());
    auto factor = CameraRegistrationFactor::Create(
        *measured, link.link.probability * problem.registration_information, problem.T_v_c);
    ASSERT_TRUE(factor.ok());
    ASSERT_TRUE(graph
                    .AddFactor(std::make_shared<CameraRegistrationFactor>(*factor),
                               {problem.snapshot->node_id(link.link.target_index),
                                first_virtual + link.edge_pose - 1})
                    .ok());
  }
  auto extended = graph.TakeSnapshot();
  ASSERT_TRUE(extended.ok());
  const Eigen::MatrixXd really((*extended)->information());
  ASSERT_EQ(really.rows(), planned.rows());
  EXPECT_LT((really - planned).norm(), 1e-9 * really.norm());
}

// The robot registers keyframes, Δd apart: a pose standing for a step of s < Δd expects s/Δd of a
// keyframe's registrations, so cutting an edge finer expects no more registrations per metre.
TEST(EdgeInformationTest, ShorterStepsThanTheKeyframeSpacingShareTheirRegistrations) {
  EdgeCase edge_case = MakeEdgeCase();
  const PlanningProblem& problem = edge_case.fixture->problem;
  ASSERT_DOUBLE_EQ(problem.odometry_step_length, 0.5);
  for (const double spacing : {0.25, 0.5, 1.0}) {
    auto edge = EdgeTowardTheSalientKeyframes(edge_case, spacing);
    ASSERT_TRUE(edge.ok()) << edge.status().ToString();
    const double step = edge->length / edge->num_poses();
    const double share = std::min(1.0, step / problem.odometry_step_length);
    double expected = 0.0;
    size_t next = 0;
    for (int k = 1; k <= edge->num_poses(); ++k) {
      double faint = 0.0;
      auto proposed = edge_case.proposer->Propose(edge->poses[k - 1], &faint);
      ASSERT_TRUE(proposed.ok());
      expected += share * faint;
      for (const ProposedLink& link : *proposed) {
        ASSERT_LT(next, edge->links.size());
        EXPECT_EQ(edge->links[next].edge_pose, k);
        EXPECT_EQ(edge->links[next].link.target_index, link.target_index);
        EXPECT_NEAR(edge->links[next].link.probability, share * link.probability, 1e-15);
        expected += share * link.probability;
        ++next;
      }
    }
    EXPECT_EQ(next, edge->links.size()) << "spacing " << spacing;
    EXPECT_GT(expected, 0.0);
    EXPECT_NEAR(edge->expected_registrations(), expected, 1e-12) << "spacing " << spacing;
  }
}

// The per-pose covariance form (EdgeStep) must carry exactly the summed blocks' information:
// the odometry's [[FᵀQ⁻¹F, −FᵀQ⁻¹], [−Q⁻¹F, Q⁻¹]] on (x_{k−1}, x_k) plus Ω = V Vᵀ on
// [x_k, targets], summed over the steps, gives every block back.
TEST(EdgeInformationTest, StepsCarryTheBlocksInformation) {
  EdgeCase edge_case = MakeEdgeCase();
  auto edge = EdgeTowardTheSalientKeyframes(edge_case, 0.25);
  ASSERT_TRUE(edge.ok()) << edge.status().ToString();
  ASSERT_EQ(edge->steps.size(), edge->poses.size());
  int registrations = 0;
  std::map<std::pair<PoseReference, PoseReference>, Matrix6d> from_steps;
  auto add = [&](PoseReference a, PoseReference b, const Matrix6d& block) {
    if (b < a) return;  // the blocks keep (a, b) with a ≤ b
    auto [it, inserted] = from_steps.try_emplace({a, b}, Matrix6d::Zero());
    it->second += block;
  };
  for (int k = 1; k <= edge->num_poses(); ++k) {
    const EdgeStep& step = edge->steps[k - 1];
    const Matrix6d D = step.process_covariance.inverse();
    const Matrix6d& F = step.transition;
    const PoseReference previous = PoseReference::EdgePose(k - 1);
    const PoseReference here = PoseReference::EdgePose(k);
    add(previous, previous, F.transpose() * D * F);
    add(previous, here, -F.transpose() * D);
    add(here, here, D);
    const Eigen::MatrixXd omega = step.measurement_root * step.measurement_root.transpose();
    ASSERT_EQ(omega.rows(), 6 * (1 + static_cast<int>(step.registration_targets.size())));
    add(here, here, omega.topLeftCorner<6, 6>());
    for (size_t j = 0; j < step.registration_targets.size(); ++j) {
      const PoseReference target = PoseReference::Keyframe(step.registration_targets[j]);
      const int at = 6 * (1 + static_cast<int>(j));
      add(target, target, omega.block<6, 6>(at, at));
      add(target, here, omega.block<6, 6>(at, 0));
      ++registrations;
    }
  }
  EXPECT_EQ(registrations, static_cast<int>(edge->links.size()));
  EXPECT_GT(registrations, 0);
  ASSERT_EQ(from_steps.size(), edge->blocks.size());
  for (const InformationBlock& block : edge->blocks) {
    const auto it = from_steps.find({block.row, block.col});
    ASSERT_NE(it, from_steps.end());
    EXPECT_LT((it->second - block.block).norm(), 1e-9 * std::max(1.0, block.block.norm()))
        << "block (" << block.row.index << ", " << block.col.index << ")";
  }
}

TEST(PathEvaluatorTest, ReferenceEqualsTheDenseInverse) {
  EdgeCase edge_case = MakeEdgeCase();
  const PlanningProblem& problem = edge_case.fixture->problem;
  const Pose3 tail = edge_case.fixture->keyframes.back();
  const Pose3 middle(tail.translation + Eigen::Vector3d(-1.7, -0.6, 0.0), tail.rotation);
  auto first = ComputeEdgeInformation(tail, middle, 0.5, problem, *edge_case.proposer);
  auto second = ComputeEdgeInformation(middle, tail, 0.5, problem, *edge_case.proposer);
  ASSERT_TRUE(first.ok() && second.ok());
  auto evaluator = ReferencePathEvaluator::Create(problem.snapshot, problem.current_node,
                                                  UtilityCriterion::kDeterminant);
  ASSERT_TRUE(evaluator.ok());
  const std::vector<const EdgeInformation*> path = {&*first, &*second};
  auto evaluated = evaluator->Evaluate(path);
  ASSERT_TRUE(evaluated.ok()) << evaluated.status().ToString();
  const Eigen::MatrixXd information(evaluator->PathInformation(path));
  const Eigen::MatrixXd covariance = information.ldlt().solve(
      Eigen::MatrixXd::Identity(information.rows(), information.cols()));
  const Matrix6d expected = covariance.bottomRightCorner<6, 6>();
  EXPECT_LT((evaluated->covariance - expected).norm(), 1e-9 * expected.norm());
  EXPECT_NEAR(evaluated->uncertainty, std::pow(expected.determinant(), 1.0 / 6.0),
              1e-9 * evaluated->uncertainty);
}

TEST(PathEvaluatorTest, UtilityCriteria) {
  Vector6d diagonal;
  diagonal << 1, 2, 4, 8, 16, 32;
  const Matrix6d covariance = diagonal.asDiagonal();
  EXPECT_NEAR(Utility(covariance, UtilityCriterion::kDeterminant), std::pow(32768.0, 1.0 / 6.0),
              1e-12);
  EXPECT_NEAR(Utility(covariance, UtilityCriterion::kTrace), 63.0 / 6.0, 1e-12);
  EXPECT_TRUE(std::isnan(Utility(-covariance, UtilityCriterion::kDeterminant)));
}

TEST(PathEvaluatorTest, RefusesSnapshotsWithoutGaugeAndUnknownNodes) {
  SnapshotBuilder builder;
  ASSERT_TRUE(builder.AddNode(1, Pose3()).ok());
  ASSERT_TRUE(builder.AddInformationBlock(1, 1, Matrix6d::Identity()).ok());
  auto snapshot = builder.Build();
  ASSERT_TRUE(snapshot.ok());
  EXPECT_EQ(ReferencePathEvaluator::Create(*snapshot, 1, UtilityCriterion::kDeterminant)
                .status()
                .code(),
            StatusCode::kFailedPrecondition);
  builder.set_has_gauge(true);
  auto gauged = builder.Build();
  ASSERT_TRUE(gauged.ok());
  EXPECT_EQ(ReferencePathEvaluator::Create(*gauged, 99, UtilityCriterion::kDeterminant)
                .status()
                .code(),
            StatusCode::kNotFound);
}

}  // namespace
}  // namespace oasis
