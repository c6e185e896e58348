#include "oasis/planning/reduced_path_evaluator.h"

#include <gtest/gtest.h>

#include <random>

#include "testing/survey_fixture.h"

namespace oasis {
namespace {

// The survey fixture's problem with both evaluators (criterion `utility`).
struct Evaluators {
  std::unique_ptr<testing::SurveyFixture> fixture;
  std::unique_ptr<CovarianceRecovery> covariance;
  std::unique_ptr<LinkProposer> proposer;
  std::unique_ptr<ReducedPathEvaluator> reduced;
  std::unique_ptr<ReferencePathEvaluator> reference;
};

// `fixed_salient`: the salient keyframes are fixed (their rows leave the reduced state).
Evaluators MakeEvaluators(bool fixed_salient, UtilityCriterion utility) {
  Evaluators e;
  e.fixture = testing::MakeSurveyFixture();
  if (fixed_salient) {
    for (int i = 0; i < static_cast<int>(e.fixture->keyframes.size()) - 1; ++i) {
      if (e.fixture->saliency[i] > 0.5) {
        EXPECT_TRUE(e.fixture->graph.SetFixed(i).ok());
      }
    }
    auto snapshot = e.fixture->graph.TakeSnapshot();
    EXPECT_TRUE(snapshot.ok());
    e.fixture->problem.snapshot = *snapshot;
  }
  const PlanningProblem& problem = e.fixture->problem;
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  EXPECT_TRUE(covariance.ok());
  e.covariance = std::make_unique<CovarianceRecovery>(std::move(covariance).value());
  auto proposer = LinkProposer::Create(&problem, e.covariance.get(), 2, 0.1);
  EXPECT_TRUE(proposer.ok());
  e.proposer = std::make_unique<LinkProposer>(std::move(proposer).value());
  auto reduced = ReducedPathEvaluator::Create(e.covariance.get(), problem.current_node, utility);
  EXPECT_TRUE(reduced.ok()) << reduced.status().ToString();
  e.reduced = std::make_unique<ReducedPathEvaluator>(std::move(reduced).value());
  auto reference = ReferencePathEvaluator::Create(problem.snapshot, problem.current_node, utility);
  EXPECT_TRUE(reference.ok());
  e.reference = std::make_unique<ReferencePathEvaluator>(std::move(reference).value());
  return e;
}

// Random walks over a few edges near the salient keyframes must give the same terminating
// covariance as the reference evaluator's whole-map factorization.
class ReducedPathEvaluatorTest : public ::testing::TestWithParam<bool> {};

// With GetParam(), the salient keyframes are fixed.
TEST_P(ReducedPathEvaluatorTest, EqualsTheReferenceEvaluator) {
  Evaluators e = MakeEvaluators(GetParam(), UtilityCriterion::kDeterminant);
  const PlanningProblem& problem = e.fixture->problem;
  ReducedPathEvaluator* reduced = e.reduced.get();
  ReferencePathEvaluator* reference = e.reference.get();
  LinkProposer* proposer = e.proposer.get();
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

// As the planner uses it: a tree of candidates over a small roadmap, each extended from its
// parent's state (which must stay as it was), every one checked against the reference, with the
// trace criterion too.
TEST(ReducedPathEvaluatorTreeTest, EveryCandidateOfATreeEqualsTheReference) {
  Evaluators e = MakeEvaluators(false, UtilityCriterion::kTrace);
  const PlanningProblem& problem = e.fixture->problem;
  ReducedPathEvaluator* reduced = e.reduced.get();
  ReferencePathEvaluator* reference = e.reference.get();
  LinkProposer* proposer = e.proposer.get();

  // Vertices: the current pose and six around the salient keyframes; edges between all pairs.
  const Pose3 current = problem.snapshot->mean(*problem.snapshot->IndexOf(problem.current_node));
  std::vector<Pose3> vertices = {current};
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(0.0, 3.0), y(0.0, 4.0);
  for (int v = 0; v < 6; ++v) {
    vertices.emplace_back(Eigen::Vector3d(x(rng), y(rng), current.translation.z()),
                          current.rotation);
  }
  std::vector<std::vector<std::pair<int, EdgeInformation>>> out(vertices.size());
  for (size_t a = 0; a < vertices.size(); ++a) {
    for (size_t b = 0; b < vertices.size(); ++b) {
      if (a == b) continue;
      auto edge = ComputeEdgeInformation(vertices[a], vertices[b], 0.5, problem, *proposer);
      ASSERT_TRUE(edge.ok()) << edge.status().ToString();
      out[a].emplace_back(static_cast<int>(b), std::move(edge).value());
    }
  }
  struct Node {
    int vertex;
    std::vector<const EdgeInformation*> path;
    std::shared_ptr<const ReducedPathState> state;
  };
  std::vector<Node> tree = {{0, {}, reduced->Root()}};
  for (size_t c = 0; c < tree.size() && tree.size() < 60; ++c) {
    if (tree[c].path.size() == 4) continue;
    for (int k = 0; k < 3; ++k) {
      const auto& [to, edge] = out[tree[c].vertex][(c + 2 * k) % out[tree[c].vertex].size()];
      auto state = reduced->Extend(*tree[c].state, edge);
      ASSERT_TRUE(state.ok()) << state.status().ToString();
      Node child{to, tree[c].path, *state};
      child.path.push_back(&edge);
      tree.push_back(std::move(child));
    }
  }
  int keyframes_in_states = 0;
  for (const Node& node : tree) {
    auto fast = reduced->Uncertainty(*node.state);
    auto exact = reference->Evaluate(node.path);
    ASSERT_TRUE(fast.ok() && exact.ok());
    EXPECT_LT((fast->covariance - exact->covariance).norm(), 1e-9 * exact->covariance.norm())
        << "a candidate of " << node.path.size() << " edges";
    EXPECT_NEAR(fast->uncertainty, exact->uncertainty, 1e-9 * exact->uncertainty);
    keyframes_in_states = std::max(keyframes_in_states, static_cast<int>(node.state->keyframes.size()));
  }
  EXPECT_GE(tree.size(), 60u);
  EXPECT_GT(keyframes_in_states, 5);  // candidates do register with several keyframes
}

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
