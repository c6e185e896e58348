#include "oasis/planning/rrg_planner.h"

#include <chrono>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "oasis/base/enum_text.h"

namespace oasis {

Status RrgPlannerOptions::Validate() const {
  std::ostringstream message;
  message << "RrgPlannerOptions.";
  auto invalid = [&](const char* field, double value, const char* range) {
    message << field << " must be " << range << ", got " << value;
    return InvalidArgumentError(message.str());
  };
  if (!(alpha >= 0.0 && alpha <= 1.0)) return invalid("alpha", alpha, "in [0, 1]");
  if (!(uncertainty_threshold > 0.0 && std::isfinite(uncertainty_threshold))) {
    return invalid("uncertainty_threshold", uncertainty_threshold, "positive");
  }
  if (!(max_revisit_distance > 0.0 && std::isfinite(max_revisit_distance))) {
    return invalid("max_revisit_distance", max_revisit_distance, "positive");
  }
  if (max_candidates_per_vertex < 1) {
    return invalid("max_candidates_per_vertex", max_candidates_per_vertex, ">= 1");
  }
  if (!(max_edge_length > 0.0 && std::isfinite(max_edge_length))) {
    return invalid("max_edge_length", max_edge_length, "positive");
  }
  if (!(near_radius >= max_edge_length && std::isfinite(near_radius))) {
    return invalid("near_radius", near_radius, ">= max_edge_length");
  }
  if (!(pose_spacing > 0.0 && std::isfinite(pose_spacing))) {
    return invalid("pose_spacing", pose_spacing, "positive");
  }
  if (max_links_per_pose < 0) return invalid("max_links_per_pose", max_links_per_pose, ">= 0");
  if (!(min_link_probability >= 0.0 && min_link_probability <= 1.0)) {
    return invalid("min_link_probability", min_link_probability, "in [0, 1]");
  }
  if (expected_uncertainty_samples < 0 || expected_uncertainty_samples > 1000000) {
    return invalid("expected_uncertainty_samples", expected_uncertainty_samples, "in [0, 1e6]");
  }
  if (!(horizon_length >= 0.0 && std::isfinite(horizon_length))) {
    return invalid("horizon_length", horizon_length, "finite and >= 0");
  }
  return Status::Ok();
}

const char* ToString(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::kIterationsDone: return "iterations done";
    case PlannerStatus::kTimeout: return "timeout";
    case PlannerStatus::kStopped: return "stopped";
  }
  return "unknown";
}

namespace {
constexpr EnumName<RrgPlannerOptions::Evaluator> kEvaluatorNames[] = {
    {RrgPlannerOptions::Evaluator::kReduced, "reduced"},
    {RrgPlannerOptions::Evaluator::kReference, "reference"}};
}  // namespace

const char* ToString(RrgPlannerOptions::Evaluator evaluator) {
  return NameOf(kEvaluatorNames, evaluator);
}
StatusOr<RrgPlannerOptions::Evaluator> ParseEvaluator(std::string_view text) {
  return ParseEnum(kEvaluatorNames, text, "evaluator");
}

RrgPlanner::RrgPlanner(RrgPlannerOptions options) : options_(options), rng_(options.seed) {}

void RrgPlanner::Clear() {
  problem_.reset();
  proposer_.reset();
  horizon_.reset();
  covariance_.reset();
  reference_.reset();
  reduced_.reset();
  states_.clear();
  roadmap_.Clear();
  candidates_.Clear();
  queue_.clear();
  pending_connections_.clear();
  initialized_ = false;
  goal_vertex_ = explore_candidate_ = best_candidate_ = -1;
  max_cost_ = 0.0;
  stats_ = PlannerStats();
  seconds_before_solve_ = 0.0;
  first_samples_used_ = 0;
  iteration_under_way_ = 0;
  rng_.seed(options_.seed);
}

namespace {
double SecondsSince(TerminationCondition::Clock::time_point start) {
  return std::chrono::duration<double>(TerminationCondition::Clock::now() - start).count();
}
}  // namespace

namespace {

// The nominal policy's poses (look-ahead and after it) are discretized every pose_spacing metres,
// each discrete pose holding its links: a policy this many times pose_spacing long would take
// gigabytes (a look-ahead pose 10⁶ m away took > 3 GB), so it is refused instead.
constexpr double kMaxPolicyPoses = 20000.0;

Status CheckPolicyLength(const PlanningProblem& problem, double pose_spacing) {
  Eigen::Vector3d previous = problem.snapshot->position(*problem.snapshot->IndexOf(problem.current_node));
  double length = 0.0;
  for (const Pose3& pose : problem.lookahead) {
    length += (pose.translation - previous).norm();
    previous = pose.translation;
  }
  for (size_t k = 0; problem.after_lookahead && k < problem.after_lookahead->size(); ++k) {
    length += ((*problem.after_lookahead)[k].translation - previous).norm();
    previous = (*problem.after_lookahead)[k].translation;
  }
  if (length / pose_spacing > kMaxPolicyPoses) {
    return InvalidArgumentError("PlanningProblem: the nominal policy (look-ahead and after it) is " +
                                std::to_string(length) + " m long, more than " +
                                std::to_string(static_cast<int>(kMaxPolicyPoses)) + " poses at pose_spacing " +
                                std::to_string(pose_spacing) + " m");
  }
  return Status::Ok();
}

}  // namespace

Status RrgPlanner::Setup(PlanningProblem problem) {
  Clear();
  const auto start = TerminationCondition::Clock::now();
  OASIS_RETURN_IF_ERROR(options_.Validate());
  OASIS_RETURN_IF_ERROR(problem.Validate());
  OASIS_RETURN_IF_ERROR(CheckPolicyLength(problem, options_.pose_spacing));
  auto problem_copy = std::make_unique<PlanningProblem>(std::move(problem));
  OASIS_ASSIGN_OR_RETURN(CovarianceRecovery covariance,
                         CovarianceRecovery::Create(problem_copy->snapshot));
  auto covariance_ptr = std::make_unique<CovarianceRecovery>(std::move(covariance));
  OASIS_ASSIGN_OR_RETURN(LinkProposer proposer,
                         LinkProposer::Create(problem_copy.get(), covariance_ptr.get(),
                                              options_.max_links_per_pose,
                                              options_.min_link_probability,
                                              options_.link_order));
  if (options_.evaluator == RrgPlannerOptions::Evaluator::kReduced) {
    OASIS_ASSIGN_OR_RETURN(ReducedPathEvaluator evaluator,
                           ReducedPathEvaluator::Create(covariance_ptr.get(),
                                                        problem_copy->current_node,
                                                        options_.utility));
    reduced_ = std::make_unique<ReducedPathEvaluator>(std::move(evaluator));
  } else {
    OASIS_ASSIGN_OR_RETURN(ReferencePathEvaluator evaluator,
                           ReferencePathEvaluator::Create(problem_copy->snapshot,
                                                          problem_copy->current_node,
                                                          options_.utility));
    reference_ = std::make_unique<ReferencePathEvaluator>(std::move(evaluator));
  }
  if (options_.horizon_length > 0.0) {
    OASIS_ASSIGN_OR_RETURN(HorizonUtility horizon,
                           HorizonUtility::Create(*problem_copy, options_.horizon_length,
                                                  options_.utility, &proposer));
    if (reduced_ != nullptr) {
      for (const EdgeInformation& step : horizon.steps()) {
        OASIS_RETURN_IF_ERROR(reduced_->Prepare(step));
      }
    }
    horizon_ = std::make_unique<HorizonUtility>(std::move(horizon));
  }
  problem_ = std::move(problem_copy);
  covariance_ = std::move(covariance_ptr);
  proposer_ = std::make_unique<LinkProposer>(std::move(proposer));
  stats_.setup_seconds = SecondsSince(start);
  return Status::Ok();
}

double RrgPlanner::ElapsedSeconds() const {
  return seconds_before_solve_ + SecondsSince(solve_start_);
}

double RrgPlanner::Cost(double uncertainty, double revisit_distance) const {
  return options_.alpha * uncertainty / options_.uncertainty_threshold +
         (1.0 - options_.alpha) * revisit_distance / options_.max_revisit_distance;
}

Status RrgPlanner::Connect(int from, int to, bool on_chain) {
  auto start = TerminationCondition::Clock::now();
  OASIS_ASSIGN_OR_RETURN(EdgeInformation information,
                         ComputeEdgeInformation(roadmap_.vertex(from).pose, roadmap_.vertex(to).pose,
                                                options_.pose_spacing, *problem_, *proposer_));
  stats_.edge_seconds += SecondsSince(start);
  start = TerminationCondition::Clock::now();
  if (reduced_ != nullptr) OASIS_RETURN_IF_ERROR(reduced_->Prepare(information));
  stats_.keyframe_covariance_seconds += SecondsSince(start);
  const int edge = roadmap_.AddEdge(from, to, on_chain, std::move(information));
  // Candidates already at `from` continue along the new edge.
  for (int c : roadmap_.vertex(from).candidates) {
    if (!candidates_[c].pruned) queue_.push_back({c, edge});
  }
  return Status::Ok();
}

// The root, the look-ahead chain, and exploring's cost (ComputeMaxCost).
Status RrgPlanner::Initialize() {
  const InformationSnapshot& snapshot = *problem_->snapshot;
  const int current = *snapshot.IndexOf(problem_->current_node);
  roadmap_.AddVertex(snapshot.mean(current), 0);
  Candidate root;
  if (reduced_ != nullptr) states_.push_back(reduced_->Root());
  OASIS_ASSIGN_OR_RETURN(const PathUncertainty at_root,
                         reduced_ != nullptr ? reduced_->Uncertainty(*states_.front())
                                             : reference_->Evaluate({}));
  root.uncertainty = root.score = at_root.uncertainty;
  root.cost = Cost(root.score, 0.0);
  roadmap_.mutable_vertex(0).candidates.push_back(candidates_.Add(root));
  for (size_t k = 0; k < problem_->lookahead.size(); ++k) {
    const int vertex = roadmap_.AddVertex(problem_->lookahead[k], static_cast<int>(k) + 1);
    OASIS_RETURN_IF_ERROR(Connect(vertex - 1, vertex, /*on_chain=*/true));
  }
  goal_vertex_ = roadmap_.num_vertices() - 1;
  max_cost_ = std::numeric_limits<double>::infinity();
  OASIS_RETURN_IF_ERROR(ProcessQueue());
  for (int c : roadmap_.vertex(goal_vertex_).candidates) {
    if (candidates_[c].explores()) explore_candidate_ = c;
  }
  if (explore_candidate_ < 0) return InternalError("the look-ahead chain produced no candidate");
  max_cost_ = candidates_[explore_candidate_].cost;
  initialized_ = true;
  return Status::Ok();
}

// One RRG iteration: sample, extend the nearest vertex toward it, connect the near vertices both
// ways, and propagate the candidates the new edges open up. An iteration interrupted among its
// connections leaves the rest pending: the next call makes them before it samples again.
Status RrgPlanner::Iterate() {
  if (pending_connections_.empty()) OASIS_RETURN_IF_ERROR(SampleVertex());
  while (!pending_connections_.empty()) {
    if (Interrupted()) return Status::Ok();
    const auto [neighbour, added] = pending_connections_.front();
    OASIS_RETURN_IF_ERROR(Connect(neighbour, added, /*on_chain=*/false));
    OASIS_RETURN_IF_ERROR(Connect(added, neighbour, /*on_chain=*/false));
    pending_connections_.pop_front();
  }
  return ProcessQueue();
}

// Region coordinates of the next sample: the next of the problem's first samples that lies in
// the region, else a uniform draw.
Eigen::Vector2d RrgPlanner::NextSampleCoordinates() {
  const SurveyRegion& region = problem_->region;
  while (first_samples_used_ < problem_->first_samples.size()) {
    const Eigen::Vector3d& sample = problem_->first_samples[first_samples_used_++];
    if (region.Contains(sample)) return region.CoordinatesOf(sample);
  }
  // v before u, in two statements: the order of the draws is fixed whatever the compiler.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double b = unit(rng_) * region.length_v;
  const double a = unit(rng_) * region.length_u;
  return Eigen::Vector2d(a, b);
}

// Adds the vertex a sample extends to and queues its connections to its near vertices.
Status RrgPlanner::SampleVertex() {
  const SurveyRegion& region = problem_->region;
  const Pose3& root = roadmap_.vertex(0).pose;
  // Samples keep the root's attitude and its offset from the region's plane (its depth, or its
  // stand-off from the hull).
  const Eigen::Vector2d root_ab = region.CoordinatesOf(root.translation);
  const Eigen::Vector3d offset = root.translation - region.PointAt(root_ab.x(), root_ab.y());
  const Eigen::Vector2d ab = NextSampleCoordinates();
  const Eigen::Vector3d sample = region.PointAt(ab.x(), ab.y()) + offset;

  const int nearest = roadmap_.Nearest(sample);
  Eigen::Vector3d step = sample - roadmap_.vertex(nearest).pose.translation;
  const double distance = step.norm();
  if (distance < 1e-3) return Status::Ok();
  if (distance > options_.max_edge_length) step *= options_.max_edge_length / distance;
  const int added =
      roadmap_.AddVertex(Pose3(roadmap_.vertex(nearest).pose.translation + step, root.rotation), -1);

  const Eigen::Vector3d position = roadmap_.vertex(added).pose.translation;
  pending_connections_.push_back({nearest, added});
  for (int v : roadmap_.Near(position, options_.near_radius, {nearest, added})) {
    pending_connections_.push_back({v, added});
  }
  return Status::Ok();
}

Status RrgPlanner::ProcessQueue() {
  while (!queue_.empty()) {
    if (Interrupted()) return Status::Ok();  // the rest stays queued
    const QueueItem item = queue_.front();
    queue_.pop_front();
    ++stats_.candidates_processed;
    if (candidates_[item.candidate].pruned) continue;
    if (item.edge >= 0) {
      OASIS_RETURN_IF_ERROR(Propagate(item.candidate, item.edge));
      continue;
    }
    // Copy: propagation may add edges to no vertex, but candidates_ may grow (references move).
    const std::vector<int> out_edges = roadmap_.vertex(candidates_[item.candidate].vertex).out_edges;
    for (size_t k = 0; k < out_edges.size(); ++k) {
      if (candidates_[item.candidate].pruned) break;
      if (Interrupted()) {  // the candidate's remaining edges go back on the queue
        for (size_t rest = out_edges.size(); rest-- > k;) {
          queue_.push_front({item.candidate, out_edges[rest]});
        }
        return Status::Ok();
      }
      OASIS_RETURN_IF_ERROR(Propagate(item.candidate, out_edges[k]));
    }
  }
  return Status::Ok();
}

// PropagatePath: P' = P + e, pruned before its (expensive) uncertainty when its distance alone
// rules it out.
Status RrgPlanner::Propagate(int parent_index, int edge_index) {
  ++stats_.candidates_propagated;
  const RoadmapEdge& edge = roadmap_.edge(edge_index);
  const Candidate parent = candidates_[parent_index];
  Candidate child;
  child.parent = parent_index;
  child.edge = edge_index;
  child.vertex = edge.to;
  child.revisit_distance = parent.revisit_distance + (edge.on_chain ? 0.0 : edge.information.length);
  child.path_length = parent.path_length + edge.information.length;
  if (child.revisit_distance > options_.max_revisit_distance) return Status::Ok();
  if (options_.prune_by_cost_bound &&
      (1.0 - options_.alpha) * child.revisit_distance / options_.max_revisit_distance > max_cost_) {
    return Status::Ok();
  }
  const int index = candidates_.Add(child);
  const auto start = TerminationCondition::Clock::now();
  auto evaluated = Evaluate(index);
  stats_.evaluation_seconds += SecondsSince(start);
  if (!evaluated.ok()) return evaluated.status().WithContext("evaluating a candidate path");
  Candidate& added = candidates_[index];
  added.uncertainty = added.score = evaluated->uncertainty;
  if (horizon_ != nullptr && added.vertex == goal_vertex_) {  // back on the nominal policy
    OASIS_ASSIGN_OR_RETURN(added.score, HorizonScore(index, evaluated->covariance));
  }
  added.cost = Cost(added.score, child.revisit_distance);
  if (!AdmitAtVertex(index)) {
    candidates_[index].pruned = true;
    if (reduced_ != nullptr) states_[index].reset();  // a pruned candidate is never extended
    return Status::Ok();
  }
  queue_.push_back({index, -1});
  if (child.vertex == goal_vertex_) UpdateBest(index);
  return Status::Ok();
}

// U of a new candidate: its parent's reduced state extended by its edge, or (kReference) Λ_path
// of its whole path factorized.
StatusOr<PathUncertainty> RrgPlanner::Evaluate(int index) {
  const Candidate& candidate = candidates_[index];
  const EdgeInformation& edge = roadmap_.edge(candidate.edge).information;
  if (reduced_ != nullptr) {
    OASIS_ASSIGN_OR_RETURN(auto state, reduced_->Extend(*states_[candidate.parent], edge));
    states_.resize(candidates_.size());
    states_[index] = std::move(state);
    return reduced_->Uncertainty(*states_[index]);
  }
  std::vector<const EdgeInformation*> path;
  for (int e : candidates_.EdgesOf(index)) path.push_back(&roadmap_.edge(e).information);
  return reference_->Evaluate(path);
}

// Ū_H of a candidate at the goal (docs/objective.md): by the 6 × 6 recursion from its terminating
// covariance over new ground, else its state carried along the horizon's steps.
StatusOr<double> RrgPlanner::HorizonScore(int index, const Matrix6d& terminal) const {
  if (!horizon_->has_registrations()) return horizon_->MeanUncertainty(terminal);
  if (reduced_ != nullptr) return horizon_->MeanAfter(*reduced_, *states_[index]);
  std::vector<const EdgeInformation*> path;
  for (int e : candidates_.EdgesOf(index)) path.push_back(&roadmap_.edge(e).information);
  return horizon_->MeanAlong(*reference_, path, horizon_->step_pointers());
}

// The vertex rules of METHOD §6: dominance in (U, d) and at most β candidates per vertex. A
// candidate that only travelled the look-ahead chain is never dropped.
bool RrgPlanner::AdmitAtVertex(int index) {
  RoadmapVertex& vertex = roadmap_.mutable_vertex(candidates_[index].vertex);
  const Candidate& candidate = candidates_[index];
  if (options_.prune_dominated && !candidate.explores()) {
    for (int other : vertex.candidates) {
      const Candidate& existing = candidates_[other];
      if (!existing.pruned && existing.score <= candidate.score &&
          existing.revisit_distance <= candidate.revisit_distance) {
        return false;
      }
    }
    for (int other : vertex.candidates) {
      Candidate& existing = candidates_[other];
      if (!existing.pruned && !existing.explores() && candidate.score <= existing.score &&
          candidate.revisit_distance <= existing.revisit_distance) {
        existing.pruned = true;
        if (reduced_ != nullptr) states_[other].reset();
      }
    }
  }
  vertex.candidates.push_back(index);
  // β: drop the costliest revisit candidates beyond the limit — not at the goal, which has no
  // edges out (nothing to save) and where selection ranks U ≤ U_upper before cost.
  if (candidates_[index].vertex == goal_vertex_) return !candidates_[index].pruned;
  std::vector<int> alive;
  for (int c : vertex.candidates) {
    if (!candidates_[c].pruned && !candidates_[c].explores()) alive.push_back(c);
  }
  if (static_cast<int>(alive.size()) > options_.max_candidates_per_vertex) {
    std::stable_sort(alive.begin(), alive.end(),
                     [this](int a, int b) { return candidates_[a].cost < candidates_[b].cost; });
    for (size_t k = options_.max_candidates_per_vertex; k < alive.size(); ++k) {
      candidates_[alive[k]].pruned = true;
      if (reduced_ != nullptr) states_[alive[k]].reset();
    }
  }
  return !candidates_[index].pruned;
}

// Step 1 of the selection: among revisits at the goal, prefer U ≤ U_upper, then the lowest cost.
void RrgPlanner::UpdateBest(int index) {
  const Candidate& candidate = candidates_[index];
  if (candidate.explores()) return;
  auto key = [this](const Candidate& c) {
    return std::make_pair(c.uncertainty > options_.uncertainty_threshold, c.cost);
  };
  if (best_candidate_ >= 0 && !(key(candidate) < key(candidates_[best_candidate_]))) return;
  best_candidate_ = index;
  stats_.seconds_to_best = ElapsedSeconds();
  stats_.iterations_to_best = iteration_under_way_;
}

double RrgPlanner::SelectionPath::expected_registrations() const {
  double sum = 0.0;
  for (const EdgeInformation* edge : edges) sum += edge->expected_registrations();
  return sum;
}

StatusOr<RrgPlanner::SelectionPath> RrgPlanner::PathForSelection(int index) const {
  SelectionPath path;
  const std::vector<int> edges = candidates_.EdgesOf(index);
  const bool remake = options_.ages_along_path && options_.expected_uncertainty_samples > 0;
  if (remake) {
    path.remade.reserve(edges.size());  // `edges` points into it: no reallocation
    double travelled = 0.0;  // from the current keyframe to the edge's tail, along this path
    for (int e : edges) {
      const RoadmapEdge& edge = roadmap_.edge(e);
      OASIS_ASSIGN_OR_RETURN(EdgeInformation information,
                             ComputeEdgeInformation(roadmap_.vertex(edge.from).pose,
                                                    roadmap_.vertex(edge.to).pose,
                                                    options_.pose_spacing, *problem_, *proposer_,
                                                    travelled));
      travelled += information.length;
      path.remade.push_back(std::move(information));
      path.edges.push_back(&path.remade.back());
    }
  } else {
    for (int e : edges) path.edges.push_back(&roadmap_.edge(e).information);
  }
  return path;
}

StatusOr<RrgPlanner::ExpectedScores> RrgPlanner::ExpectedUncertainty(
    int index, const SelectionPath& selection) const {
  if (options_.expected_uncertainty_samples == 0) {
    return ExpectedScores{candidates_[index].uncertainty, candidates_[index].score};
  }
  const std::vector<const EdgeInformation*>& path = selection.edges;
  ExpectedUncertaintyOptions expectation;
  expectation.max_samples = options_.expected_uncertainty_samples;
  expectation.seed = options_.seed;
  expectation.horizon = horizon_.get();
  const PathEvaluator& evaluator =
      reduced_ != nullptr ? static_cast<const PathEvaluator&>(*reduced_) : *reference_;
  OASIS_ASSIGN_OR_RETURN(const ExpectedUncertaintyResult expected,
                         ExpectedPathUncertainty(evaluator, path, *problem_, expectation));
  return ExpectedScores{expected.expected,
                        horizon_ != nullptr ? expected.expected_horizon : expected.expected};
}

StatusOr<PlanResult> RrgPlanner::MakeResult(PlannerStatus status) const {
  PlanResult result;
  result.status = status;
  const Candidate& explore = candidates_[explore_candidate_];
  OASIS_ASSIGN_OR_RETURN(SelectionPath explore_path, PathForSelection(explore_candidate_));
  OASIS_ASSIGN_OR_RETURN(const ExpectedScores exploring,
                         ExpectedUncertainty(explore_candidate_, explore_path));
  result.explore_uncertainty = exploring.uncertainty;
  result.explore_cost = Cost(exploring.score, explore.revisit_distance);
  // Step 2: revisit only if it beats exploring, both scored by their expected U (or Ū_H).
  int selected = explore_candidate_;
  ExpectedScores selected_scores = exploring;
  double selected_cost = result.explore_cost;
  SelectionPath selected_path = std::move(explore_path);
  if (best_candidate_ >= 0) {
    OASIS_ASSIGN_OR_RETURN(SelectionPath revisit_path, PathForSelection(best_candidate_));
    OASIS_ASSIGN_OR_RETURN(const ExpectedScores revisiting,
                           ExpectedUncertainty(best_candidate_, revisit_path));
    const double revisit_cost =
        Cost(revisiting.score, candidates_[best_candidate_].revisit_distance);
    if (revisit_cost < result.explore_cost) {
      selected = best_candidate_;
      selected_scores = revisiting;
      selected_cost = revisit_cost;
      selected_path = std::move(revisit_path);
      result.action = PlanAction::kRevisit;
    }
  }
  if (horizon_ != nullptr) {
    result.horizon_uncertainty = selected_scores.score;
    result.explore_horizon_uncertainty = exploring.score;
  }
  const double selected_uncertainty = selected_scores.uncertainty;
  const Candidate& chosen = candidates_[selected];
  const std::vector<int> edges = candidates_.EdgesOf(selected);
  int last_revisit_edge = -1;
  for (size_t k = 0; k < edges.size(); ++k) {
    if (!roadmap_.edge(edges[k]).on_chain) last_revisit_edge = static_cast<int>(k);
  }
  for (size_t k = 0; k < edges.size(); ++k) {
    const EdgeInformation& information = roadmap_.edge(edges[k]).information;
    result.path.insert(result.path.end(), information.poses.begin(), information.poses.end());
    if (static_cast<int>(k) <= last_revisit_edge) {
      result.revisit_path.insert(result.revisit_path.end(), information.poses.begin(),
                                 information.poses.end());
    }
  }
  result.expected_registrations = selected_path.expected_registrations();
  if (best_candidate_ >= 0) {
    for (int e : candidates_.EdgesOf(best_candidate_)) {
      const RoadmapEdge& edge = roadmap_.edge(e);
      if (!edge.on_chain) result.best_revisit_waypoints.push_back(roadmap_.vertex(edge.to).pose.translation);
    }
  }
  result.predicted_uncertainty = selected_uncertainty;
  result.weighted_uncertainty = chosen.uncertainty;
  result.predicted_cost = selected_cost;
  result.predicted_length = chosen.path_length;
  result.revisit_distance = chosen.revisit_distance;
  result.stats = stats_;
  result.stats.action = result.action;
  result.stats.predicted_uncertainty = selected_uncertainty;
  result.stats.predicted_length = chosen.path_length;
  if (selected == explore_candidate_) {
    result.stats.seconds_to_best = 0.0;
    result.stats.iterations_to_best = 0;
  }
  return result;
}

StatusOr<PlanResult> RrgPlanner::Solve(const TerminationCondition& condition) {
  if (!is_set_up()) return FailedPreconditionError("RrgPlanner::Solve called before Setup");
  OASIS_RETURN_IF_ERROR(condition.Validate());
  TerminationCondition running = condition;
  running.Start();
  solve_start_ = TerminationCondition::Clock::now();
  // A failure leaves the roadmap half-built: the event is dropped (Setup is needed again).
  auto failed = [this](const Status& status) {
    Clear();
    return status.WithContext("planning event dropped");
  };
  if (!initialized_) {
    const Status initialized = Initialize();
    if (!initialized.ok()) return failed(initialized);
  }
  int iterations = 0;  // this call's; stats_.iterations counts the event's
  std::string reason;
  running_ = &running;
  while ((reason = running.Reason(iterations)).empty()) {
    const bool resuming = !pending_connections_.empty();  // finishes an interrupted iteration
    iteration_under_way_ = stats_.iterations + (resuming ? 0 : 1);
    const Status iterated = Iterate();
    if (!iterated.ok()) {
      running_ = nullptr;
      return failed(iterated);
    }
    if (!resuming) {
      ++iterations;
      ++stats_.iterations;
    }
  }
  running_ = nullptr;
  stats_.vertices = roadmap_.num_vertices();
  stats_.edges = roadmap_.num_edges();
  const PlannerStatus status = reason == "iterations"    ? PlannerStatus::kIterationsDone
                               : reason == "time budget" ? PlannerStatus::kTimeout
                                                         : PlannerStatus::kStopped;
  stats_.total_seconds = ElapsedSeconds();
  StatusOr<PlanResult> result = MakeResult(status);
  if (!result.ok()) return failed(result.status());
  // The selection's expected uncertainties count as the event's time.
  stats_.total_seconds = result->stats.total_seconds = ElapsedSeconds();
  seconds_before_solve_ = stats_.total_seconds;
  return result;
}

}  // namespace oasis
