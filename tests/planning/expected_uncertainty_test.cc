#include "oasis/planning/expected_uncertainty.h"
#include "oasis/planning/link_proposal.h"

#include <gtest/gtest.h>

#include <cmath>

#include "oasis/planning/reduced_path_evaluator.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

struct PathSetup {
  std::unique_ptr<testing::SurveyFixture> fixture;
  std::unique_ptr<CovarianceRecovery> covariance;
  std::unique_ptr<ReducedPathEvaluator> reduced;
  std::unique_ptr<ReferencePathEvaluator> reference;
};

PathSetup MakeSetup(double probability) {
  PathSetup s;
  s.fixture = testing::MakeSurveyFixture();
  s.fixture->problem.link_model = testing::ConstantLinkModel(probability);
  const PlanningProblem& problem = s.fixture->problem;
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  EXPECT_TRUE(covariance.ok());
  s.covariance = std::make_unique<CovarianceRecovery>(std::move(covariance).value());
  auto reduced = ReducedPathEvaluator::Create(s.covariance.get(), problem.current_node,
                                              UtilityCriterion::kDeterminant);
  EXPECT_TRUE(reduced.ok());
  s.reduced = std::make_unique<ReducedPathEvaluator>(std::move(reduced).value());
  auto reference = ReferencePathEvaluator::Create(problem.snapshot, problem.current_node,
                                                  UtilityCriterion::kDeterminant);
  EXPECT_TRUE(reference.ok());
  s.reference = std::make_unique<ReferencePathEvaluator>(std::move(reference).value());
  return s;
}

// `edges` straight edges back along the last trackline (toward the salient keyframes) and down to
// the one before it, each proposing up to `links_per_pose` registrations per pose.
std::vector<EdgeInformation> PathBack(const PathSetup& s, int edges, int links_per_pose) {
  const PlanningProblem& problem = s.fixture->problem;
  auto proposer = LinkProposer::Create(&problem, s.covariance.get(), links_per_pose, 0.0);
  EXPECT_TRUE(proposer.ok());
  std::vector<EdgeInformation> path;
  Pose3 from = problem.snapshot->mean(*problem.snapshot->IndexOf(problem.current_node));
  for (int e = 0; e < edges; ++e) {
    const Pose3 to(from.translation + Eigen::Vector3d(e % 2 == 0 ? 1.5 : 0.0, e % 2 == 0 ? 0.0 : -1.0, 0.0),
                   from.rotation);
    auto edge = ComputeEdgeInformation(from, to, 0.5, problem, *proposer);
    EXPECT_TRUE(edge.ok()) << edge.status().ToString();
    path.push_back(std::move(edge).value());
    from = to;
  }
  return path;
}

std::vector<const EdgeInformation*> Pointers(const std::vector<EdgeInformation>& edges) {
  std::vector<const EdgeInformation*> pointers;
  for (const EdgeInformation& edge : edges) pointers.push_back(&edge);
  return pointers;
}

int CountLinks(const std::vector<EdgeInformation>& edges) {
  int links = 0;
  for (const EdgeInformation& edge : edges) links += static_cast<int>(edge.links.size());
  return links;
}

// One outcome of the links of `edges`, in order: link i made where bit i of `mask` is set. Its
// probability goes to *weight.
std::vector<EdgeInformation> OutcomeEdges(const std::vector<EdgeInformation>& edges, int mask,
                                          const PlanningProblem& problem, double* weight) {
  std::vector<EdgeInformation> outcome;
  *weight = 1.0;
  int bit = 0;
  for (const EdgeInformation& edge : edges) {
    std::vector<bool> made;
    for (size_t j = 0; j < edge.links.size(); ++j, ++bit) {
      made.push_back((mask >> bit) & 1);
      const double p = edge.links[j].link.probability;
      *weight *= made.back() ? p : 1.0 - p;
    }
    auto sampled = EdgeWithOutcomes(edge, made, problem);
    EXPECT_TRUE(sampled.ok()) << sampled.status().ToString();
    if (sampled.ok()) outcome.push_back(std::move(sampled).value());
  }
  return outcome;
}

// An edge with every registration made (weight 1) is the edge computed with P_L = 1; with none
// made, the edge computed without registrations.
TEST(EdgeWithOutcomesTest, EqualsTheEdgeComputedWithCertainOrNoRegistrations) {
  PathSetup certain = MakeSetup(1.0);
  const std::vector<EdgeInformation> with_links = PathBack(certain, 1, 2);
  ASSERT_GE(with_links[0].links.size(), 2u);
  PathSetup uncertain = MakeSetup(0.4);
  const std::vector<EdgeInformation> weighted = PathBack(uncertain, 1, 2);
  ASSERT_EQ(weighted[0].links.size(), with_links[0].links.size());
  const std::vector<EdgeInformation> without_links = PathBack(uncertain, 1, 0);
  const PlanningProblem& problem = uncertain.fixture->problem;

  auto made = EdgeWithOutcomes(weighted[0], std::vector<bool>(weighted[0].links.size(), true), problem);
  ASSERT_TRUE(made.ok()) << made.status().ToString();
  auto missed = EdgeWithOutcomes(weighted[0], std::vector<bool>(weighted[0].links.size(), false), problem);
  ASSERT_TRUE(missed.ok());
  const auto expect_same_blocks = [](const EdgeInformation& a, const EdgeInformation& b) {
    ASSERT_EQ(a.blocks.size(), b.blocks.size());
    for (size_t k = 0; k < a.blocks.size(); ++k) {
      EXPECT_TRUE(a.blocks[k].row == b.blocks[k].row && a.blocks[k].col == b.blocks[k].col);
      EXPECT_LE((a.blocks[k].block - b.blocks[k].block).norm(), 1e-9 * b.blocks[k].block.norm());
    }
  };
  expect_same_blocks(*made, with_links[0]);
  expect_same_blocks(*missed, without_links[0]);
  EXPECT_TRUE(missed->links.empty());

  auto wrong = EdgeWithOutcomes(weighted[0], {true}, problem);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.status().message().find("1 outcomes for an edge with"), std::string::npos);
}

// A horizon along the policy expects registrations of its own: E[Ū_H] enumerates their outcomes
// with the path's, each outcome's Ū_H that of the path and the horizon's steps with it, while
// E[U] at the path's end stays the expectation over the path's outcomes alone.
TEST(ExpectedPathUncertaintyTest, TheHorizonsRegistrationsAreOutcomesToo) {
  PathSetup s = MakeSetup(0.4);
  PlanningProblem& problem = s.fixture->problem;
  const Pose3& last = problem.lookahead.back();
  problem.after_lookahead = std::vector<Pose3>{
      Pose3(Eigen::Vector3d(0.0, last.translation.y(), last.translation.z()), last.rotation)};
  const std::vector<EdgeInformation> edges = PathBack(s, 1, 1);
  auto proposer = LinkProposer::Create(&problem, s.covariance.get(), 1, 0.0);
  ASSERT_TRUE(proposer.ok());
  auto horizon = HorizonUtility::Create(problem, 2.5, UtilityCriterion::kDeterminant, &*proposer);
  ASSERT_TRUE(horizon.ok()) << horizon.status().ToString();
  ASSERT_TRUE(horizon->has_registrations());
  std::vector<EdgeInformation> all = edges;
  for (const EdgeInformation& step : horizon->steps()) all.push_back(step);
  const int n = CountLinks(all);
  ASSERT_GT(n, CountLinks(edges));
  ASSERT_LE(n, 12);

  ExpectedUncertaintyOptions options;
  options.max_samples = 1 << n;
  options.horizon = &horizon.value();
  auto expected = ExpectedPathUncertainty(*s.reduced, Pointers(edges), problem, options);
  ASSERT_TRUE(expected.ok()) << expected.status().ToString();
  EXPECT_TRUE(expected->exact);
  EXPECT_TRUE(expected->horizon_exact);
  EXPECT_EQ(expected->uncertain_links, CountLinks(edges));
  EXPECT_EQ(expected->horizon_uncertain_links, n - CountLinks(edges));
  // E[U] is the same as without the horizon, and stays exact with the default sample count
  // (which the path's outcomes alone fit and the joint ones do not).
  ExpectedUncertaintyOptions defaults;
  auto without = ExpectedPathUncertainty(*s.reduced, Pointers(edges), problem, defaults);
  defaults.horizon = &horizon.value();
  auto with_default = ExpectedPathUncertainty(*s.reduced, Pointers(edges), problem, defaults);
  ASSERT_TRUE(without.ok() && with_default.ok());
  ASSERT_GT(1 << n, defaults.max_samples);
  ASSERT_LE(1 << CountLinks(edges), defaults.max_samples);
  EXPECT_EQ(with_default->expected, without->expected);
  EXPECT_TRUE(with_default->exact);
  EXPECT_FALSE(with_default->horizon_exact);

  double sum = 0.0, horizon_sum = 0.0;
  for (int mask = 0; mask < (1 << n); ++mask) {
    double weight = 0.0;
    const std::vector<EdgeInformation> outcome = OutcomeEdges(all, mask, problem, &weight);
    ASSERT_EQ(outcome.size(), all.size());
    auto along = s.reference->EvaluatePrefixes(Pointers(outcome), edges.size());
    ASSERT_TRUE(along.ok());
    sum += weight * along->front().uncertainty;
    std::vector<double> steps;
    for (size_t k = 1; k < along->size(); ++k) steps.push_back((*along)[k].uncertainty);
    auto mean = horizon->Mean(steps);
    ASSERT_TRUE(mean.ok());
    horizon_sum += weight * *mean;
  }
  EXPECT_NEAR(expected->expected, sum, 1e-9 * sum);
  EXPECT_NEAR(expected->expected_horizon, horizon_sum, 1e-9 * horizon_sum);
}

// Enumeration against the test's own sum over outcomes with the whole-map reference evaluator;
// and Jensen: the P_L-weighted information's U is below the expectation.
TEST(ExpectedPathUncertaintyTest, EnumerationIsTheExpectationOverOutcomes) {
  PathSetup s = MakeSetup(0.35);
  const std::vector<EdgeInformation> edges = PathBack(s, 2, 1);
  const std::vector<const EdgeInformation*> path = Pointers(edges);
  const int n = CountLinks(edges);
  ASSERT_GE(n, 3);
  ASSERT_LE(n, 8);
  const PlanningProblem& problem = s.fixture->problem;

  // E[Ū_H] over the same outcomes rides along (HorizonUtility on each outcome's Σ).
  auto horizon = HorizonUtility::Create(problem, 3.0, UtilityCriterion::kDeterminant);
  ASSERT_TRUE(horizon.ok());
  ExpectedUncertaintyOptions options;
  options.max_samples = 1 << n;
  options.horizon = &horizon.value();
  auto expected = ExpectedPathUncertainty(*s.reduced, path, problem, options);
  ASSERT_TRUE(expected.ok()) << expected.status().ToString();
  EXPECT_TRUE(expected->exact);
  EXPECT_EQ(expected->uncertain_links, n);
  EXPECT_EQ(expected->evaluations, 1 << n);

  double sum = 0.0, horizon_sum = 0.0;
  for (const EdgeInformation& edge : edges) {
    for (const ExpectedLink& link : edge.links) ASSERT_EQ(link.link.probability, 0.35);
  }
  for (int mask = 0; mask < (1 << n); ++mask) {
    double weight = 0.0;
    const std::vector<EdgeInformation> outcome = OutcomeEdges(edges, mask, problem, &weight);
    ASSERT_EQ(outcome.size(), edges.size());
    auto u = s.reference->Evaluate(Pointers(outcome));
    ASSERT_TRUE(u.ok());
    sum += weight * u->uncertainty;
    auto mean = horizon->MeanUncertainty(u->covariance);
    ASSERT_TRUE(mean.ok());
    horizon_sum += weight * *mean;
  }
  EXPECT_NEAR(expected->expected, sum, 1e-9 * sum);
  EXPECT_NEAR(expected->expected_horizon, horizon_sum, 1e-9 * horizon_sum);
  EXPECT_GT(expected->expected_horizon, expected->expected);

  auto weighted = s.reference->Evaluate(path);
  ASSERT_TRUE(weighted.ok());
  EXPECT_LT(weighted->uncertainty, expected->expected);
}

// With more registrations than enumeration allows, 64 Latin-hypercube samples estimate E[U]
// within 2 % (the documented accuracy), across seeds; plain enumeration is the reference.
TEST(ExpectedPathUncertaintyTest, SampledEstimateIsWithinTwoPercentOfTheExpectation) {
  for (double probability : {0.2, 0.5, 0.8}) {
    PathSetup s = MakeSetup(probability);
    const std::vector<EdgeInformation> edges = PathBack(s, 3, 2);
    const std::vector<const EdgeInformation*> path = Pointers(edges);
    const int n = CountLinks(edges);
    ASSERT_GE(n, 8);
    ASSERT_LE(n, 14);
    ExpectedUncertaintyOptions exact_options;
    exact_options.max_samples = 1 << n;
    auto exact = ExpectedPathUncertainty(*s.reduced, path, s.fixture->problem, exact_options);
    ASSERT_TRUE(exact.ok());
    ASSERT_TRUE(exact->exact);
    for (std::uint32_t seed : {1u, 2u, 3u}) {
      ExpectedUncertaintyOptions options;
      options.seed = seed;
      auto sampled = ExpectedPathUncertainty(*s.reduced, path, s.fixture->problem, options);
      ASSERT_TRUE(sampled.ok());
      EXPECT_FALSE(sampled->exact);
      EXPECT_EQ(sampled->evaluations, 64);
      EXPECT_LE(std::abs(sampled->expected / exact->expected - 1.0), 0.02)
          << "P_L " << probability << ", seed " << seed << ": " << sampled->expected << " vs "
          << exact->expected;
    }
  }
}

TEST(ExpectedPathUncertaintyTest, RefusesInvalidOptions) {
  PathSetup s = MakeSetup(0.5);
  ExpectedUncertaintyOptions options;
  options.max_samples = 0;
  auto result = ExpectedPathUncertainty(*s.reduced, {}, s.fixture->problem, options);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("max_samples must be in [1, 1000000], got 0"),
            std::string::npos);
}

}  // namespace
}  // namespace oasis
