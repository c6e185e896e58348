// RrgPlanner: the opportunistic sampling-based active SLAM planner (METHOD §5–6, Algorithm 1).
//
// A planning event grows a rapidly-exploring random graph over the survey region from the
// current pose; every edge's delta information is computed once when the edge is made; candidate
// paths propagate through the graph as a tree (PropagatePath: Λ' = Λ_P + Λ_e, d' = d_P + d_e and
// the terminating pose's uncertainty U'), pruned by the rules of METHOD §6. Cost
//     C(P) = α U(P)/U_upper + (1 − α) d(P)/d_upper
// (with horizon_length > 0, U of a candidate back on the nominal policy is Ū_H, the mean U over
// the exploration after it: docs/objective.md).
// Selection is two-step and opportunistic: among the candidates that end at the last look-ahead
// pose, take the lowest cost (preferring U ≤ U_upper); revisit only if that beats continuing to
// explore along the look-ahead chain. The search scores U of the P_L-weighted information; step 2
// and the predicted U use the expected U over the registrations' outcomes of the two paths it
// compares (expected_uncertainty_samples; docs/predictions.md §3), on their edges re-made with the
// targets' ages along each path (ages_along_path; §2d).
//
// Contract (OMPL's): Setup(problem), then Solve(termination) — anytime; a time budget that runs
// out gives the best plan so far with status kTimeout. The time budget and the stop flag are
// polled before every edge the roadmap makes and every candidate the queue propagates, so an
// event overruns its budget by at most one of those (an interrupted iteration leaves its
// remaining connections and candidates queued, and the next Solve finishes them before it samples
// again); the iteration budget counts whole iterations. Solve may be called again
// to continue; Clear() forgets the event. The same seed and iteration budget give the same plan.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "oasis/core/covariance_recovery.h"
#include "oasis/base/status.h"
#include "oasis/planning/candidate_tree.h"
#include "oasis/planning/expected_uncertainty.h"
#include "oasis/planning/horizon_utility.h"
#include "oasis/planning/link_proposal.h"
#include "oasis/planning/path_evaluator.h"
#include "oasis/planning/planner_stats.h"
#include "oasis/planning/planning_problem.h"
#include "oasis/planning/reduced_path_evaluator.h"
#include "oasis/planning/roadmap.h"
#include "oasis/planning/termination_condition.h"

namespace oasis {

struct RrgPlannerOptions {
  // Weight of uncertainty against revisit distance in C(P), [0, 1]. Default 0.9.
  double alpha = 0.9;
  // U_upper, the uncertainty to hold while exploring, in U's units (m-rad for D-optimality),
  // > 0. Default 1e-2.
  double uncertainty_threshold = 1e-2;
  // d_upper, the longest revisit allowed, metres, > 0. Default 40.
  double max_revisit_distance = 40.0;
  // β, candidates kept per vertex, ≥ 1. Default 20.
  int max_candidates_per_vertex = 20;
  // η, the longest edge made by steering toward a sample, metres, > 0. Default 2.
  double max_edge_length = 2.0;
  // RRG connection radius, metres, ≥ max_edge_length. Default 3.
  double near_radius = 3.0;
  // Δd, the spacing of virtual poses along edges (the keyframe spacing), metres, > 0. Default 0.5.
  double pose_spacing = 0.5;
  // n_plink, registrations proposed per virtual pose, ≥ 0. Default 2.
  int max_links_per_pose = 2;
  // Proposed registrations less likely to succeed than this are not counted (our choice: the
  // expected information P_L·Λ of many hopeless registrations on featureless images would
  // otherwise add up to that of a real loop closure). [0, 1]. Default 0.1.
  double min_link_probability = 0.1;
  // Which targets the robot's SLAM tries, so the planner expects those (LinkOrder). Default
  // kGainTimesSaliency (METHOD §4).
  LinkOrder link_order = LinkOrder::kGainTimesSaliency;
  UtilityCriterion utility = UtilityCriterion::kDeterminant;
  // How candidates are evaluated: kReduced (default) extends each candidate's reduced state by
  // its last edge, at a cost independent of the map size; kReference factorizes Λ_path per
  // candidate (the paper's method, the oracle). Both are exact.
  enum class Evaluator { kReduced, kReference };
  Evaluator evaluator = Evaluator::kReduced;
  // Outcome samples for the expected uncertainty of the two paths the event chooses between (the
  // best revisit and exploring; ExpectedPathUncertainty: exact by enumeration up to
  // log2(samples) uncertain registrations). The search ranks candidates by U of the P_L-weighted
  // information (METHOD §5); step 2 of the selection and the predicted U use E[U] over the
  // registrations' outcomes. 0: E[U] is not computed and the weighted U is used throughout (the
  // paper's method). Default 64 (our choice), range [0, 1e6].
  int expected_uncertainty_samples = 64;
  // With expected_uncertainty_samples > 0, the two paths step 2 compares have their edges re-made
  // with each target's age taken where the robot is on that path (the distance travelled along it;
  // LinkProposer::Propose), and the selected path's expected registrations are counted on them.
  // A roadmap edge is shared by every path through it, so the search itself takes the straight
  // line, the least distance any path travels: a target too young for the straight line may be
  // old enough for a revisit that loops back (docs/predictions.md §2d). Default true.
  bool ages_along_path = true;
  // Pruning rules (METHOD §6); a candidate that only travelled the look-ahead chain is never pruned.
  bool prune_dominated = true;   // drop P' if another candidate at its vertex has U ≤ and d ≤
  bool prune_by_cost_bound = true;  // drop P' if (1 − α) d/d_upper alone exceeds exploring's cost
  // The objective's horizon (docs/objective.md), metres, finite, ≥ 0. With a horizon, a candidate
  // back on the nominal policy is scored by Ū_H, the mean U over this much exploration after
  // it (HorizonUtility), in place of U at its end: C = α Ū_H/U_upper + (1 − α) d/d_upper. The
  // horizon follows PlanningProblem::after_lookahead, with its registrations, when the host gives
  // it, else a straight line over new ground. 0: U at the end of the look-ahead (METHOD §5, the
  // paper's objective). Default 0.
  double horizon_length = 0.0;
  // Seed of the sampler.
  std::uint32_t seed = 1;

  // InvalidArgument naming the first invalid field and its value.
  Status Validate() const;
};

enum class PlannerStatus {
  kIterationsDone,  // the iteration budget was spent
  kTimeout,         // the time budget ran out: the best plan so far
  kStopped,         // the external stop flag was raised: the best plan so far
};
const char* ToString(PlannerStatus status);
// "reduced" / "reference" (config keys, flags), and back: InvalidArgument naming the text.
const char* ToString(RrgPlannerOptions::Evaluator evaluator);
StatusOr<RrgPlannerOptions::Evaluator> ParseEvaluator(std::string_view text);

struct PlanResult {
  PlannerStatus status = PlannerStatus::kIterationsDone;
  PlanAction action = PlanAction::kExplore;
  // The selected path's poses after the current pose, to the last look-ahead pose.
  std::vector<Pose3> path;
  // Its off-policy part (empty when exploring): the revisit, ending back at the current pose.
  std::vector<Pose3> revisit_path;
  // U at the end of the selected path: E[U] over its registrations' outcomes (U of the
  // P_L-weighted information when expected_uncertainty_samples is 0).
  double predicted_uncertainty = 0.0;
  double weighted_uncertainty = 0.0;   // U of the P_L-weighted information, the search's ranking
  double predicted_cost = 0.0;
  double predicted_length = 0.0;       // metres, the selected path
  double revisit_distance = 0.0;       // d(P)
  double explore_uncertainty = 0.0;    // U (as predicted_uncertainty) and C of continuing to explore
  double explore_cost = 0.0;
  // Σ P_L along the selected path, each times its pose's share of a keyframe, faint attempts
  // included (EdgeInformation::expected_registrations).
  double expected_registrations = 0.0;
  // With a horizon (horizon_length > 0): E[Ū_H] after the selected path and after exploring, the
  // U the costs score; 0 without one.
  double horizon_uncertainty = 0.0;
  double explore_horizon_uncertainty = 0.0;
  // The roadmap vertices off the look-ahead chain of the event's best revisit, in path order,
  // whether or not it was selected (empty when no revisit reached the goal): the next event's
  // PlanningProblem::first_samples.
  std::vector<Eigen::Vector3d> best_revisit_waypoints;
  PlannerStats stats;
};

class RrgPlanner {
 public:
  explicit RrgPlanner(RrgPlannerOptions options = {});

  // Validates the options and the problem (errors name the field) and prepares the event:
  // factorizes the snapshot once for the link proposer. Replaces any earlier event.
  Status Setup(PlanningProblem problem);
  // FailedPrecondition before Setup; InvalidArgument for an invalid termination condition.
  StatusOr<PlanResult> Solve(const TerminationCondition& condition);
  // Forgets the event (Setup is needed again).
  void Clear();

  bool is_set_up() const { return problem_ != nullptr; }
  const RrgPlannerOptions& options() const { return options_; }
  const Roadmap& roadmap() const { return roadmap_; }
  const CandidateTree& candidates() const { return candidates_; }

 private:
  struct QueueItem {
    int candidate;
    int edge;  // −1: every edge out of the candidate's vertex
  };

  Status Initialize();
  Status Iterate();
  Status SampleVertex();
  Eigen::Vector2d NextSampleCoordinates();
  Status Connect(int from, int to, bool on_chain);
  Status ProcessQueue();
  Status Propagate(int candidate, int edge);
  StatusOr<PathUncertainty> Evaluate(int candidate);
  StatusOr<double> HorizonScore(int candidate, const Matrix6d& terminal) const;
  bool AdmitAtVertex(int candidate);
  double Cost(double uncertainty, double revisit_distance) const;
  void UpdateBest(int candidate);
  // A candidate's path as step 2 scores it: the roadmap's edges, or, with ages_along_path, the
  // same edges re-made for this path (`remade` owns them; `edges` points into it or the roadmap).
  struct SelectionPath {
    std::vector<EdgeInformation> remade;
    std::vector<const EdgeInformation*> edges;
    double expected_registrations() const;
  };
  StatusOr<SelectionPath> PathForSelection(int candidate) const;
  // E[U] of a candidate's path (its weighted U when expected_uncertainty_samples is 0).
  struct ExpectedScores {
    double uncertainty;  // E[U] at the end of the path
    double score;        // what the cost scores: E[Ū_H] with a horizon, else E[U]
  };
  StatusOr<ExpectedScores> ExpectedUncertainty(int candidate, const SelectionPath& path) const;
  StatusOr<PlanResult> MakeResult(PlannerStatus status) const;
  double ElapsedSeconds() const;
  // The running Solve's time budget is spent or its stop flag raised (never during Initialize).
  bool Interrupted() const { return running_ != nullptr && running_->Interrupted(); }

  RrgPlannerOptions options_;
  std::unique_ptr<PlanningProblem> problem_;
  std::unique_ptr<CovarianceRecovery> covariance_;
  std::unique_ptr<LinkProposer> proposer_;
  std::unique_ptr<HorizonUtility> horizon_;  // null when horizon_length is 0
  std::unique_ptr<ReferencePathEvaluator> reference_;
  std::unique_ptr<ReducedPathEvaluator> reduced_;
  // Per candidate: its reduced state (kReduced only).
  std::vector<std::shared_ptr<const ReducedPathState>> states_;
  std::mt19937 rng_;
  size_t first_samples_used_ = 0;  // PlanningProblem::first_samples taken so far
  int iteration_under_way_ = 0;    // counted from 1 over the event (PlannerStats::iterations_to_best)

  Roadmap roadmap_;
  CandidateTree candidates_;
  std::deque<QueueItem> queue_;
  std::deque<std::pair<int, int>> pending_connections_;  // (near vertex, new vertex) still to connect
  bool initialized_ = false;
  int goal_vertex_ = -1;         // the last look-ahead vertex
  int explore_candidate_ = -1;   // the chain-only candidate at the goal
  int best_candidate_ = -1;      // the best revisit candidate at the goal so far
  double max_cost_ = 0.0;        // ComputeMaxCost: exploring's cost
  PlannerStats stats_;
  TerminationCondition::Clock::time_point solve_start_;
  const TerminationCondition* running_ = nullptr;  // during Solve's iterations
  double seconds_before_solve_ = 0.0;  // time spent in earlier Solve calls of this event
};

}  // namespace oasis
