#include "oasis/planning/reduced_path_evaluator.h"

#include <gtest/gtest.h>

#include <random>

#include "testing/survey_fixture.h"

namespace oasis {
namespace {

// Random walks over a few edges near the salient keyframes must give the same terminating
// covariance as the reference evaluator's whole-map factorization.
class ReducedPathEvaluatorTest : public ::testing::TestWithParam<bool> {};

// With GetParam(), the salient keyframes are fixed (their rows leave the reduced state).
TEST_P(ReducedPathEvaluatorTest, EqualsTheReferenceEvaluator) {
  auto fixture = testing::MakeSurveyFixture();
  if (GetParam()) {
    for (int i = 0; i < static_cast<int>(fixture->keyframes.size()) - 1; ++i) {
      if (fixture->saliency[i] > 0.5) {
        ASSERT_TRUE(fixture->graph.SetFixed(i).ok());
      }
    }
    auto snapshot = fixture->graph.TakeSnapshot();
    ASSERT_TRUE(snapshot.ok());
    fixture->problem.snapshot = *snapshot;
  }
  const PlanningProblem& problem = fixture->problem;
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  ASSERT_TRUE(covariance.ok());
  auto proposer = LinkProposer::Create(&problem, &*covariance, 2, 0.1);
  ASSERT_TRUE(proposer.ok());
  auto reduced = ReducedPathEvaluator::Create(&*covariance, problem.current_node,
                                              UtilityCriterion::kDeterminant);
  ASSERT_TRUE(reduced.ok()) << reduced.status().ToString();
  auto reference = ReferencePathEvaluator::Create(problem.snapshot, problem.current_node,
                                                  UtilityCriterion::kDeterminant);
  ASSERT_TRUE(reference.ok());

  std::mt19937 rng(4);
  std::uniform_real_distribution<double> step(-1.5, 1.5);
  double max_relative_error = 0.0;
  int links = 0;
  for (int walk = 0; walk < 6; ++walk) {
    std::vector<EdgeInformation> edges;
    Pose3 from = problem.snapshot->mean(*problem.snapshot->IndexOf(problem.current_node));
    for (int e = 0; e < 4; ++e) {
      Pose3 to(from.translation + Eigen::Vector3d(step(rng) - 0.5, step(rng) - 0.3, 0.0),
               from.rotation);
      auto edge = ComputeEdgeInformation(from, to, 0.5, problem, *proposer);
      ASSERT_TRUE(edge.ok()) << edge.status().ToString();
      links += static_cast<int>(edge->links.size());
      edges.push_back(std::move(edge).value());
      from = to;
    }
    std::shared_ptr<const ReducedPathState> state = reduced->Root();
    std::vector<const EdgeInformation*> path;
    for (int e = 0; e <= static_cast<int>(edges.size()); ++e) {
      auto fast = reduced->Uncertainty(*state);
      auto exact = reference->Evaluate(path);
      ASSERT_TRUE(fast.ok() && exact.ok()) << fast.status().ToString();
      const double error = (fast->covariance - exact->covariance).norm() / exact->covariance.norm();
      max_relative_error = std::max(max_relative_error, error);
      EXPECT_NEAR(fast->uncertainty, exact->uncertainty, 1e-9 * exact->uncertainty);
      if (e == static_cast<int>(edges.size())) break;
      auto extended = reduced->Extend(*state, edges[e]);
      ASSERT_TRUE(extended.ok()) << extended.status().ToString();
      state = *extended;
      path.push_back(&edges[e]);
    }
  }
  EXPECT_LT(max_relative_error, 1e-9);
  EXPECT_GT(links, 10);  // the walks do register with keyframes
}

INSTANTIATE_TEST_SUITE_P(FreeAndFixedTargets, ReducedPathEvaluatorTest, ::testing::Bool());

TEST(ReducedPathEvaluatorRefusalTest, RefusesAFixedCurrentNode) {
  auto fixture = testing::MakeSurveyFixture();
  ASSERT_TRUE(fixture->graph.SetFixed(5).ok());
  auto snapshot = fixture->graph.TakeSnapshot();
  ASSERT_TRUE(snapshot.ok());
  auto covariance = CovarianceRecovery::Create(*snapshot);
  ASSERT_TRUE(covariance.ok());
  EXPECT_EQ(ReducedPathEvaluator::Create(&*covariance, 5, UtilityCriterion::kDeterminant)
                .status()
                .code(),
            StatusCode::kFailedPrecondition);
}

}  // namespace
}  // namespace oasis
