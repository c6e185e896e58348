#include "oasis/planning/horizon_utility.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Cholesky>

#include "oasis/core/covariance_recovery.h"
#include "oasis/planning/link_proposal.h"
#include "testing/numeric_jacobian.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

using testing::MakeSurveyFixture;

// Σ of the last pose of `edge` after a prior Σ_n on its tail, in information form: the edge's
// factor blocks and Σ_n⁻¹ on x_0, inverted densely.
Matrix6d DenseLastCovariance(const EdgeInformation& edge, const Matrix6d& terminal) {
  const int size = 6 * (edge.num_poses() + 1);
  Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(size, size);
  lambda.topLeftCorner<6, 6>() = terminal.inverse();
  for (const InformationBlock& block : edge.blocks) {
    EXPECT_EQ(block.row.kind, PoseReference::Kind::kEdgePose);
    EXPECT_EQ(block.col.kind, PoseReference::Kind::kEdgePose);
    lambda.block<6, 6>(6 * block.row.index, 6 * block.col.index) += block.block;
    if (!(block.row == block.col)) {
      lambda.block<6, 6>(6 * block.col.index, 6 * block.row.index) += block.block.transpose();
    }
  }
  return lambda.llt().solve(Eigen::MatrixXd::Identity(size, size)).bottomRightCorner<6, 6>();
}

// The reference Ū_H: U at x_k is what the robot carries when it gets there, from the factors up
// to x_k, so each x_k gets the dense inverse of the horizon cut at x_k.
double DenseMeanUncertainty(const HorizonUtility& horizon, const PlanningProblem& problem,
                            const Matrix6d& terminal, UtilityCriterion criterion) {
  const std::vector<EdgeInformation>& steps = horizon.steps();
  double sum = 0.0;
  for (size_t k = 1; k <= steps.size(); ++k) {
    auto cut = ComputeEdgeWithoutRegistrations(steps.front().tail, steps[k - 1].poses.back(),
                                               problem.odometry_step_length, problem);
    EXPECT_TRUE(cut.ok());
    EXPECT_EQ(cut->num_poses(), static_cast<int>(k));
    sum += Utility(DenseLastCovariance(*cut, terminal), criterion);
  }
  return sum / steps.size();
}

// The look-ahead chain of the fixture's problem as edges, from the current keyframe.
std::vector<EdgeInformation> LookaheadEdges(const PlanningProblem& problem,
                                            const LinkProposer& proposer) {
  std::vector<EdgeInformation> edges;
  Pose3 tail = problem.snapshot->mean(*problem.snapshot->IndexOf(problem.current_node));
  for (const Pose3& head : problem.lookahead) {
    auto edge = ComputeEdgeInformation(tail, head, problem.odometry_step_length, problem, proposer);
    EXPECT_TRUE(edge.ok()) << edge.status().ToString();
    edges.push_back(*std::move(edge));
    tail = head;
  }
  return edges;
}

std::vector<const EdgeInformation*> Pointers(const std::vector<EdgeInformation>& edges) {
  std::vector<const EdgeInformation*> pointers;
  for (const EdgeInformation& edge : edges) pointers.push_back(&edge);
  return pointers;
}

// What the horizon's evaluations need for the fixture's problem: its factorization, a link
// proposer, both evaluators, and the look-ahead chain as edges.
struct Evaluation {
  std::unique_ptr<CovarianceRecovery> recovery;
  std::unique_ptr<LinkProposer> proposer;
  std::unique_ptr<ReducedPathEvaluator> reduced;
  std::unique_ptr<ReferencePathEvaluator> reference;
  std::vector<EdgeInformation> lookahead;
};

Evaluation MakeEvaluation(const PlanningProblem& problem) {
  Evaluation e;
  auto recovery = CovarianceRecovery::Create(problem.snapshot);
  EXPECT_TRUE(recovery.ok());
  e.recovery = std::make_unique<CovarianceRecovery>(std::move(recovery).value());
  auto proposer = LinkProposer::Create(&problem, e.recovery.get(), 4, 0.05);
  EXPECT_TRUE(proposer.ok()) << proposer.status().ToString();
  e.proposer = std::make_unique<LinkProposer>(std::move(proposer).value());
  auto reduced = ReducedPathEvaluator::Create(e.recovery.get(), problem.current_node,
                                              UtilityCriterion::kDeterminant);
  auto reference = ReferencePathEvaluator::Create(problem.snapshot, problem.current_node,
                                                  UtilityCriterion::kDeterminant);
  EXPECT_TRUE(reduced.ok() && reference.ok());
  e.reduced = std::make_unique<ReducedPathEvaluator>(std::move(reduced).value());
  e.reference = std::make_unique<ReferencePathEvaluator>(std::move(reference).value());
  e.lookahead = LookaheadEdges(problem, *e.proposer);
  return e;
}

// The fixture's nominal policy after its look-ahead: on along the new trackline, over the
// salient end of the trackline before it (x < 2.5), so that exploration expects registrations.
std::vector<Pose3> AlongTheNextTrackline(const PlanningProblem& problem, double to_x) {
  const Pose3& last = problem.lookahead.back();
  return {Pose3(Eigen::Vector3d(to_x, last.translation.y(), last.translation.z()), last.rotation)};
}

TEST(HorizonUtilityTest, MeanUncertaintyMatchesTheDenseInverse) {
  auto fixture = MakeSurveyFixture();
  for (UtilityCriterion criterion : {UtilityCriterion::kDeterminant, UtilityCriterion::kTrace}) {
    auto horizon = HorizonUtility::Create(fixture->problem, 4.0, criterion);
    ASSERT_TRUE(horizon.ok()) << horizon.status().ToString();
    EXPECT_EQ(horizon->steps().size(), 8u);  // 4 m at the fixture's 0.5 m step
    EXPECT_FALSE(horizon->has_registrations());
    for (unsigned seed : {1u, 2u, 3u}) {
      const Matrix6d terminal = testing::RandomInformation(seed, 6, 1e-4, 1e-2);
      auto mean = horizon->MeanUncertainty(terminal);
      ASSERT_TRUE(mean.ok()) << mean.status().ToString();
      const double reference =
          DenseMeanUncertainty(*horizon, fixture->problem, terminal, criterion);
      EXPECT_NEAR(*mean, reference, 1e-9 * reference) << ToString(criterion) << " seed " << seed;
    }
  }
}

// Over new ground only drift remains, so from the current keyframe's covariance U grows: the
// mean over the horizon is above U at its start, and a longer horizon carries more.
TEST(HorizonUtilityTest, UncertaintyGrowsOverNewGround) {
  auto fixture = MakeSurveyFixture();
  auto recovery = CovarianceRecovery::Create(fixture->problem.snapshot);
  ASSERT_TRUE(recovery.ok());
  auto current = recovery->Marginal(fixture->problem.current_node);
  ASSERT_TRUE(current.ok());
  const Matrix6d terminal = *current;
  const double start = Utility(terminal, UtilityCriterion::kDeterminant);
  double previous = start;
  for (double length : {2.0, 5.0, 10.0}) {
    auto horizon = HorizonUtility::Create(fixture->problem, length, UtilityCriterion::kDeterminant);
    ASSERT_TRUE(horizon.ok());
    auto mean = horizon->MeanUncertainty(terminal);
    ASSERT_TRUE(mean.ok());
    EXPECT_GT(*mean, previous) << length << " m";
    previous = *mean;
  }
}

TEST(HorizonUtilityTest, RefusesALengthThatIsNotPositive) {
  auto fixture = MakeSurveyFixture();
  for (double length : {0.0, -1.0, std::nan(""), double{INFINITY}}) {
    auto horizon = HorizonUtility::Create(fixture->problem, length, UtilityCriterion::kDeterminant);
    ASSERT_FALSE(horizon.ok());
    EXPECT_EQ(horizon.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(horizon.status().message().find("horizon length"), std::string::npos);
  }
}

// Along the policy, over ground the map has seen, the horizon expects registrations, and Ū_H
// needs the path's joint state: the reduced evaluator's state carried along the steps, and any
// evaluator over the path and the steps, agree with the reference evaluator (a sparse Cholesky
// of each prefix's Λ_path).
TEST(HorizonUtilityTest, AlongThePolicyMatchesTheReferenceEvaluator) {
  auto fixture = MakeSurveyFixture();
  PlanningProblem& problem = fixture->problem;
  problem.after_lookahead = AlongTheNextTrackline(problem, 0.0);
  const Evaluation e = MakeEvaluation(problem);
  const std::vector<EdgeInformation>& lookahead = e.lookahead;
  const ReducedPathEvaluator* reduced = e.reduced.get();
  const ReferencePathEvaluator* reference = e.reference.get();
  auto horizon = HorizonUtility::Create(problem, 3.0, UtilityCriterion::kDeterminant,
                                        e.proposer.get());
  ASSERT_TRUE(horizon.ok()) << horizon.status().ToString();
  ASSERT_TRUE(horizon->has_registrations());
  EXPECT_EQ(horizon->steps().size(), 6u);
  EXPECT_FALSE(horizon->MeanUncertainty(Matrix6d::Identity()).ok());

  std::shared_ptr<const ReducedPathState> state = reduced->Root();
  for (const EdgeInformation& edge : lookahead) {
    auto next = reduced->Extend(*state, edge);
    ASSERT_TRUE(next.ok());
    state = *next;
  }
  auto after = horizon->MeanAfter(*reduced, *state);
  auto along_reduced = horizon->MeanAlong(*reduced, Pointers(lookahead), horizon->step_pointers());
  auto along_reference =
      horizon->MeanAlong(*reference, Pointers(lookahead), horizon->step_pointers());
  ASSERT_TRUE(after.ok() && along_reduced.ok() && along_reference.ok())
      << after.status().ToString() << along_reference.status().ToString();
  EXPECT_NEAR(*after, *along_reference, 1e-9 * *along_reference);
  EXPECT_NEAR(*along_reduced, *along_reference, 1e-9 * *along_reference);

  // The registrations lower it: the same steps without them carry more.
  PlanningProblem unseen = problem;
  auto without = HorizonUtility::Create(unseen, 3.0, UtilityCriterion::kDeterminant, nullptr);
  ASSERT_TRUE(without.ok());
  EXPECT_FALSE(without->has_registrations());
  auto terminal = reduced->Uncertainty(*state);
  ASSERT_TRUE(terminal.ok());
  auto drift_only = without->MeanUncertainty(terminal->covariance);
  ASSERT_TRUE(drift_only.ok());
  EXPECT_LT(*after, 0.95 * *drift_only);
  // And without registrations the 6 × 6 recursion is the evaluator's answer.
  auto drift_reference = without->MeanAlong(*reference, Pointers(lookahead), without->step_pointers());
  ASSERT_TRUE(drift_reference.ok());
  EXPECT_NEAR(*drift_only, *drift_reference, 1e-9 * *drift_reference);

  // A step list that does not match the horizon's is refused.
  auto mismatched = horizon->MeanAlong(*reference, Pointers(lookahead), {});
  ASSERT_FALSE(mismatched.ok());
  EXPECT_EQ(mismatched.status().code(), StatusCode::kInvalidArgument);
}

// The horizon follows the policy for H metres, cut into steps of at most Δd, and stops where the
// policy stops: after the survey's end nothing is carried, so Ū_H counts those metres as 0.
TEST(HorizonUtilityTest, FollowsThePolicyForItsLengthAndStopsAtTheSurveysEnd) {
  auto fixture = MakeSurveyFixture();
  PlanningProblem& problem = fixture->problem;
  problem.after_lookahead = AlongTheNextTrackline(problem, 0.0);  // 4 m of policy
  const Matrix6d terminal = testing::RandomInformation(7, 6, 1e-4, 1e-2);
  auto clipped = HorizonUtility::Create(problem, 2.2, UtilityCriterion::kDeterminant);
  ASSERT_TRUE(clipped.ok());
  double covered = 0.0;
  for (const EdgeInformation& step : clipped->steps()) {
    EXPECT_EQ(step.num_poses(), 1);
    EXPECT_LE(step.length, problem.odometry_step_length + 1e-12);
    covered += step.length;
  }
  EXPECT_NEAR(covered, 2.2, 1e-12);
  EXPECT_NEAR(clipped->steps().back().poses.back().translation.x(), 4.0 - 2.2, 1e-12);

  auto whole = HorizonUtility::Create(problem, 4.0, UtilityCriterion::kDeterminant);
  auto past_the_end = HorizonUtility::Create(problem, 10.0, UtilityCriterion::kDeterminant);
  ASSERT_TRUE(whole.ok() && past_the_end.ok());
  EXPECT_EQ(past_the_end->steps().size(), whole->steps().size());
  auto mean_whole = whole->MeanUncertainty(terminal);
  auto mean_past = past_the_end->MeanUncertainty(terminal);
  ASSERT_TRUE(mean_whole.ok() && mean_past.ok());
  EXPECT_NEAR(*mean_past, *mean_whole * 4.0 / 10.0, 1e-12 * *mean_whole);

  problem.after_lookahead = std::vector<Pose3>{};  // the survey ends with the look-ahead
  auto ended = HorizonUtility::Create(problem, 4.0, UtilityCriterion::kDeterminant);
  ASSERT_TRUE(ended.ok());
  EXPECT_TRUE(ended->steps().empty());
  auto nothing = ended->MeanUncertainty(terminal);
  ASSERT_TRUE(nothing.ok());
  EXPECT_EQ(*nothing, 0.0);
}

// A policy that turns: the steps keep its corner (a repeated one is skipped), the clip falls in
// the second leg, and Ū_H weights each step by its length: the 6 × 6 recursion against the
// reference evaluator's U at each step's end, weighted by hand.
TEST(HorizonUtilityTest, AcrossACornerEachStepIsWeightedByItsLength) {
  auto fixture = MakeSurveyFixture();
  PlanningProblem& problem = fixture->problem;
  const Pose3& last = problem.lookahead.back();
  const Eigen::Vector3d corner = last.translation + Eigen::Vector3d(0.0, 1.0, 0.0);
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  problem.after_lookahead = std::vector<Pose3>{
      Pose3(corner, last.rotation), Pose3(corner, last.rotation),
      Pose3(corner + Eigen::Vector3d(-4.0, 0.0, 0.0), turned)};
  auto horizon = HorizonUtility::Create(problem, 2.3, UtilityCriterion::kDeterminant);
  ASSERT_TRUE(horizon.ok()) << horizon.status().ToString();
  const std::vector<EdgeInformation>& steps = horizon->steps();
  ASSERT_EQ(steps.size(), 5u);  // 1 m in two steps, then 1.3 m in three
  EXPECT_NEAR((steps[1].poses.back().translation - corner).norm(), 0.0, 1e-12);
  EXPECT_NEAR(steps[2].length, 1.3 / 3.0, 1e-12);
  EXPECT_NEAR(steps.back().poses.back().translation.x(), corner.x() - 1.3, 1e-12);
  // The rotation at the clip is the slerp of the leg's, 1.3 m of 4.
  EXPECT_NEAR(Eigen::AngleAxisd(steps.back().poses.back().rotation * last.rotation.inverse()).angle(),
              0.5 * 1.3 / 4.0, 1e-9);

  const Evaluation e = MakeEvaluation(problem);
  auto along = e.reference->EvaluatePrefixes(
      [&] {
        std::vector<const EdgeInformation*> whole = Pointers(e.lookahead);
        for (const EdgeInformation& step : steps) whole.push_back(&step);
        return whole;
      }(),
      e.lookahead.size());
  ASSERT_TRUE(along.ok()) << along.status().ToString();
  ASSERT_EQ(along->size(), steps.size() + 1);
  double weighted = 0.0;
  for (size_t k = 0; k < steps.size(); ++k) weighted += steps[k].length * (*along)[k + 1].uncertainty;
  weighted /= 2.3;
  auto mean = horizon->MeanUncertainty(along->front().covariance);
  ASSERT_TRUE(mean.ok());
  EXPECT_NEAR(*mean, weighted, 1e-9 * weighted);
  auto wrong = horizon->Mean({1.0});
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.status().code(), StatusCode::kInvalidArgument);

  problem.after_lookahead->back().translation.x() = std::nan("");
  auto bad = HorizonUtility::Create(problem, 2.3, UtilityCriterion::kDeterminant);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("after_lookahead[2]"), std::string::npos)
      << bad.status().message();
}

TEST(HorizonUtilityTest, PlanningProblemRefusesARepeatedPoseAfterTheLookahead) {
  auto fixture = MakeSurveyFixture();
  PlanningProblem& problem = fixture->problem;
  problem.after_lookahead = std::vector<Pose3>{problem.lookahead.back()};
  const Status status = problem.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("after_lookahead[0]"), std::string::npos) << status.message();
  problem.after_lookahead = std::vector<Pose3>{
      Pose3(Eigen::Vector3d(std::nan(""), 0.0, 0.0), Eigen::Quaterniond::Identity())};
  EXPECT_FALSE(problem.Validate().ok());
}

// ReducedPathEvaluator::EvaluatePrefixes (one extension per edge) against the default (each
// prefix evaluated apart, here by the reference evaluator).
TEST(HorizonUtilityTest, PrefixesOfTheReducedEvaluatorMatchTheReference) {
  auto fixture = MakeSurveyFixture();
  const Evaluation e = MakeEvaluation(fixture->problem);
  const std::vector<EdgeInformation>& lookahead = e.lookahead;
  const ReducedPathEvaluator* reduced = e.reduced.get();
  const ReferencePathEvaluator* reference = e.reference.get();
  for (size_t first : {size_t{0}, size_t{3}, lookahead.size()}) {
    auto fast = reduced->EvaluatePrefixes(Pointers(lookahead), first);
    auto slow = reference->EvaluatePrefixes(Pointers(lookahead), first);
    ASSERT_TRUE(fast.ok() && slow.ok());
    ASSERT_EQ(fast->size(), lookahead.size() - first + 1);
    ASSERT_EQ(slow->size(), fast->size());
    for (size_t k = 0; k < fast->size(); ++k) {
      EXPECT_NEAR((*fast)[k].uncertainty, (*slow)[k].uncertainty, 1e-9 * (*slow)[k].uncertainty);
    }
  }
  auto too_long = reduced->EvaluatePrefixes(Pointers(lookahead), lookahead.size() + 1);
  ASSERT_FALSE(too_long.ok());
  EXPECT_EQ(too_long.status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace oasis
