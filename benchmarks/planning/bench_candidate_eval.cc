// bench_candidate_eval: the reduced (covariance-form) candidate evaluator against the reference
// (the paper's sparse Cholesky of the whole Λ_path per candidate) on synthetic lawnmower survey
// graphs of growing size.
//
// Per size n: a lawnmower graph of n keyframes (100 per 50 m trackline, tracklines 2 m apart, loop
// closures between adjacent tracklines, depth and attitude at every keyframe, linearized at the
// truth); the robot at the end of the last trackline (x = 0), where a strip of salient seafloor
// (x < --salient_width) runs across the tracklines. A planning event's worth of candidates is a
// tree over a 2 m grid (x 0–12 m, back over the last five tracklines): each candidate is its
// parent plus one edge (≤ 5 edges, ~22 virtual poses, ~14 expected registrations with the
// default width), as the planner makes them. The fast side evaluates every candidate from its
// parent's state (timed over a few passes, the best kept: the first pass also pays for fresh
// memory pages); the reference evaluates a capped sample of the deepest candidates from scratch.
// Printed and in --json: per-candidate times, their ratio, the ratio for a whole event (each
// side's once-per-event work included: for the fast side the snapshot's factorization and the
// keyframes' prior covariances), the largest relative difference in U, the state's bytes per
// candidate and the peak resident memory after the fast side. The roadmap's edges (link
// proposals and their information) are common to both and not counted. With --horizon (default
// 10 m) every candidate is also scored by the horizon objective (docs/objective.md), Ū_H from its
// state, and the first few of the reference's sample are scored again by the reference.
//
// Pin OPENBLAS_NUM_THREADS=1 (CHOLMOD calls BLAS); scripts/bench_planning does.
#include <gflags/gflags.h>
#include <glog/logging.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "oasis/core/covariance_recovery.h"
#include "oasis/core/g2o_pose_graph.h"
#include "oasis/base/number_text.h"
#include "oasis/support/json_writer.h"
#include "oasis/support/lawnmower_graph.h"
#include "oasis/factors/attitude_factor.h"
#include "oasis/factors/depth_factor.h"
#include "oasis/planning/camera_mount.h"
#include "oasis/planning/edge_information.h"
#include "oasis/planning/horizon_utility.h"
#include "oasis/planning/link_model.h"
#include "oasis/planning/link_proposal.h"
#include "oasis/planning/path_evaluator.h"
#include "oasis/planning/reduced_path_evaluator.h"
#include "oasis/planning/rrg_planner.h"
#include "oasis/planning/saliency_gp.h"
#include "oasis/plugins/active_slam_settings.h"
#include "oasis/support/program.h"

DEFINE_string(poses, "1000,5000,20000,100000", "comma-separated graph sizes (keyframes)");
DEFINE_int32(candidates, 1000, "candidates per event; the fast evaluator evaluates all of them");
DEFINE_int32(naive_candidates, 30, "at most this many candidates on the reference per size");
DEFINE_double(naive_seconds, 20.0, "and at most this long on the reference per size");
DEFINE_int32(fast_repeats, 3, "the fast side's pass over the tree is timed this many times (best kept)");
DEFINE_double(salient_width, 1.0,
              "metres of salient seafloor (x < width) at the tracklines' ends where the robot is; "
              "wider makes more registrations per candidate");
DEFINE_double(planner_budget_ms, 1000.0,
              "a whole planning event (RrgPlanner) is also run on each graph with this budget; "
              "0 skips it");
DEFINE_int32(seed, 1, "seed of the graph's noise and of the candidate tree");
DEFINE_double(horizon, 10.0,
              "metres of horizon scored after every candidate (docs/objective.md), back across the "
              "salient strip over the older tracklines; 0: none");
DEFINE_string(json, "", "write the table here (JSON)");

namespace oasis::benchmarks {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kPosesPerTrackline = 100;
constexpr double kKeyframeSpacing = 0.5;
constexpr double kTracklineSpacing = 2.0;
constexpr double kDepth = -5.0;
constexpr int kMaxDepth = 5;            // edges per candidate
constexpr int kBranching = 4;           // children per candidate, at most
constexpr int kHorizonReferenceChecks = 3;  // candidates whose Ū_H the reference scores again

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double PeakResidentMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

// The graph's odometry noise, the default registration noise, depth 0.01 m, attitude 1/√1e5 rad.
SensorModel BenchSensors(const LawnmowerGraphOptions& graph) {
  SensorModel sensors;
  const double t = graph.odometry_sigma_translation, r = graph.odometry_sigma_rotation;
  sensors.odometry_sigma = {t, t, t, r, r, r};
  sensors.registration_sigma = {0.02, 0.02, 0.01};
  sensors.depth_sigma = 0.01;
  sensors.attitude_sigma = 0.0031622776601683794;
  return sensors;
}

struct Event {
  PoseGraph graph;
  PlanningProblem problem;
};

// The survey graph at the truth, with saliency, depth and attitude, and the planning problem at
// its last keyframe.
StatusOr<std::unique_ptr<Event>> MakeEvent(int num_poses) {
  LawnmowerGraphOptions options;
  options.num_poses = num_poses;
  options.poses_per_trackline = kPosesPerTrackline;
  options.keyframe_spacing = kKeyframeSpacing;
  options.trackline_spacing = kTracklineSpacing;
  options.depth = kDepth;
  options.seed = static_cast<std::uint32_t>(FLAGS_seed);
  OASIS_ASSIGN_OR_RETURN(const LawnmowerGraph lawnmower, GenerateLawnmowerGraph(options));
  auto event = std::make_unique<Event>();
  OASIS_ASSIGN_OR_RETURN(event->graph, PoseGraphFromG2o(lawnmower.graph));
  PoseGraph& graph = event->graph;
  const SensorModel sensors = BenchSensors(options);
  OASIS_ASSIGN_OR_RETURN(const DepthFactor depth,
                         DepthFactor::Create(kDepth, sensors.DepthInformation()));
  OASIS_ASSIGN_OR_RETURN(const AttitudeFactor attitude,
                         AttitudeFactor::Create(0.0, 0.0, sensors.AttitudeInformation()));
  auto depth_factor = std::make_shared<DepthFactor>(depth);
  auto attitude_factor = std::make_shared<AttitudeFactor>(attitude);
  std::vector<Eigen::Vector3d> recent_positions;
  std::vector<double> recent_saliency;
  for (int i = 0; i < num_poses; ++i) {
    const Pose3& truth = lawnmower.ground_truth[i];
    const double saliency = truth.translation.x() < FLAGS_salient_width ? 0.8 : 0.02;
    OASIS_RETURN_IF_ERROR(graph.SetEstimate(i, truth));
    OASIS_RETURN_IF_ERROR(graph.SetMetadata(i, NodeMetadata{static_cast<double>(i), saliency}));
    OASIS_RETURN_IF_ERROR(graph.AddFactor(depth_factor, {i}).status());
    OASIS_RETURN_IF_ERROR(graph.AddFactor(attitude_factor, {i}).status());
    if (i >= num_poses - 5 * kPosesPerTrackline) {
      recent_positions.push_back(truth.translation);
      recent_saliency.push_back(saliency);
    }
  }
  PlanningInputs inputs;
  OASIS_ASSIGN_OR_RETURN(inputs.snapshot, graph.TakeSnapshot());
  inputs.current_node = num_poses - 1;
  const Pose3& current = lawnmower.ground_truth.back();
  for (int k = 1; k <= 4; ++k) {  // across to the next trackline
    inputs.lookahead.emplace_back(current.translation + Eigen::Vector3d(0.0, 0.5 * k, 0.0),
                                  current.rotation);
  }
  ActiveSlamSettings settings;
  settings.gp.keyframe_spacing = kKeyframeSpacing;
  settings.gp.trackline_spacing = kTracklineSpacing;
  OASIS_ASSIGN_OR_RETURN(SaliencyGp gp, SaliencyGp::Create(settings.gp));
  OASIS_RETURN_IF_ERROR(gp.Train(recent_positions, recent_saliency));
  inputs.saliency = std::make_shared<SaliencyGp>(std::move(gp));
  OASIS_ASSIGN_OR_RETURN(LinkModel link_model, LinkModel::Create(LinkModelOptions{}));
  inputs.link_model = std::make_shared<LinkModel>(std::move(link_model));
  settings.camera = CameraMount::kDown;
  settings.footprint = 2.5;
  settings.min_link_age = 2.0 * kPosesPerTrackline / 5;  // not the last 20 keyframes
  settings.sensors = BenchSensors(options);
  // The planner's region: the last five tracklines and the next one.
  settings.region = std::array<double, 4>{0.0, current.translation.y() - 9.0,
                                          (kPosesPerTrackline - 1) * kKeyframeSpacing, 12.0};
  OASIS_ASSIGN_OR_RETURN(event->problem, MakePlanningProblem(settings, std::move(inputs)));
  const PlanningProblem& problem = event->problem;
  OASIS_RETURN_IF_ERROR(problem.Validate());
  return event;
}

struct TreeEdge {
  int from = 0;
  int to = 0;
  EdgeInformation information;
};

struct TreeCandidate {
  int parent = -1;
  int edge = -1;
  int vertex = 0;
  int depth = 0;
};

// A 2 m grid over the salient part of the last five tracklines, 8-connected both ways, and a
// candidate tree grown breadth-first over it.
struct CandidateTree {
  std::vector<Pose3> vertices;
  std::vector<TreeEdge> edges;
  std::vector<std::vector<int>> out_edges;
  std::vector<TreeCandidate> candidates;

  std::vector<const EdgeInformation*> PathOf(int c) const {
    std::vector<const EdgeInformation*> path;
    for (; candidates[c].parent >= 0; c = candidates[c].parent) {
      path.push_back(&edges[candidates[c].edge].information);
    }
    std::reverse(path.begin(), path.end());
    return path;
  }
};

StatusOr<CandidateTree> MakeTree(const PlanningProblem& problem, const LinkProposer& proposer,
                                 std::mt19937* rng) {
  CandidateTree tree;
  const InformationSnapshot& snapshot = *problem.snapshot;
  const Pose3 current = snapshot.mean(*snapshot.IndexOf(problem.current_node));
  const int columns = 7, rows = 5;  // x 0…12 m, y back over 8 m
  auto vertex_of = [&](int i, int j) { return i * rows + j; };
  for (int i = 0; i < columns; ++i) {
    for (int j = 0; j < rows; ++j) {
      tree.vertices.emplace_back(current.translation + Eigen::Vector3d(2.0 * i, -2.0 * j, 0.0),
                                 current.rotation);
    }
  }
  tree.out_edges.resize(tree.vertices.size());
  for (int i = 0; i < columns; ++i) {
    for (int j = 0; j < rows; ++j) {
      for (int di = -1; di <= 1; ++di) {
        for (int dj = -1; dj <= 1; ++dj) {
          const int ni = i + di, nj = j + dj;
          if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= columns || nj >= rows) continue;
          TreeEdge edge{vertex_of(i, j), vertex_of(ni, nj), {}};
          OASIS_ASSIGN_OR_RETURN(edge.information,
                                 ComputeEdgeInformation(tree.vertices[edge.from],
                                                        tree.vertices[edge.to], kKeyframeSpacing,
                                                        problem, proposer));
          tree.out_edges[edge.from].push_back(static_cast<int>(tree.edges.size()));
          tree.edges.push_back(std::move(edge));
        }
      }
    }
  }
  tree.candidates.push_back(TreeCandidate{});  // the root, at the current pose (vertex 0)
  for (size_t c = 0; c < tree.candidates.size() &&
                     static_cast<int>(tree.candidates.size()) < FLAGS_candidates + 1;
       ++c) {
    if (tree.candidates[c].depth == kMaxDepth) continue;
    std::vector<int> out = tree.out_edges[tree.candidates[c].vertex];
    std::shuffle(out.begin(), out.end(), *rng);
    for (int k = 0; k < kBranching && k < static_cast<int>(out.size()); ++k) {
      if (static_cast<int>(tree.candidates.size()) == FLAGS_candidates + 1) break;
      tree.candidates.push_back(TreeCandidate{static_cast<int>(c), out[k], tree.edges[out[k]].to,
                                              tree.candidates[c].depth + 1});
    }
  }
  return tree;
}

struct Row {
  int poses = 0;
  int candidates = 0;
  double virtual_poses = 0.0;           // per candidate, mean
  double expected_registrations = 0.0;  // Σ P_L per candidate, mean
  double keyframes_in_state = 0.0;      // |T| + 1 per candidate, mean
  double state_bytes = 0.0;             // per candidate, mean (a prior factor shared with the
                                        // parent counted in full)
  double factorization_seconds = 0.0;   // the snapshot's, once per event
  double prepare_seconds = 0.0;         // the keyframes' prior covariances, once per event
  int cached_keyframes = 0;
  double fast_ms = 0.0;
  double candidates_per_second = 0.0;
  double peak_rss_mb = 0.0;             // after the fast side
  double planner_setup_seconds = 0.0;   // RrgPlanner::Setup: the snapshot's factorization
  double planner_solve_seconds = 0.0;   // RrgPlanner::Solve within the budget
  double planner_edge_seconds = 0.0;    // … of the solve: link proposals and edge information
  double planner_keyframe_seconds = 0.0;  // … the edges' keyframe covariances
  double planner_evaluation_seconds = 0.0;  // … the candidates' evaluations
  long long planner_candidates = 0;     // candidates propagated by it
  int planner_iterations = 0;
  double planner_peak_rss_mb = 0.0;     // after the planning event
  double reference_setup_seconds = 0.0; // the reference's once-per-event copy of Λ
  int naive_compared = 0;
  double naive_ms = 0.0;
  double ratio = 0.0;
  double event_ratio = 0.0;             // for FLAGS_candidates candidates, once-per-event work in
  double max_rel_error = 0.0;
  int horizon_steps = 0;                // the horizon (--horizon): its steps,
  double horizon_registrations = 0.0;   // … the registrations modelled along it (Σ P_L),
  double horizon_ms = 0.0;              // … Ū_H per candidate from its state (MeanAfter),
  double horizon_max_rel_error = 0.0;   // … against the reference (MeanAlong), same sample
};

// The horizon of --horizon metres after the look-ahead: back across the salient strip, 0.5 m
// along-track from the look-ahead's end (which is at x = 0), over the older tracklines, whose
// salient keyframes its steps register with.
StatusOr<HorizonUtility> MakeHorizon(const PlanningProblem& problem, const LinkProposer& proposer) {
  PlanningProblem with_policy = problem;
  const Pose3& end = problem.lookahead.back();
  std::vector<Pose3> policy;
  for (double s = kKeyframeSpacing; s <= FLAGS_horizon + 1e-9; s += kKeyframeSpacing) {
    policy.emplace_back(end.translation + Eigen::Vector3d(0.5, -s, 0.0), end.rotation);
  }
  with_policy.after_lookahead = std::move(policy);
  return HorizonUtility::Create(with_policy, FLAGS_horizon, UtilityCriterion::kDeterminant,
                                &proposer);
}

// A whole planning event on the graph, as the robot would run it: the planner factorizes the
// snapshot, grows its roadmap and evaluates candidates (with the reduced evaluator) for the budget.
Status RunPlanningEvent(const PlanningProblem& problem, Row* row) {
  RrgPlannerOptions options;
  options.uncertainty_threshold = 1e-4;  // m-rad; it only weighs U against distance here
  options.max_revisit_distance = 20.0;
  options.seed = static_cast<std::uint32_t>(FLAGS_seed);
  RrgPlanner planner(options);
  auto start = Clock::now();
  OASIS_RETURN_IF_ERROR(planner.Setup(problem));
  row->planner_setup_seconds = SecondsSince(start);
  OASIS_ASSIGN_OR_RETURN(const PlanResult result,
                         planner.Solve(TerminationCondition::TimeBudgetMilliseconds(FLAGS_planner_budget_ms)));
  row->planner_solve_seconds = result.stats.total_seconds;
  row->planner_edge_seconds = result.stats.edge_seconds;
  row->planner_keyframe_seconds = result.stats.keyframe_covariance_seconds;
  row->planner_evaluation_seconds = result.stats.evaluation_seconds;
  row->planner_candidates = result.stats.candidates_propagated;
  row->planner_iterations = result.stats.iterations;
  row->planner_peak_rss_mb = PeakResidentMegabytes();
  return Status::Ok();
}

StatusOr<Row> Measure(int num_poses) {
  Row row;
  row.poses = num_poses;
  auto start = Clock::now();
  std::fprintf(stderr, "[%d poses] building the graph and its snapshot...\n", num_poses);
  OASIS_ASSIGN_OR_RETURN(const std::unique_ptr<Event> event, MakeEvent(num_poses));
  const PlanningProblem& problem = event->problem;
  std::fprintf(stderr, "[%d poses]   %.1f s\n", num_poses, SecondsSince(start));
  if (FLAGS_planner_budget_ms > 0.0) {
    OASIS_RETURN_IF_ERROR(RunPlanningEvent(problem, &row));
    std::fprintf(stderr, "[%d poses]   planning event: setup %.2f s, %lld candidates in %.2f s, "
                 "peak %.0f MB\n", num_poses, row.planner_setup_seconds, row.planner_candidates,
                 row.planner_solve_seconds, row.planner_peak_rss_mb);
  }
  std::fprintf(stderr, "[%d poses] factorizing the snapshot...\n", num_poses);

  start = Clock::now();
  OASIS_ASSIGN_OR_RETURN(const CovarianceRecovery covariance,
                         CovarianceRecovery::Create(problem.snapshot));
  row.factorization_seconds = SecondsSince(start);
  OASIS_ASSIGN_OR_RETURN(const LinkProposer proposer,
                         LinkProposer::Create(&problem, &covariance, 2, 0.1));
  std::mt19937 rng(static_cast<std::uint32_t>(FLAGS_seed));
  std::fprintf(stderr, "[%d poses]   %.2f s; making the roadmap's edges...\n", num_poses,
               row.factorization_seconds);
  OASIS_ASSIGN_OR_RETURN(const CandidateTree tree, MakeTree(problem, proposer, &rng));
  row.candidates = static_cast<int>(tree.candidates.size()) - 1;

  OASIS_ASSIGN_OR_RETURN(const ReducedPathEvaluator fast,
                         ReducedPathEvaluator::Create(&covariance, problem.current_node,
                                                      UtilityCriterion::kDeterminant));
  start = Clock::now();
  for (const TreeEdge& edge : tree.edges) OASIS_RETURN_IF_ERROR(fast.Prepare(edge.information));
  row.prepare_seconds = SecondsSince(start);
  row.cached_keyframes = fast.num_cached_keyframes();
  std::fprintf(stderr, "[%d poses]   %zu edges, %d keyframes' covariances in %.2f s; fast side...\n",
               num_poses, tree.edges.size(), row.cached_keyframes, row.prepare_seconds);

  // The fast side: every candidate from its parent's state; the best of a few passes (the first
  // pays for the allocator's fresh pages).
  std::vector<std::shared_ptr<const ReducedPathState>> states(tree.candidates.size());
  std::vector<double> fast_uncertainty(tree.candidates.size());
  row.fast_ms = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < std::max(1, FLAGS_fast_repeats); ++pass) {
    states.assign(tree.candidates.size(), nullptr);
    states[0] = fast.Root();
    start = Clock::now();
    for (size_t c = 1; c < tree.candidates.size(); ++c) {
      const TreeCandidate& candidate = tree.candidates[c];
      OASIS_ASSIGN_OR_RETURN(states[c], fast.Extend(*states[candidate.parent],
                                                    tree.edges[candidate.edge].information));
      OASIS_ASSIGN_OR_RETURN(const PathUncertainty uncertainty, fast.Uncertainty(*states[c]));
      fast_uncertainty[c] = uncertainty.uncertainty;
    }
    row.fast_ms = std::min(row.fast_ms, 1e3 * SecondsSince(start) / row.candidates);
  }
  row.candidates_per_second = 1e3 / row.fast_ms;
  row.peak_rss_mb = PeakResidentMegabytes();
  for (size_t c = 1; c < tree.candidates.size(); ++c) {
    const ReducedPathState& state = *states[c];
    row.state_bytes += sizeof(double) * (state.covariance.size() + state.prior_factor->size());
    row.keyframes_in_state += static_cast<double>(state.keyframes.size());
    for (const EdgeInformation* edge : tree.PathOf(static_cast<int>(c))) {
      row.virtual_poses += edge->num_poses();
      row.expected_registrations += edge->expected_registrations();
    }
  }
  row.state_bytes /= row.candidates;
  row.keyframes_in_state /= row.candidates;
  row.virtual_poses /= row.candidates;
  row.expected_registrations /= row.candidates;
  std::fprintf(stderr, "[%d poses]   %.4f ms per candidate\n", num_poses, row.fast_ms);

  // The horizon after every candidate, from its state, as the planner scores a candidate at the
  // goal (the steps' keyframe covariances prepared first, as Setup does).
  std::optional<HorizonUtility> horizon;
  std::vector<double> fast_horizon(tree.candidates.size());
  if (FLAGS_horizon > 0.0) {
    OASIS_ASSIGN_OR_RETURN(horizon, MakeHorizon(problem, proposer));
    row.horizon_steps = static_cast<int>(horizon->steps().size());
    for (const EdgeInformation& step : horizon->steps()) {
      OASIS_RETURN_IF_ERROR(fast.Prepare(step));
      row.horizon_registrations += step.expected_registrations();
    }
    row.horizon_ms = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < std::max(1, FLAGS_fast_repeats); ++pass) {  // as the fast side
      start = Clock::now();
      for (size_t c = 1; c < tree.candidates.size(); ++c) {
        OASIS_ASSIGN_OR_RETURN(fast_horizon[c], horizon->MeanAfter(fast, *states[c]));
      }
      row.horizon_ms = std::min(row.horizon_ms, 1e3 * SecondsSince(start) / row.candidates);
    }
    std::fprintf(stderr, "[%d poses]   horizon: %.4f ms per candidate\n", num_poses,
                 row.horizon_ms);
  }
  std::fprintf(stderr, "[%d poses]   reference side...\n", num_poses);

  // The reference: a sample of the deeper candidates, each from scratch, capped.
  start = Clock::now();
  OASIS_ASSIGN_OR_RETURN(const ReferencePathEvaluator reference,
                         ReferencePathEvaluator::Create(problem.snapshot, problem.current_node,
                                                        UtilityCriterion::kDeterminant));
  row.reference_setup_seconds = SecondsSince(start);
  const int stride = std::max(1, row.candidates / 2 / std::max(1, FLAGS_naive_candidates));
  double naive_seconds = 0.0;
  for (int c = row.candidates; c > 0 && row.naive_compared < FLAGS_naive_candidates &&
                               naive_seconds < FLAGS_naive_seconds;
       c -= stride) {
    start = Clock::now();
    OASIS_ASSIGN_OR_RETURN(const PathUncertainty exact, reference.Evaluate(tree.PathOf(c)));
    naive_seconds += SecondsSince(start);
    ++row.naive_compared;
    row.max_rel_error = std::max(
        row.max_rel_error, std::abs(fast_uncertainty[c] - exact.uncertainty) / exact.uncertainty);
    // Each of the horizon's steps is a factorization of the whole Λ_path on the reference side
    // (seconds at 100,000 poses), so only the first few are checked.
    if (horizon.has_value() && row.naive_compared <= kHorizonReferenceChecks) {
      OASIS_ASSIGN_OR_RETURN(const double exact_horizon,
                             horizon->MeanAlong(reference, tree.PathOf(c), horizon->step_pointers()));
      row.horizon_max_rel_error = std::max(
          row.horizon_max_rel_error, std::abs(fast_horizon[c] - exact_horizon) / exact_horizon);
    }
  }
  states.clear();
  row.naive_ms = 1e3 * naive_seconds / row.naive_compared;
  row.ratio = row.naive_ms / row.fast_ms;
  const double event_fast = row.factorization_seconds + row.prepare_seconds +
                            1e-3 * FLAGS_candidates * row.fast_ms;
  const double event_naive = row.reference_setup_seconds + 1e-3 * FLAGS_candidates * row.naive_ms;
  row.event_ratio = event_naive / event_fast;
  return row;
}

std::vector<int> ParseSizes(const std::string& list) {
  std::vector<int> sizes;
  std::stringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');) {
    const int value = ParseInteger(item).value_or(0);
    if (value < 2 * kPosesPerTrackline || value % (2 * kPosesPerTrackline) != 0) {
      std::fprintf(stderr, "--poses: '%s' is not a multiple of %d keyframes\n", item.c_str(),
                   2 * kPosesPerTrackline);
      return {};
    }
    sizes.push_back(static_cast<int>(value));
  }
  return sizes;
}

int Main() {
  const std::vector<int> sizes = ParseSizes(FLAGS_poses);
  if (sizes.empty()) return 1;
  if (FLAGS_candidates < 1 || FLAGS_naive_candidates < 1) {
    std::fprintf(stderr, "--candidates and --naive_candidates must be >= 1\n");
    return 1;
  }
  if (!(FLAGS_horizon >= 0.0 && std::isfinite(FLAGS_horizon))) {
    std::fprintf(stderr, "--horizon must be finite and >= 0, got %g\n", FLAGS_horizon);
    return 1;
  }
  std::vector<Row> rows;
  for (int n : sizes) {
    StatusOr<Row> row = Measure(n);
    if (!row.ok()) {
      std::fprintf(stderr, "%d poses: %s\n", n, row.status().ToString().c_str());
      return 2;
    }
    rows.push_back(*row);
  }
  std::printf("%8s %6s %6s %6s %6s %9s %9s %8s %9s %9s %9s %8s %9s %10s %8s\n", "poses", "cands",
              "vposes", "E[reg]", "|T|+1", "state_kB", "factor_s", "prep_s", "fast_ms",
              "cand/s", "naive_ms", "ratio", "event_x", "max_rel_err", "rss_MB");
  for (const Row& r : rows) {
    std::printf("%8d %6d %6.1f %6.1f %6.1f %9.1f %9.3f %8.3f %9.4f %9.0f %9.2f %8.0f %9.1f %10.1e %8.0f\n",
                r.poses, r.candidates, r.virtual_poses, r.expected_registrations,
                r.keyframes_in_state, r.state_bytes / 1024.0, r.factorization_seconds,
                r.prepare_seconds, r.fast_ms, r.candidates_per_second, r.naive_ms, r.ratio,
                r.event_ratio, r.max_rel_error, r.peak_rss_mb);
  }
  std::printf("\n%8s %10s %10s %10s %12s %10s %12s %8s %12s\n", "poses", "setup_s", "solve_s",
              "edges_s", "keyframes_s", "eval_s", "candidates", "iters", "event_rss_MB");
  for (const Row& r : rows) {
    std::printf("%8d %10.2f %10.2f %10.3f %12.3f %10.3f %12lld %8d %12.0f\n", r.poses,
                r.planner_setup_seconds, r.planner_solve_seconds, r.planner_edge_seconds,
                r.planner_keyframe_seconds, r.planner_evaluation_seconds, r.planner_candidates,
                r.planner_iterations, r.planner_peak_rss_mb);
  }
  std::printf("(a planning event: setup = the snapshot's factorization; of the solve, edges = link "
              "proposals and edge information, keyframes = the edges' keyframe covariances, eval = "
              "the candidates' evaluations)\n");
  std::printf("(naive: %s candidates per size at most, %.0f s at most; event_x: %d candidates, "
              "once-per-event work included)\n",
              std::to_string(FLAGS_naive_candidates).c_str(), FLAGS_naive_seconds,
              FLAGS_candidates);
  std::printf("(the evaluator's kernels: %s)\n", ReducedPathEvaluator::KernelName());
  if (FLAGS_horizon > 0.0) {
    std::printf("\n%8s %8s %8s %12s %14s\n", "poses", "h_steps", "h_E[reg]", "horizon_ms",
                "h_max_rel_err");
    for (const Row& r : rows) {
      std::printf("%8d %8d %8.1f %12.4f %14.1e\n", r.poses, r.horizon_steps,
                  r.horizon_registrations, r.horizon_ms, r.horizon_max_rel_error);
    }
    std::printf("(the horizon objective: %.1f m after every candidate, Ū_H from its state per "
                "candidate; the error against the reference on the first %d of the naive sample)\n",
                FLAGS_horizon, kHorizonReferenceChecks);
  }
  if (rows.size() >= 2) {
    std::printf("fast per-candidate time, largest size / smallest: %.2f\n",
                rows.back().fast_ms / rows.front().fast_ms);
  }
  if (!FLAGS_json.empty()) {
    JsonWriter json;
    json.BeginObject().Key("evaluator_kernels").String(ReducedPathEvaluator::KernelName());
    json.Key("rows").BeginArray();
    for (const Row& r : rows) {
      json.BeginObject()
          .Key("poses").Int(r.poses)
          .Key("candidates").Int(r.candidates)
          .Key("virtual_poses_per_candidate").Double(r.virtual_poses)
          .Key("expected_registrations_per_candidate").Double(r.expected_registrations)
          .Key("keyframes_per_state").Double(r.keyframes_in_state)
          .Key("state_bytes_per_candidate").Double(r.state_bytes)
          .Key("factorization_seconds").Double(r.factorization_seconds)
          .Key("prepare_seconds").Double(r.prepare_seconds)
          .Key("cached_keyframes").Int(r.cached_keyframes)
          .Key("naive_ms").Double(r.naive_ms)
          .Key("naive_compared").Int(r.naive_compared)
          .Key("fast_ms").Double(r.fast_ms)
          .Key("candidates_per_second").Double(r.candidates_per_second)
          .Key("ratio").Double(r.ratio)
          .Key("event_ratio").Double(r.event_ratio)
          .Key("max_rel_error").Double(r.max_rel_error)
          .Key("peak_rss_mb").Double(r.peak_rss_mb)
          .Key("planner_setup_seconds").Double(r.planner_setup_seconds)
          .Key("planner_solve_seconds").Double(r.planner_solve_seconds)
          .Key("planner_edge_seconds").Double(r.planner_edge_seconds)
          .Key("planner_keyframe_covariance_seconds").Double(r.planner_keyframe_seconds)
          .Key("planner_evaluation_seconds").Double(r.planner_evaluation_seconds)
          .Key("planner_candidates_propagated").Int(r.planner_candidates)
          .Key("planner_iterations").Int(r.planner_iterations)
          .Key("planner_peak_rss_mb").Double(r.planner_peak_rss_mb)
          .Key("horizon_steps").Int(r.horizon_steps)
          .Key("horizon_expected_registrations").Double(r.horizon_registrations)
          .Key("horizon_ms").Double(r.horizon_ms)
          .Key("horizon_max_rel_error").Double(r.horizon_max_rel_error)
          .EndObject();
    }
    json.EndArray().EndObject();
    const Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) {
      std::fprintf(stderr, "%s\n", written.ToString().c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace oasis::benchmarks

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "bench_candidate_eval --poses=1000,5000 [--candidates=1000] [--json=F]");
  return oasis::benchmarks::Main();
}
