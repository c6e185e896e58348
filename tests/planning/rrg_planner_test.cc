#include "oasis/planning/rrg_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "oasis/planning/edge_information.h"
#include "oasis/planning/link_proposal.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

using testing::MakeSurveyFixture;
using testing::SurveyFixtureOptions;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

RrgPlannerOptions SmallEventOptions() {
  RrgPlannerOptions options;
  options.max_revisit_distance = 12.0;
  options.max_edge_length = 1.5;
  options.near_radius = 1.6;
  options.seed = 7;
  return options;
}

// U of continuing to explore, from a one-iteration event.
double ExploreUncertainty(const PlanningProblem& problem) {
  RrgPlanner planner(SmallEventOptions());
  EXPECT_TRUE(planner.Setup(problem).ok());
  auto result = planner.Solve(TerminationCondition::Iterations(1));
  EXPECT_TRUE(result.ok());
  return result.ok() ? result->explore_uncertainty : 0.0;
}

// U_upper just below exploring's U, where revisits pay.
RrgPlannerOptions NearThresholdOptions(const PlanningProblem& problem) {
  RrgPlannerOptions options = SmallEventOptions();
  options.uncertainty_threshold = 0.9 * ExploreUncertainty(problem);
  return options;
}

StatusOr<PlanResult> Plan(const RrgPlannerOptions& options, const PlanningProblem& problem,
                          int iterations) {
  RrgPlanner planner(options);
  OASIS_RETURN_IF_ERROR(planner.Setup(problem));
  return planner.Solve(TerminationCondition::Iterations(iterations));
}

TEST(RrgPlannerTest, SolveBeforeSetupIsAFailedPrecondition) {
  RrgPlanner planner;
  const auto result = planner.Solve(TerminationCondition::Iterations(5));
  EXPECT_EQ(result.status().code(), StatusCode::kFailedPrecondition);
}

TEST(RrgPlannerTest, InvalidOptionsAndProblemsNameTheField) {
  auto fixture = MakeSurveyFixture();
  RrgPlannerOptions options;
  options.alpha = 1.5;
  RrgPlanner bad_options(options);
  const Status alpha = bad_options.Setup(fixture->problem);
  EXPECT_TRUE(Contains(alpha.message(), "alpha") && Contains(alpha.message(), "1.5"))
      << alpha.message();
  options = RrgPlannerOptions();
  options.horizon_length = -2.0;
  const Status horizon = RrgPlanner(options).Setup(fixture->problem);
  EXPECT_TRUE(Contains(horizon.message(), "horizon_length") && Contains(horizon.message(), "-2"))
      << horizon.message();

  RrgPlanner planner;
  PlanningProblem no_lookahead = fixture->problem;
  no_lookahead.lookahead.clear();
  EXPECT_TRUE(Contains(planner.Setup(no_lookahead).message(), "lookahead"));
  PlanningProblem unknown_node = fixture->problem;
  unknown_node.current_node = 12345;
  EXPECT_TRUE(Contains(planner.Setup(unknown_node).message(), "12345"));
  PlanningProblem no_snapshot = fixture->problem;
  no_snapshot.snapshot = nullptr;
  EXPECT_TRUE(Contains(planner.Setup(no_snapshot).message(), "snapshot"));
  // A look-ahead pose 10^6 m away would be discretized into millions of poses (gigabytes).
  PlanningProblem far_lookahead = fixture->problem;
  far_lookahead.lookahead.push_back(Pose3(Eigen::Vector3d(1e6, 0.0, 0.0), Eigen::Quaterniond::Identity()));
  const Status far = planner.Setup(far_lookahead);
  EXPECT_EQ(far.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(far.message(), "nominal policy")) << far.message();
  EXPECT_FALSE(planner.is_set_up());

  ASSERT_TRUE(planner.Setup(fixture->problem).ok());
  EXPECT_EQ(planner.Solve(TerminationCondition::Iterations(0)).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(planner.Solve(TerminationCondition::TimeBudgetMilliseconds(0)).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(RrgPlannerTest, IterationBudgetIsRespectedAndStatsAreFilled) {
  auto fixture = MakeSurveyFixture();
  RrgPlanner planner(SmallEventOptions());
  ASSERT_TRUE(planner.Setup(fixture->problem).ok());
  auto result = planner.Solve(TerminationCondition::Iterations(15));
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->status, PlannerStatus::kIterationsDone);
  EXPECT_EQ(result->stats.iterations, 15);
  EXPECT_GT(result->stats.candidates_propagated, 15);
  EXPECT_GE(result->stats.candidates_processed, 1);
  EXPECT_EQ(result->stats.vertices, planner.roadmap().num_vertices());
  EXPECT_GT(result->stats.total_seconds, 0.0);
  EXPECT_LE(result->stats.seconds_to_best, result->stats.total_seconds);
  // The breakdown: Setup apart, and the parts of the solve within it.
  const PlannerStats& stats = result->stats;
  EXPECT_GT(stats.setup_seconds, 0.0);
  EXPECT_GT(stats.edge_seconds, 0.0);
  EXPECT_GT(stats.evaluation_seconds, 0.0);
  EXPECT_LE(stats.edge_seconds + stats.keyframe_covariance_seconds + stats.evaluation_seconds,
            stats.total_seconds);
  EXPECT_GT(result->explore_uncertainty, 0.0);
  EXPECT_FALSE(result->path.empty());
  // Anytime: a second Solve continues the same event, exactly as one longer Solve would.
  auto more = planner.Solve(TerminationCondition::Iterations(5));
  ASSERT_TRUE(more.ok());
  EXPECT_EQ(more->stats.iterations, 20);
  RrgPlanner at_once(SmallEventOptions());
  ASSERT_TRUE(at_once.Setup(fixture->problem).ok());
  auto whole = at_once.Solve(TerminationCondition::Iterations(20));
  ASSERT_TRUE(whole.ok());
  EXPECT_EQ(whole->stats.candidates_propagated, more->stats.candidates_propagated);
  EXPECT_EQ(whole->predicted_uncertainty, more->predicted_uncertainty);
  EXPECT_EQ(whole->path.size(), more->path.size());
}

// After an event, the pruning rules hold for every kept candidate: d ≤ d_upper, at most β
// revisits per vertex (but the goal), and no kept revisit dominated by another at its vertex.
TEST(RrgPlannerTest, KeptCandidatesObeyThePruningRules) {
  auto fixture = MakeSurveyFixture();
  RrgPlannerOptions options = SmallEventOptions();
  options.max_candidates_per_vertex = 3;
  options.max_revisit_distance = 8.0;
  RrgPlanner planner(options);
  ASSERT_TRUE(planner.Setup(fixture->problem).ok());
  ASSERT_TRUE(planner.Solve(TerminationCondition::Iterations(20)).ok());
  const CandidateTree& candidates = planner.candidates();
  const Roadmap& roadmap = planner.roadmap();
  int kept_revisits = 0;
  for (int v = 0; v < roadmap.num_vertices(); ++v) {
    std::vector<int> kept;
    for (int c : roadmap.vertex(v).candidates) {
      if (!candidates[c].pruned && !candidates[c].explores()) kept.push_back(c);
    }
    kept_revisits += static_cast<int>(kept.size());
    const bool goal =
        roadmap.vertex(v).chain_index == static_cast<int>(fixture->problem.lookahead.size());
    if (!goal) {
      EXPECT_LE(kept.size(), 3u) << "vertex " << v;
    }
    for (int a : kept) {
      EXPECT_LE(candidates[a].revisit_distance, 8.0);
      for (int b : kept) {
        if (a == b) continue;
        const bool dominates = candidates[b].uncertainty <= candidates[a].uncertainty &&
                               candidates[b].revisit_distance <= candidates[a].revisit_distance;
        EXPECT_FALSE(dominates) << "candidate " << b << " dominates " << a << " at vertex " << v;
      }
    }
  }
  EXPECT_GT(kept_revisits, 10);  // the rules were exercised
}

TEST(RrgPlannerTest, RefusesALookaheadWithoutSteps) {
  auto fixture = MakeSurveyFixture();
  RrgPlanner planner(SmallEventOptions());
  PlanningProblem problem = fixture->problem;
  problem.lookahead.insert(problem.lookahead.begin(), fixture->keyframes.back());
  const Status status = planner.Setup(problem);
  EXPECT_NE(status.message().find("lookahead[0]"), std::string::npos) << status.message();
}

TEST(RrgPlannerTest, SameSeedAndIterationsGiveTheSamePlan) {
  auto fixture = MakeSurveyFixture();
  PlanResult results[2];
  for (PlanResult& result : results) {
    RrgPlanner planner(SmallEventOptions());
    ASSERT_TRUE(planner.Setup(fixture->problem).ok());
    auto solved = planner.Solve(TerminationCondition::Iterations(25));
    ASSERT_TRUE(solved.ok());
    result = *solved;
  }
  EXPECT_EQ(results[0].action, results[1].action);
  EXPECT_EQ(results[0].stats.candidates_propagated, results[1].stats.candidates_propagated);
  EXPECT_EQ(results[0].predicted_uncertainty, results[1].predicted_uncertainty);
  ASSERT_EQ(results[0].path.size(), results[1].path.size());
  for (size_t k = 0; k < results[0].path.size(); ++k) {
    EXPECT_EQ(results[0].path[k].translation, results[1].path[k].translation);
  }
}

TEST(RrgPlannerTest, ExternalStopAndTimeBudgetReturnTheBestSoFar) {
  auto fixture = MakeSurveyFixture();
  RrgPlanner planner(SmallEventOptions());
  ASSERT_TRUE(planner.Setup(fixture->problem).ok());
  std::atomic<bool> stop{true};
  auto stopped = planner.Solve(TerminationCondition::ExternalStop(&stop));
  ASSERT_TRUE(stopped.ok());
  EXPECT_EQ(stopped->status, PlannerStatus::kStopped);
  EXPECT_EQ(stopped->stats.iterations, 0);
  EXPECT_EQ(stopped->action, PlanAction::kExplore);
  auto timed = planner.Solve(TerminationCondition::AnyOf(
      {TerminationCondition::TimeBudgetMilliseconds(1), TerminationCondition::Iterations(100000)}));
  ASSERT_TRUE(timed.ok());
  EXPECT_EQ(timed->status, PlannerStatus::kTimeout);
}

// Short time slices interrupt iterations midway (their work stays queued); every slice must still
// give a whole plan, and later calls must go on from there.
TEST(RrgPlannerTest, InterruptedSlicesGoOnWhereTheyStopped) {
  auto fixture = MakeSurveyFixture();
  RrgPlanner planner(SmallEventOptions());
  ASSERT_TRUE(planner.Setup(fixture->problem).ok());
  int iterations = 0;
  int candidates = 0;
  for (int slice = 0; slice < 20; ++slice) {
    auto result = planner.Solve(TerminationCondition::TimeBudgetMilliseconds(2));
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    EXPECT_EQ(result->status, PlannerStatus::kTimeout);
    EXPECT_TRUE(std::isfinite(result->predicted_uncertainty) && result->predicted_uncertainty > 0);
    EXPECT_FALSE(result->path.empty());
    EXPECT_GE(result->stats.iterations, iterations);
    EXPECT_GE(planner.candidates().size(), candidates);
    iterations = result->stats.iterations;
    candidates = planner.candidates().size();
  }
  auto finished = planner.Solve(TerminationCondition::Iterations(3));
  ASSERT_TRUE(finished.ok()) << finished.status().ToString();
  EXPECT_EQ(finished->status, PlannerStatus::kIterationsDone);
  EXPECT_EQ(finished->stats.iterations, iterations + 3);
  // No interruption may lose an edge: the roadmap is the one the same iterations make unbroken.
  RrgPlanner unbroken(SmallEventOptions());
  ASSERT_TRUE(unbroken.Setup(fixture->problem).ok());
  ASSERT_TRUE(unbroken.Solve(TerminationCondition::Iterations(finished->stats.iterations)).ok());
  EXPECT_EQ(planner.roadmap().num_vertices(), unbroken.roadmap().num_vertices());
  EXPECT_EQ(planner.roadmap().num_edges(), unbroken.roadmap().num_edges());
  for (int c = 0; c < planner.candidates().size(); ++c) {
    const Candidate& candidate = planner.candidates()[c];
    if (!candidate.pruned) {
      EXPECT_TRUE(std::isfinite(candidate.uncertainty)) << "candidate " << c;
    }
  }
}

TEST(RrgPlannerTest, RevisitsThroughTheSalientRegionNearTheThreshold) {
  auto fixture = MakeSurveyFixture();
  const RrgPlannerOptions options = NearThresholdOptions(fixture->problem);
  auto result = Plan(options, fixture->problem, 30);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  SCOPED_TRACE(result->stats.ToString());
  EXPECT_EQ(result->action, PlanAction::kRevisit);
  EXPECT_LT(result->predicted_uncertainty, result->explore_uncertainty);
  EXPECT_LT(result->predicted_cost, result->explore_cost);
  EXPECT_GT(result->revisit_distance, 0.0);
  EXPECT_GT(result->expected_registrations, 0.5);
  // It goes to where the salient keyframes (x < 2.5 m) are within the camera footprint.
  bool near_salient = false;
  for (const Pose3& pose : result->revisit_path) near_salient |= pose.translation.x() < 3.0;
  EXPECT_TRUE(near_salient);
  // The revisit ends back where exploration stopped.
  ASSERT_FALSE(result->revisit_path.empty());
  EXPECT_LT((result->revisit_path.back().translation - fixture->keyframes.back().translation).norm(),
            1e-9);
}

// The problem's first samples are sampled before the random ones, in order; one outside the
// region is skipped.
TEST(RrgPlannerTest, FirstSamplesComeBeforeRandomSamples) {
  auto fixture = MakeSurveyFixture();
  PlanningProblem problem = fixture->problem;
  const Eigen::Vector3d root = fixture->keyframes.back().translation;
  const Eigen::Vector3d inside = root - 1.0 * problem.region.axis_u;  // within max_edge_length
  const Eigen::Vector3d outside = problem.region.origin - 50.0 * problem.region.axis_u;
  problem.first_samples = {outside, inside};
  RrgPlanner planner(SmallEventOptions());
  ASSERT_TRUE(planner.Setup(problem).ok());
  ASSERT_TRUE(planner.Solve(TerminationCondition::Iterations(1)).ok());
  const int first_sampled = 1 + static_cast<int>(problem.lookahead.size());
  ASSERT_GT(planner.roadmap().num_vertices(), first_sampled);
  EXPECT_LT((planner.roadmap().vertex(first_sampled).pose.translation - inside).norm(), 1e-9);

  problem.first_samples = {Eigen::Vector3d(std::nan(""), 0.0, 0.0)};
  const Status invalid = planner.Setup(problem);
  EXPECT_EQ(invalid.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(invalid.message(), "first_samples[0]")) << invalid.message();
}

// An event's best revisit, handed to the next event as its first samples, is found again in the
// first iterations (the warm start the plugin's warm_start does between events).
TEST(RrgPlannerTest, TheBestRevisitsWaypointsWarmStartTheNextEvent) {
  auto fixture = MakeSurveyFixture();
  const RrgPlannerOptions options = NearThresholdOptions(fixture->problem);
  auto best = Plan(options, fixture->problem, 30);
  ASSERT_TRUE(best.ok()) << best.status().ToString();
  ASSERT_EQ(best->action, PlanAction::kRevisit);
  const std::vector<Eigen::Vector3d>& waypoints = best->best_revisit_waypoints;
  ASSERT_FALSE(waypoints.empty());
  for (const Eigen::Vector3d& waypoint : waypoints) {  // they are on the selected revisit
    double nearest = INFINITY;
    for (const Pose3& pose : best->revisit_path) {
      nearest = std::min(nearest, (pose.translation - waypoint).norm());
    }
    EXPECT_LT(nearest, 1e-9);
  }

  const int iterations = static_cast<int>(waypoints.size());
  PlanningProblem next = fixture->problem;
  next.first_samples = waypoints;
  // Compared by the search's own ranking, U of the P_L-weighted information (E[U], which the
  // reported cost uses, is sampled once registrations are many, so it carries sampling noise).
  double ranked[2];  // after `iterations` iterations: cold, warm
  for (int warm = 0; warm < 2; ++warm) {
    auto result = Plan(options, warm ? next : fixture->problem, iterations);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    ranked[warm] = result->weighted_uncertainty;
  }
  SCOPED_TRACE(::testing::Message() << waypoints.size() << " waypoints; weighted U cold " << ranked[0]
                                    << ", warm " << ranked[1] << ", 30 iterations "
                                    << best->weighted_uncertainty);
  EXPECT_LT(ranked[1], ranked[0]);
  EXPECT_LE(ranked[1], best->weighted_uncertainty * (1.0 + 1e-9));
}

// With a horizon, the candidates back on the nominal policy are scored by Ū_H, the mean U over
// the exploration after them (HorizonUtility): the costs the result reports are C = α Ū_H/U_upper
// + (1 − α) d/d_upper, and over new ground Ū_H is above U at the path's end.
TEST(RrgPlannerTest, AHorizonScoresTheExplorationAfterThePath) {
  auto fixture = MakeSurveyFixture();
  RrgPlannerOptions options = NearThresholdOptions(fixture->problem);
  auto without = Plan(options, fixture->problem, 30);
  ASSERT_TRUE(without.ok()) << without.status().ToString();
  EXPECT_EQ(without->horizon_uncertainty, 0.0);
  EXPECT_EQ(without->explore_horizon_uncertainty, 0.0);

  options.horizon_length = 5.0;
  auto with = Plan(options, fixture->problem, 30);
  ASSERT_TRUE(with.ok()) << with.status().ToString();
  SCOPED_TRACE(with->stats.ToString());
  const double a = options.alpha, u_upper = options.uncertainty_threshold;
  // Exploring is the same path either way: the same U at its end, scored over the horizon.
  EXPECT_NEAR(with->explore_uncertainty, without->explore_uncertainty,
              1e-12 * without->explore_uncertainty);
  EXPECT_GT(with->explore_horizon_uncertainty, with->explore_uncertainty);
  EXPECT_NEAR(with->explore_cost, a * with->explore_horizon_uncertainty / u_upper, 1e-12);
  EXPECT_NEAR(with->predicted_cost,
              a * with->horizon_uncertainty / u_upper +
                  (1.0 - a) * with->revisit_distance / options.max_revisit_distance,
              1e-12);
  EXPECT_LE(with->predicted_cost, with->explore_cost);
}

// With the policy after the look-ahead given, the horizon follows it and expects the
// registrations exploration will make there: the reduced and reference evaluators score it
// alike, and it carries less than the straight line over the same ground without them.
TEST(RrgPlannerTest, AHorizonAlongThePolicyExpectsItsRegistrations) {
  auto fixture = MakeSurveyFixture();
  PlanningProblem& problem = fixture->problem;
  RrgPlannerOptions options = NearThresholdOptions(problem);
  options.horizon_length = 3.0;
  options.alpha = 1.0;  // distance is free: a revisit that lowers Ū_H at all is taken
  auto straight = Plan(options, problem, 10);
  ASSERT_TRUE(straight.ok()) << straight.status().ToString();
  // The straight line continues the look-ahead's last step (−x), over the salient keyframes.
  const Pose3& last = problem.lookahead.back();
  problem.after_lookahead = std::vector<Pose3>{
      Pose3(Eigen::Vector3d(0.0, last.translation.y(), last.translation.z()), last.rotation)};
  PlanResult results[2];
  for (auto evaluator :
       {RrgPlannerOptions::Evaluator::kReduced, RrgPlannerOptions::Evaluator::kReference}) {
    options.evaluator = evaluator;
    auto result = Plan(options, problem, 10);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    results[evaluator == RrgPlannerOptions::Evaluator::kReduced ? 0 : 1] = *result;
  }
  EXPECT_EQ(results[0].action, results[1].action);
  EXPECT_EQ(results[0].action, PlanAction::kRevisit);  // a path off the chain, scored along it
  EXPECT_NEAR(results[0].explore_horizon_uncertainty, results[1].explore_horizon_uncertainty,
              1e-9 * results[1].explore_horizon_uncertainty);
  EXPECT_NEAR(results[0].horizon_uncertainty, results[1].horizon_uncertainty,
              1e-9 * results[1].horizon_uncertainty);
  EXPECT_NEAR(results[0].explore_uncertainty, straight->explore_uncertainty,
              1e-9 * straight->explore_uncertainty);
  EXPECT_LT(results[0].explore_horizon_uncertainty, 0.95 * straight->explore_horizon_uncertainty);
}

TEST(RrgPlannerTest, ReducedAndReferenceEvaluatorsGiveTheSamePlan) {
  auto fixture = MakeSurveyFixture();
  RrgPlannerOptions options = SmallEventOptions();
  options.uncertainty_threshold = 0.9 * ExploreUncertainty(fixture->problem);
  PlanResult results[2];
  for (auto evaluator :
       {RrgPlannerOptions::Evaluator::kReduced, RrgPlannerOptions::Evaluator::kReference}) {
    options.evaluator = evaluator;
    RrgPlanner planner(options);
    ASSERT_TRUE(planner.Setup(fixture->problem).ok());
    auto result = planner.Solve(TerminationCondition::Iterations(12));
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    results[evaluator == RrgPlannerOptions::Evaluator::kReduced ? 0 : 1] = *result;
  }
  EXPECT_EQ(results[0].action, results[1].action);
  EXPECT_NEAR(results[0].predicted_uncertainty, results[1].predicted_uncertainty,
              1e-9 * results[1].predicted_uncertainty);
  EXPECT_NEAR(results[0].explore_uncertainty, results[1].explore_uncertainty,
              1e-9 * results[1].explore_uncertainty);
  EXPECT_EQ(results[0].path.size(), results[1].path.size());
}

TEST(RrgPlannerTest, ExploresWhenNothingIsSalient) {
  SurveyFixtureOptions options;
  options.salient_x_end = 0.0;
  auto fixture = MakeSurveyFixture(options);
  RrgPlannerOptions planner_options = SmallEventOptions();
  planner_options.uncertainty_threshold = 0.9 * ExploreUncertainty(fixture->problem);
  RrgPlanner planner(planner_options);
  ASSERT_TRUE(planner.Setup(fixture->problem).ok());
  auto result = planner.Solve(TerminationCondition::Iterations(30));
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  SCOPED_TRACE(result->stats.ToString());
  EXPECT_EQ(result->action, PlanAction::kExplore);
  EXPECT_TRUE(result->revisit_path.empty());
  EXPECT_EQ(result->revisit_distance, 0.0);
}

// Σ expected registrations of the path through `vertices` (the current keyframe first), its edges
// made as the planner makes them: with each target's age after the distance along the path, or
// with the straight line.
double ExpectedOnPath(const PlanningProblem& problem, const RrgPlannerOptions& options,
                      const std::vector<Pose3>& vertices, bool along_path) {
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  EXPECT_TRUE(covariance.ok());
  auto proposer = LinkProposer::Create(&problem, &*covariance, options.max_links_per_pose,
                                       options.min_link_probability, options.link_order);
  EXPECT_TRUE(proposer.ok());
  double travelled = 0.0, sum = 0.0;
  for (size_t k = 1; k < vertices.size(); ++k) {
    auto edge = ComputeEdgeInformation(vertices[k - 1], vertices[k], options.pose_spacing, problem,
                                       *proposer, along_path ? travelled : LinkProposer::kStraightLine);
    EXPECT_TRUE(edge.ok());
    if (!edge.ok()) return std::nan("");
    sum += edge->expected_registrations();
    travelled += edge->length;
  }
  return sum;
}

// The fixture's problem with ages that the look-ahead's turn changes (keyframe i taken at time i).
PlanningProblem AgingProblem(const testing::SurveyFixture& fixture) {
  PlanningProblem problem = fixture.problem;
  problem.min_link_age = 8.0;
  problem.vehicle_speed = 1.0;  // the look-ahead turns: its distance outruns the straight line
  return problem;
}

// Step 2 scores the paths it compares with each target's age taken after the distance travelled
// along that path: the expected registrations of an exploring plan are those of its look-ahead
// edges re-made with the distance before each, not the roadmap's straight-line edges.
TEST(RrgPlannerTest, TheSelectedPathTakesAgesAfterTheDistanceAlongIt) {
  auto fixture = MakeSurveyFixture();
  const PlanningProblem problem = AgingProblem(*fixture);
  RrgPlannerOptions options = SmallEventOptions();
  options.alpha = 0.0;  // only distance counts: the plan explores
  std::vector<Pose3> chain = {problem.snapshot->mean(*problem.snapshot->IndexOf(problem.current_node))};
  chain.insert(chain.end(), problem.lookahead.begin(), problem.lookahead.end());
  const double along = ExpectedOnPath(problem, options, chain, true);
  const double straight = ExpectedOnPath(problem, options, chain, false);
  ASSERT_GT(std::abs(along - straight), 0.1) << "the check proves nothing: no target ages on a turn";
  auto plan = Plan(options, problem, 10);
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  ASSERT_EQ(plan->action, PlanAction::kExplore);
  EXPECT_NEAR(plan->expected_registrations, along, 1e-12);
  options.ages_along_path = false;
  auto roadmap_ages = Plan(options, problem, 10);
  ASSERT_TRUE(roadmap_ages.ok());
  EXPECT_NEAR(roadmap_ages->expected_registrations, straight, 1e-12);
  EXPECT_EQ(roadmap_ages->action, PlanAction::kExplore);
}

// The same for a revisit, the case the ages are for: its path out and back to the look-ahead,
// rebuilt from the plan's waypoints (sampled vertices carry the current keyframe's rotation; the
// last waypoint is where the revisit rejoins the look-ahead chain, which starts at the current
// keyframe).
TEST(RrgPlannerTest, ARevisitTakesAgesAfterTheDistanceAlongIt) {
  auto fixture = MakeSurveyFixture();
  const PlanningProblem problem = AgingProblem(*fixture);
  const RrgPlannerOptions options = NearThresholdOptions(problem);
  auto plan = Plan(options, problem, 30);
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  ASSERT_EQ(plan->action, PlanAction::kRevisit);
  const Pose3 current = problem.snapshot->mean(*problem.snapshot->IndexOf(problem.current_node));
  std::vector<Pose3> vertices = {current};
  for (const Eigen::Vector3d& waypoint : plan->best_revisit_waypoints) {
    vertices.emplace_back(waypoint, current.rotation);
  }
  std::vector<Pose3> chain = {current};  // the look-ahead chain's vertices, from the root
  chain.insert(chain.end(), problem.lookahead.begin(), problem.lookahead.end());
  size_t rejoin = chain.size();
  for (size_t k = 0; k < chain.size(); ++k) {
    if ((chain[k].translation - vertices.back().translation).norm() < 1e-12) rejoin = k;
  }
  ASSERT_LT(rejoin, chain.size()) << "the revisit does not end on the look-ahead chain";
  vertices.back() = chain[rejoin];
  vertices.insert(vertices.end(), chain.begin() + rejoin + 1, chain.end());
  const double along = ExpectedOnPath(problem, options, vertices, true);
  const double straight = ExpectedOnPath(problem, options, vertices, false);
  SCOPED_TRACE(::testing::Message() << "along the path " << along << ", straight line " << straight);
  ASSERT_GT(std::abs(along - straight), 0.1) << "the check proves nothing: no target ages on the way";
  EXPECT_NEAR(plan->expected_registrations, along, 1e-12);
}

}  // namespace
}  // namespace oasis
