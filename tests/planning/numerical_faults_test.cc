// Numerical faults reach the planner as a clear status, never as NaN in a plan: a snapshot that is
// singular (a keyframe nothing constrains), a saliency GP trained on duplicate points, and a
// registration without a baseline (a pure rotation).
#include <gtest/gtest.h>

#include <cmath>

#include "oasis/planning/reduced_path_evaluator.h"
#include "oasis/planning/rrg_planner.h"
#include "oasis/planning/saliency_gp.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

RrgPlannerOptions SmallEvent() {
  RrgPlannerOptions options;
  options.max_revisit_distance = 12.0;
  options.max_edge_length = 1.5;
  options.near_radius = 1.6;
  return options;
}

TEST(NumericalFaultsTest, ASingularSnapshotIsRefusedNamingTheNode) {
  auto fixture = testing::MakeSurveyFixture();
  const NodeId lonely = 1000;
  ASSERT_TRUE(fixture->graph
                  .AddNode(lonely, Pose3(Eigen::Vector3d(1.0, 1.0, -5.0), Eigen::Quaterniond::Identity()))
                  .ok());
  auto snapshot = fixture->graph.TakeSnapshot();
  ASSERT_TRUE(snapshot.ok());
  fixture->problem.snapshot = *snapshot;
  RrgPlanner planner(SmallEvent());
  const Status setup = planner.Setup(fixture->problem);
  EXPECT_EQ(setup.code(), StatusCode::kNumericalFailure) << setup.ToString();
  EXPECT_NE(setup.message().find("node 1000"), std::string::npos) << setup.ToString();
  EXPECT_FALSE(planner.is_set_up());
  EXPECT_EQ(planner.Solve(TerminationCondition::Iterations(5)).status().code(),
            StatusCode::kFailedPrecondition);  // no plan from a refused event
}

TEST(NumericalFaultsTest, DuplicateGpTrainingPointsStillGiveAFinitePlan) {
  auto fixture = testing::MakeSurveyFixture();
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> saliency;
  for (int copy = 0; copy < 3; ++copy) {  // every keyframe three times, with different values
    for (size_t k = 0; k < fixture->keyframes.size(); ++k) {
      positions.push_back(fixture->keyframes[k].translation);
      saliency.push_back(std::clamp(fixture->saliency[k] + 0.05 * (copy - 1), 0.0, 1.0));
    }
  }
  SaliencyGpOptions options;
  options.keyframe_spacing = 0.5;
  options.trackline_spacing = 2.0;
  auto gp = SaliencyGp::Create(options);
  ASSERT_TRUE(gp.ok());
  ASSERT_TRUE(gp->Train(positions, saliency).ok());
  fixture->problem.saliency = std::make_shared<SaliencyGp>(std::move(gp).value());
  RrgPlanner planner(SmallEvent());
  ASSERT_TRUE(planner.Setup(fixture->problem).ok());
  auto result = planner.Solve(TerminationCondition::Iterations(20));
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_TRUE(std::isfinite(result->predicted_uncertainty) && result->predicted_uncertainty > 0.0);
  EXPECT_TRUE(std::isfinite(result->predicted_cost));
  EXPECT_TRUE(std::isfinite(result->expected_registrations));
}

// A virtual pose at a keyframe's very position, only turned, has no baseline to measure: no
// registration with that keyframe is expected there, and the path's uncertainty stays exact.
TEST(NumericalFaultsTest, APureRotationProposesNoRegistration) {
  auto fixture = testing::MakeSurveyFixture();
  const PlanningProblem& problem = fixture->problem;
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  ASSERT_TRUE(covariance.ok());
  auto proposer = LinkProposer::Create(&problem, &*covariance, 2, 0.0);
  ASSERT_TRUE(proposer.ok());
  const int target = 2;  // a salient keyframe
  const Pose3& keyframe = problem.snapshot->mean(target);
  const Pose3 turned(keyframe.translation,
                     Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ())));
  auto links = proposer->Propose(turned);
  ASSERT_TRUE(links.ok()) << links.status().ToString();
  for (const ProposedLink& link : *links) EXPECT_NE(link.target_index, target);

  const Pose3 current = problem.snapshot->mean(*problem.snapshot->IndexOf(problem.current_node));
  auto edge = ComputeEdgeInformation(current, turned, 0.5, problem, *proposer);
  ASSERT_TRUE(edge.ok()) << edge.status().ToString();
  for (const InformationBlock& block : edge->blocks) EXPECT_TRUE(block.block.allFinite());
  auto reduced = ReducedPathEvaluator::Create(&*covariance, problem.current_node,
                                              UtilityCriterion::kDeterminant);
  auto reference = ReferencePathEvaluator::Create(problem.snapshot, problem.current_node,
                                                  UtilityCriterion::kDeterminant);
  ASSERT_TRUE(reduced.ok() && reference.ok());
  auto fast = reduced->Evaluate({&*edge});
  auto exact = reference->Evaluate({&*edge});
  ASSERT_TRUE(fast.ok() && exact.ok());
  EXPECT_TRUE(std::isfinite(fast->uncertainty));
  EXPECT_NEAR(fast->uncertainty, exact->uncertainty, 1e-9 * exact->uncertainty);
}

}  // namespace
}  // namespace oasis
