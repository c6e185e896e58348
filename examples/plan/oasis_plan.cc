// oasis_plan: plans one planning event (METHOD §5–6) on a snapshot built from any SLAM system's
// output — a g2o pose graph — plus the local saliency of its keyframes.
//
//   oasis_plan --graph=F.g2o --saliency=S.csv --lookahead=L.csv [--current=ID]
//              [--budget_ms=N] [--iterations=K] [--seed=K] [--json=OUT.json] ...
//
// Prints the planner's statistics and the action, predicted uncertainty and length; --json writes
// them with the selected path. Bad input is refused with a message naming the flag, the line or
// the node, and nothing is written. Exit codes: 0 ok, 1 bad input, 2 planning failure. The file
// formats and every flag: README.md in this folder.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "oasis/core/atomic_file.h"
#include "oasis/core/covariance_recovery.h"
#include "oasis/core/g2o_io.h"
#include "oasis/core/g2o_pose_graph.h"
#include "oasis/core/pose_graph.h"
#include "oasis/examples/json_writer.h"
#include "oasis/planning/camera_mount.h"
#include "oasis/planning/link_model.h"
#include "oasis/planning/path_evaluator.h"
#include "oasis/planning/planning_problem.h"
#include "oasis/planning/rrg_planner.h"
#include "oasis/planning/saliency_gp.h"
#include "oasis/planning/saliency_gp_fit.h"
#include "oasis/planning/termination_condition.h"
#include "plan_inputs.h"

// Inputs.
DEFINE_string(graph, "", "g2o pose graph (VERTEX_SE3:QUAT, EDGE_SE3:QUAT, FIX); required");
DEFINE_string(saliency, "", "CSV of node_id,saliency (saliency in [0, 1]); required");
DEFINE_string(lookahead, "",
              "CSV of the nominal policy's next poses, x,y,z[,qx,qy,qz,qw]; required");
DEFINE_string(current, "", "the robot's current keyframe (a vertex id); default: the last vertex");
DEFINE_bool(optimize, false,
            "optimize the graph from the file's vertex poses before planning (default: the "
            "vertex poses are the estimate)");
// Budget.
DEFINE_double(budget_ms, 0.0, "time budget of the event, milliseconds (steady clock); 0: none");
DEFINE_int32(iterations, 0, "iteration budget of the event; 0: none");
DEFINE_uint32(seed, 1, "seed of the planner's sampler");
// Output.
DEFINE_string(json, "", "write the plan here (JSON)");
// Saliency GP.
DEFINE_bool(fit_gp, true,
            "fit the GP's l, sigma0 and noise to the saliency (else use --gp_* as given)");
DEFINE_double(keyframe_spacing, 0.5, "GP metric: along-track keyframe spacing, metres");
DEFINE_double(trackline_spacing, 2.0, "GP metric: cross-track trackline spacing, metres");
DEFINE_double(survey_heading, 0.0,
              "heading of the tracklines (along-track axis from world x about z), radians; "
              "orients the GP metric and the survey region");
DEFINE_double(gp_length_scale, 10.0, "GP kernel support l (scaled survey units); fit start");
DEFINE_double(gp_signal_variance, 10.0, "GP signal variance sigma0; fit start");
DEFINE_double(gp_noise_variance, 0.75, "GP noise variance sigma_n^2; fit start");
DEFINE_string(gp_kernel, "product", "GP kernel form: product (positive semi-definite) or isotropic (METHOD §3)");
// Survey region.
DEFINE_string(region, "",
              "sampled region x0,y0,length_u,length_v (metres; u along the survey heading), "
              "horizontal at the current pose's depth; default: the vertices' bounding box "
              "grown by --region_margin");
DEFINE_double(region_margin, 2.0, "margin around the vertices' bounding box, metres");
// Sensor and noise models.
DEFINE_string(camera, "down",
              "camera extrinsic: down (optical axis along vehicle -z) or forward (along +x)");
DEFINE_double(footprint, 2.5,
              "a keyframe can register with a virtual pose closer than this, metres");
DEFINE_string(odometry_sigma, "0.05,0.05,0.01,0.002,0.002,0.01",
              "odometry noise sx,sy,sz (m),sroll,spitch,syaw (rad) per step of --keyframe_spacing metres");
DEFINE_string(registration_sigma, "0.02,0.02,0.01",
              "camera registration noise: azimuth, elevation, rotation (each axis), radians");
DEFINE_double(depth_sigma, 0.0,
              "depth sensor noise at virtual poses, metres; 0 (default): no depth measurement");
DEFINE_double(attitude_sigma, 0.0,
              "roll/pitch sensor noise at virtual poses, radians; 0 (default): no attitude "
              "measurement");
// Planner (RrgPlannerOptions).
DEFINE_double(alpha, 0.9, "weight of uncertainty against revisit distance in the cost, [0, 1]");
DEFINE_string(threshold, "auto",
              "U_upper, the uncertainty to hold, or auto: 1.5 x U of the current pose");
DEFINE_double(d_upper, 40.0, "longest revisit allowed, metres");
DEFINE_int32(beta, 20, "candidates kept per roadmap vertex");
DEFINE_double(max_edge, 2.0, "longest roadmap edge made toward a sample, metres");
DEFINE_double(near_radius, 3.0, "roadmap connection radius, metres (>= --max_edge)");
DEFINE_double(spacing, 0.5, "spacing of virtual poses along edges, metres");
DEFINE_int32(links, 2, "registrations proposed per virtual pose");
DEFINE_double(min_link_probability, 0.1, "registrations less likely than this are not counted");
DEFINE_string(utility, "det", "utility: det (D-optimality, det^(1/6)) or trace (A-optimality)");
DEFINE_string(evaluator, "reduced",
              "candidate evaluation: reduced (exact, per-candidate cost independent of the map) or "
              "reference (exact, a sparse Cholesky of the whole path information per candidate)");

namespace oasis {
namespace {

constexpr int kExitBadInput = 1;
constexpr int kExitPlanningFailure = 2;
constexpr double kAutoThresholdFactor = 1.5;
constexpr double kMaxBudgetMs = 1e9;  // ~11.6 days: beyond this the steady clock could overflow

int Fail(int code, const Status& status) {
  std::fprintf(stderr, "oasis_plan: %s\n", status.message().c_str());
  return code;
}

// Errors in what the user gave (files, flags) are bad input; the rest is a planning failure.
int ExitCodeOf(const Status& status) {
  switch (status.code()) {
    case StatusCode::kInvalidArgument:
    case StatusCode::kNotFound:
    case StatusCode::kAlreadyExists:
    case StatusCode::kUnavailable:
      return kExitBadInput;
    default:
      return kExitPlanningFailure;
  }
}

// "--<flag> <message>", or "--<flag>: <message>" when the message starts with ':'.
Status FlagError(const std::string& flag, const std::string& message) {
  return InvalidArgumentError("--" + flag + (message.rfind(':', 0) == 0 ? "" : " ") + message);
}

// Appends " (--<flag>)" to a message about "<prefix><field> ..." for the flag that sets the field.
Status WithFlagName(const Status& status, const std::string& prefix,
                    const std::vector<std::pair<std::string, std::string>>& field_flags) {
  if (status.ok()) return status;
  for (const auto& [field, flag] : field_flags) {
    if (status.message().find(prefix + field + " ") != std::string::npos) {
      return Status(status.code(), status.message() + " (--" + flag + ")");
    }
  }
  return status;
}

std::string FormatNumber(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return text;
}

// Everything the flags give that needs no file: checked before any file is read.
struct Settings {
  RrgPlannerOptions planner;
  bool auto_threshold = true;
  TerminationCondition termination = TerminationCondition::Iterations(1);
  SaliencyGpOptions gp;
  std::optional<std::vector<double>> region;  // x0, y0, length_u, length_v
  Pose3 T_v_c;
  Matrix6d odometry_information;
  Eigen::Matrix<double, 5, 5> registration_information;
  double depth_information = 0.0;
  Eigen::Matrix2d attitude_information = Eigen::Matrix2d::Zero();
};

// 1/σ² of each of `sigma`, all > 0.
StatusOr<Eigen::VectorXd> InformationOf(const std::vector<double>& sigma,
                                        const std::vector<std::string>& names,
                                        const std::string& flag) {
  Eigen::VectorXd information(sigma.size());
  for (size_t k = 0; k < sigma.size(); ++k) {
    if (!(sigma[k] > 0.0)) {
      return FlagError(flag, ": " + names[k] + " must be > 0, got " + FormatNumber(sigma[k]));
    }
    information(k) = 1.0 / (sigma[k] * sigma[k]);
  }
  return information;
}

StatusOr<Settings> SettingsFromFlags() {
  Settings settings;
  if (FLAGS_graph.empty()) return FlagError("graph", "is required (a g2o file)");
  if (FLAGS_saliency.empty()) return FlagError("saliency", "is required (a node_id,saliency CSV)");
  if (FLAGS_lookahead.empty()) return FlagError("lookahead", "is required (an x,y,z CSV)");

  // Budget.
  if (!(FLAGS_budget_ms >= 0.0 && FLAGS_budget_ms <= kMaxBudgetMs)) {
    return FlagError("budget_ms", "must be in [0, " + FormatNumber(kMaxBudgetMs) + "], got " +
                                      FormatNumber(FLAGS_budget_ms));
  }
  if (FLAGS_iterations < 0) {
    return FlagError("iterations", "must be >= 0, got " + std::to_string(FLAGS_iterations));
  }
  std::vector<TerminationCondition> budgets;
  if (FLAGS_budget_ms > 0.0) {
    budgets.push_back(TerminationCondition::TimeBudgetMilliseconds(FLAGS_budget_ms));
  }
  if (FLAGS_iterations > 0) budgets.push_back(TerminationCondition::Iterations(FLAGS_iterations));
  if (budgets.empty()) {
    return InvalidArgumentError(
        "zero budget: give --budget_ms > 0 (milliseconds) and/or --iterations > 0");
  }
  settings.termination =
      budgets.size() == 1 ? budgets.front() : TerminationCondition::AnyOf(budgets);
  OASIS_RETURN_IF_ERROR(settings.termination.Validate());

  // Planner.
  RrgPlannerOptions& planner = settings.planner;
  planner.alpha = FLAGS_alpha;
  planner.max_revisit_distance = FLAGS_d_upper;
  planner.max_candidates_per_vertex = FLAGS_beta;
  planner.max_edge_length = FLAGS_max_edge;
  planner.near_radius = FLAGS_near_radius;
  planner.pose_spacing = FLAGS_spacing;
  planner.max_links_per_pose = FLAGS_links;
  planner.min_link_probability = FLAGS_min_link_probability;
  planner.seed = FLAGS_seed;
  if (FLAGS_utility == "det") {
    planner.utility = UtilityCriterion::kDeterminant;
  } else if (FLAGS_utility == "trace") {
    planner.utility = UtilityCriterion::kTrace;
  } else {
    return FlagError("utility", "must be det or trace, got '" + FLAGS_utility + "'");
  }
  if (FLAGS_evaluator == "reduced") {
    planner.evaluator = RrgPlannerOptions::Evaluator::kReduced;
  } else if (FLAGS_evaluator == "reference") {
    planner.evaluator = RrgPlannerOptions::Evaluator::kReference;
  } else {
    return FlagError("evaluator", "must be reduced or reference, got '" + FLAGS_evaluator + "'");
  }
  settings.auto_threshold = FLAGS_threshold == "auto";
  if (!settings.auto_threshold) {
    const std::optional<double> threshold = plan::ParseNumber(FLAGS_threshold);
    if (!threshold.has_value()) {
      return FlagError("threshold", "must be auto or a number, got '" + FLAGS_threshold + "'");
    }
    planner.uncertainty_threshold = *threshold;
  }
  // With auto, the default stands in until the current pose's U is known.
  OASIS_RETURN_IF_ERROR(WithFlagName(planner.Validate(), "RrgPlannerOptions.",
                                     {{"alpha", "alpha"},
                                      {"uncertainty_threshold", "threshold"},
                                      {"max_revisit_distance", "d_upper"},
                                      {"max_candidates_per_vertex", "beta"},
                                      {"max_edge_length", "max_edge"},
                                      {"near_radius", "near_radius"},
                                      {"pose_spacing", "spacing"},
                                      {"max_links_per_pose", "links"},
                                      {"min_link_probability", "min_link_probability"}}));

  // Saliency GP.
  SaliencyGpOptions& gp = settings.gp;
  gp.keyframe_spacing = FLAGS_keyframe_spacing;
  gp.trackline_spacing = FLAGS_trackline_spacing;
  gp.survey_heading = FLAGS_survey_heading;
  gp.length_scale = FLAGS_gp_length_scale;
  gp.signal_variance = FLAGS_gp_signal_variance;
  gp.noise_variance = FLAGS_gp_noise_variance;
  gp.survey_plane = SurveyPlane::kHorizontal;
  if (FLAGS_gp_kernel == "isotropic") {
    gp.kernel_form = KernelForm::kIsotropic;
  } else if (FLAGS_gp_kernel == "product") {
    gp.kernel_form = KernelForm::kProduct;
  } else {
    return FlagError("gp_kernel", "must be isotropic or product, got '" + FLAGS_gp_kernel + "'");
  }
  OASIS_RETURN_IF_ERROR(WithFlagName(gp.Validate(), "SaliencyGpOptions.",
                                     {{"length_scale", "gp_length_scale"},
                                      {"signal_variance", "gp_signal_variance"},
                                      {"noise_variance", "gp_noise_variance"},
                                      {"keyframe_spacing", "keyframe_spacing"},
                                      {"trackline_spacing", "trackline_spacing"},
                                      {"survey_heading", "survey_heading"}}));

  // Region.
  if (!FLAGS_region.empty()) {
    OASIS_ASSIGN_OR_RETURN(
        std::vector<double> region,
        plan::ParseNumberList(FLAGS_region, {"x0", "y0", "length_u", "length_v"}, "region"));
    if (!(region[2] > 0.0 && region[3] > 0.0)) {
      return FlagError("region", ": length_u and length_v must be > 0, got " +
                                     FormatNumber(region[2]) + " and " + FormatNumber(region[3]));
    }
    settings.region = region;
  }
  if (!(FLAGS_region_margin >= 0.0 && std::isfinite(FLAGS_region_margin))) {
    return FlagError("region_margin", "must be >= 0, got " + FormatNumber(FLAGS_region_margin));
  }

  // Sensors and noise.
  const StatusOr<CameraMount> mount = ParseCameraMount(FLAGS_camera);
  if (!mount.ok()) {
    return FlagError("camera", "must be down or forward, got '" + FLAGS_camera + "'");
  }
  settings.T_v_c = CameraExtrinsic(*mount);
  if (!(FLAGS_footprint > 0.0 && std::isfinite(FLAGS_footprint))) {
    return FlagError("footprint", "must be > 0 (metres), got " + FormatNumber(FLAGS_footprint));
  }
  const std::vector<std::string> odometry_names = {"sx", "sy", "sz", "sroll", "spitch", "syaw"};
  OASIS_ASSIGN_OR_RETURN(std::vector<double> odometry,
                         plan::ParseNumberList(FLAGS_odometry_sigma, odometry_names,
                                               "odometry_sigma"));
  OASIS_ASSIGN_OR_RETURN(Eigen::VectorXd odometry_information,
                         InformationOf(odometry, odometry_names, "odometry_sigma"));
  settings.odometry_information = Vector6d(odometry_information).asDiagonal();
  const std::vector<std::string> registration_names = {"azimuth", "elevation", "rotation"};
  OASIS_ASSIGN_OR_RETURN(std::vector<double> registration,
                         plan::ParseNumberList(FLAGS_registration_sigma, registration_names,
                                               "registration_sigma"));
  OASIS_ASSIGN_OR_RETURN(Eigen::VectorXd registration_information,
                         InformationOf(registration, registration_names, "registration_sigma"));
  Eigen::Matrix<double, 5, 1> registration_diagonal;
  registration_diagonal << registration_information(0), registration_information(1),
      Eigen::Vector3d::Constant(registration_information(2));
  settings.registration_information = registration_diagonal.asDiagonal();
  if (!(FLAGS_depth_sigma >= 0.0 && std::isfinite(FLAGS_depth_sigma))) {
    return FlagError("depth_sigma", "must be >= 0 (0: no depth), got " +
                                        FormatNumber(FLAGS_depth_sigma));
  }
  if (FLAGS_depth_sigma > 0.0) {
    settings.depth_information = 1.0 / (FLAGS_depth_sigma * FLAGS_depth_sigma);
  }
  if (!(FLAGS_attitude_sigma >= 0.0 && std::isfinite(FLAGS_attitude_sigma))) {
    return FlagError("attitude_sigma", "must be >= 0 (0: no attitude), got " +
                                           FormatNumber(FLAGS_attitude_sigma));
  }
  if (FLAGS_attitude_sigma > 0.0) {
    settings.attitude_information =
        Eigen::Matrix2d::Identity() / (FLAGS_attitude_sigma * FLAGS_attitude_sigma);
  }
  return settings;
}

// The survey region: horizontal, axes along and across the survey heading, at `depth`.
SurveyRegion MakeRegion(const std::vector<double>& region, double heading, double depth) {
  SurveyRegion result;
  result.axis_u = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  result.axis_v = Eigen::Vector3d(-std::sin(heading), std::cos(heading), 0.0);
  result.origin = Eigen::Vector3d(region[0], region[1], depth);
  result.length_u = region[2];
  result.length_v = region[3];
  return result;
}

// x0, y0, length_u, length_v of the positions' bounding box in the survey axes, grown by `margin`.
std::vector<double> BoundingRegion(const InformationSnapshot& snapshot, double heading,
                                   double margin) {
  const Eigen::Vector2d u(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d v(-std::sin(heading), std::cos(heading));
  const double inf = std::numeric_limits<double>::infinity();
  double min_a = inf, max_a = -inf, min_b = inf, max_b = -inf;
  for (int i = 0; i < snapshot.num_nodes(); ++i) {
    const Eigen::Vector2d xy = snapshot.position(i).head<2>();
    min_a = std::min(min_a, xy.dot(u));
    max_a = std::max(max_a, xy.dot(u));
    min_b = std::min(min_b, xy.dot(v));
    max_b = std::max(max_b, xy.dot(v));
  }
  min_a -= margin;
  min_b -= margin;
  const Eigen::Vector2d origin = min_a * u + min_b * v;
  return {origin.x(), origin.y(), max_a + margin - min_a, max_b + margin - min_b};
}

void WritePoints(const std::vector<Pose3>& poses, JsonWriter* json) {
  json->BeginArray();
  for (const Pose3& pose : poses) {
    json->BeginArray();
    for (int k = 0; k < 3; ++k) json->Double(pose.translation(k));
    json->EndArray();
  }
  json->EndArray();
}

std::string PlanJson(const PlanResult& result, NodeId current, double current_uncertainty,
                     double threshold) {
  const PlannerStats& stats = result.stats;
  JsonWriter json;
  json.BeginObject()
      .Key("action").String(ToString(result.action))
      .Key("status").String(ToString(result.status))
      .Key("current_node").Int(current)
      .Key("current_uncertainty").Double(current_uncertainty)
      .Key("predicted_uncertainty").Double(result.predicted_uncertainty)
      .Key("predicted_length_m").Double(result.predicted_length)
      .Key("predicted_cost").Double(result.predicted_cost)
      .Key("revisit_distance_m").Double(result.revisit_distance)
      .Key("explore_uncertainty").Double(result.explore_uncertainty)
      .Key("explore_cost").Double(result.explore_cost)
      .Key("expected_registrations").Double(result.expected_registrations)
      .Key("threshold").Double(threshold)
      .Key("path");
  WritePoints(result.path, &json);
  json.Key("revisit_path");
  WritePoints(result.revisit_path, &json);
  json.Key("stats")
      .BeginObject()
      .Key("candidates_propagated").Int(stats.candidates_propagated)
      .Key("candidates_processed").Int(stats.candidates_processed)
      .Key("iterations").Int(stats.iterations)
      .Key("vertices").Int(stats.vertices)
      .Key("edges").Int(stats.edges)
      .Key("total_seconds").Double(stats.total_seconds)
      .Key("seconds_to_best").Double(stats.seconds_to_best)
      .Key("iterations_to_best").Int(stats.iterations_to_best)
      .EndObject();
  json.EndObject();
  return json.str() + "\n";
}

int Run() {
  auto settings_or = SettingsFromFlags();
  if (!settings_or.ok()) return Fail(kExitBadInput, settings_or.status());
  Settings settings = std::move(settings_or).value();

  // The graph, the current node and the input files.
  auto g2o = ReadG2oFile(FLAGS_graph);
  if (!g2o.ok()) return Fail(kExitBadInput, g2o.status());
  if (g2o->vertices.empty()) {
    return Fail(kExitBadInput, InvalidArgumentError(FLAGS_graph + ": the graph has no vertex"));
  }
  auto graph_or = PoseGraphFromG2o(*g2o);
  if (!graph_or.ok()) return Fail(kExitBadInput, graph_or.status().WithContext(FLAGS_graph));
  PoseGraph graph = std::move(graph_or).value();
  NodeId current = g2o->vertices.back().id;
  if (!FLAGS_current.empty()) {
    const std::optional<NodeId> id = plan::ParseNodeId(FLAGS_current);
    if (!id.has_value()) {
      return Fail(kExitBadInput, FlagError("current", "must be a vertex id, got '" +
                                                          FLAGS_current + "'"));
    }
    if (!graph.HasNode(*id)) {
      return Fail(kExitBadInput, FlagError("current", ": node " + std::to_string(*id) +
                                                          " is not a vertex of " + FLAGS_graph));
    }
    current = *id;
  }
  std::unordered_set<NodeId> known_nodes(graph.node_ids().begin(), graph.node_ids().end());
  auto saliency = plan::ReadSaliencyFile(FLAGS_saliency, known_nodes);
  if (!saliency.ok()) return Fail(kExitBadInput, saliency.status());
  auto lookahead_points = plan::ReadLookaheadFile(FLAGS_lookahead);
  if (!lookahead_points.ok()) return Fail(kExitBadInput, lookahead_points.status());

  if (FLAGS_optimize) {
    auto summary = graph.Optimize(SolveOptions{});
    if (!summary.ok()) return Fail(ExitCodeOf(summary.status()), summary.status());
    if (!summary->usable) {
      return Fail(kExitPlanningFailure,
                  NumericalFailureError("--optimize: the solver failed: " + summary->ToString()));
    }
    std::printf("optimized: %s\n", summary->ToString().c_str());
  }

  // The snapshot, with each keyframe's saliency.
  for (const plan::SaliencyValue& value : *saliency) {
    NodeMetadata metadata = *graph.Metadata(value.node);
    metadata.local_saliency = value.saliency;
    const Status set = graph.SetMetadata(value.node, metadata);
    if (!set.ok()) return Fail(kExitPlanningFailure, set);
  }
  auto snapshot = graph.TakeSnapshot();
  if (!snapshot.ok()) return Fail(ExitCodeOf(snapshot.status()), snapshot.status());
  const Pose3 current_pose = *graph.Estimate(current);
  auto lookahead = plan::LookaheadPoses(*lookahead_points, current_pose);
  if (!lookahead.ok()) return Fail(kExitBadInput, lookahead.status().WithContext(FLAGS_lookahead));

  // The saliency GP, trained on the keyframes with saliency at their estimated positions.
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> values;
  for (const plan::SaliencyValue& value : *saliency) {
    positions.push_back(graph.Estimate(value.node)->translation);
    values.push_back(value.saliency);
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& position : positions) centroid += position / positions.size();
  settings.gp.survey_origin = centroid;
  std::string gp_line;
  if (FLAGS_fit_gp) {
    SaliencyGpFitSummary fit_summary;
    auto fitted = FitSaliencyGpHyperparameters(settings.gp, positions, values,
                                               SaliencyGpFitOptions{}, &fit_summary);
    if (!fitted.ok()) {
      return Fail(ExitCodeOf(fitted.status()), fitted.status().WithContext("fitting the GP"));
    }
    settings.gp = *fitted;
    gp_line = ", fitted: " + fit_summary.ToString();
  }
  auto gp = SaliencyGp::Create(settings.gp);
  if (!gp.ok()) return Fail(kExitBadInput, gp.status());
  if (Status trained = gp->Train(positions, values); !trained.ok()) {
    return Fail(ExitCodeOf(trained), trained.WithContext("training the GP"));
  }
  auto link_model = LinkModel::Create(LinkModelOptions{});
  if (!link_model.ok()) return Fail(kExitPlanningFailure, link_model.status());

  // The problem.
  PlanningProblem problem;
  problem.snapshot = *snapshot;
  problem.current_node = current;
  problem.lookahead = std::move(lookahead).value();
  problem.region = MakeRegion(settings.region.has_value()
                                  ? *settings.region
                                  : BoundingRegion(**snapshot, FLAGS_survey_heading,
                                                   FLAGS_region_margin),
                              FLAGS_survey_heading, current_pose.translation.z());
  if (Status region = problem.region.Validate(); !region.ok()) {
    return Fail(kExitBadInput, region.WithContext(
                                   "--region (default: the vertices' bounding box grown by "
                                   "--region_margin)"));
  }
  problem.saliency = std::make_shared<SaliencyGp>(std::move(gp).value());
  problem.link_model = std::make_shared<LinkModel>(std::move(link_model).value());
  problem.T_v_c = settings.T_v_c;
  problem.footprint_radius = FLAGS_footprint;
  problem.odometry_information = settings.odometry_information;
  problem.odometry_step_length = FLAGS_keyframe_spacing;
  problem.registration_information = settings.registration_information;
  problem.depth_information = settings.depth_information;
  problem.attitude_information = settings.attitude_information;

  // U of the current pose (and the automatic threshold).
  auto covariance = CovarianceRecovery::Create(*snapshot);
  if (!covariance.ok()) {
    return Fail(kExitPlanningFailure, covariance.status().WithContext("the graph's covariance"));
  }
  auto marginal = covariance->Marginal(current);
  if (!marginal.ok()) return Fail(kExitPlanningFailure, marginal.status());
  if ((*snapshot)->is_fixed(*(*snapshot)->IndexOf(current))) {
    return Fail(kExitBadInput,
                FlagError("current", ": node " + std::to_string(current) +
                                         " is fixed (the gauge): its covariance is zero; plan "
                                         "from a node that moves"));
  }
  const double current_uncertainty = Utility(*marginal, settings.planner.utility);
  if (!(current_uncertainty > 0.0 && std::isfinite(current_uncertainty))) {
    return Fail(kExitPlanningFailure,
                NumericalFailureError("the current node " + std::to_string(current) +
                                      " has no positive-definite covariance (U " +
                                      FormatNumber(current_uncertainty) +
                                      "): is it the fixed node?"));
  }
  if (settings.auto_threshold) {
    settings.planner.uncertainty_threshold = kAutoThresholdFactor * current_uncertainty;
  }
  std::printf("%s: %d nodes (%zu with saliency), current %lld at (%.2f, %.2f, %.2f), U %.4g, "
              "threshold %.4g%s; GP l %.3g, sigma0 %.3g, noise %.3g%s\n",
              FLAGS_graph.c_str(), (*snapshot)->num_nodes(), saliency->size(),
              static_cast<long long>(current), current_pose.translation.x(),
              current_pose.translation.y(), current_pose.translation.z(), current_uncertainty,
              settings.planner.uncertainty_threshold, settings.auto_threshold ? " (auto)" : "",
              settings.gp.length_scale, settings.gp.signal_variance, settings.gp.noise_variance,
              gp_line.c_str());

  // The event.
  RrgPlanner planner(settings.planner);
  if (Status setup = planner.Setup(std::move(problem)); !setup.ok()) {
    return Fail(ExitCodeOf(setup), setup);
  }
  auto result = planner.Solve(settings.termination);
  if (!result.ok()) return Fail(kExitPlanningFailure, result.status().WithContext("planning"));

  std::printf("%s\n", result->stats.ToString().c_str());
  std::printf("action %s (%s): predicted U %.4g over %.2f m (revisit %.2f m, %.2f expected "
              "registrations); exploring: U %.4g; threshold %.4g\n",
              ToString(result->action), ToString(result->status), result->predicted_uncertainty,
              result->predicted_length, result->revisit_distance, result->expected_registrations,
              result->explore_uncertainty, settings.planner.uncertainty_threshold);
  if (!FLAGS_json.empty()) {
    const Status written = WriteFileAtomically(
        FLAGS_json, PlanJson(*result, current, current_uncertainty,
                             settings.planner.uncertainty_threshold));
    if (!written.ok()) return Fail(kExitBadInput, written);
  }
  return 0;
}

}  // namespace
}  // namespace oasis

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "plan one active-SLAM planning event: oasis_plan --graph=F.g2o --saliency=S.csv "
      "--lookahead=L.csv [--current=ID] --budget_ms=N|--iterations=K [--seed=K] [--json=OUT]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  return oasis::Run();
}
