// oasis_plan: plans one planning event (METHOD §5–6) on a snapshot built from any SLAM system's
// output — a g2o pose graph — plus the local saliency of its keyframes.
//
//   oasis_plan --graph=F.g2o --saliency=S.csv --lookahead=L.csv [--current=ID]
//              [--budget_ms=N] [--iterations=K] [--seed=K] [--json=OUT.json] ...
//
// The event is planned by the active SLAM plugin itself (ActiveSlamPlugin), configured with the
// ActiveSlamSettings the flags give: every settings key is a flag of the same name. Prints the
// planner's statistics and the action, predicted uncertainty and length; --json writes them with
// the selected path. Bad input is refused with a message naming the flag, the line or the node,
// and nothing is written. Exit codes: 0 ok, 1 bad input, 2 planning failure. The file formats and
// every flag: README.md in this folder.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "oasis/base/atomic_file.h"
#include "oasis/core/covariance_recovery.h"
#include "oasis/core/g2o_io.h"
#include "oasis/core/g2o_pose_graph.h"
#include "oasis/base/number_text.h"
#include "oasis/core/pose_graph.h"
#include "oasis/support/json_writer.h"
#include "oasis/planning/path_evaluator.h"
#include "oasis/plugins/active_slam_plugin.h"
#include "oasis/support/program.h"
#include "oasis/support/plan_inputs.h"
#include "settings_flags.h"

// Inputs and output; the planner's settings are flags made from ActiveSlamSettings' keys
// (settings_flags.h).
DEFINE_string(graph, "", "g2o pose graph (VERTEX_SE3:QUAT, EDGE_SE3:QUAT, FIX); required");
DEFINE_string(saliency, "", "CSV of node_id,saliency (saliency in [0, 1]); required");
DEFINE_string(lookahead, "",
              "CSV of the nominal policy's next poses, x,y,z[,qx,qy,qz,qw]; required");
DEFINE_string(current, "", "the robot's current keyframe (a vertex id); default: the last vertex");
DEFINE_bool(optimize, false,
            "optimize the graph from the file's vertex poses before planning (default: the "
            "vertex poses are the estimate)");
DEFINE_string(json, "", "write the plan here (JSON)");

namespace oasis {
namespace {

constexpr int kExitBadInput = 1;
constexpr int kExitPlanningFailure = 2;
constexpr double kAutoThresholdFactor = 1.5;
constexpr const char* kAuto = "auto";

// Where this program's defaults differ from ActiveSlamSettings': a g2o graph carries no depth or
// attitude factors, so by default the virtual poses get none either (else exploring would look
// like it reduces uncertainty); and U_upper is taken from the current keyframe.
const std::map<std::string, std::string>& ProgramDefaults() {
  static const std::map<std::string, std::string> defaults = {
      {"depth_sigma", "0"}, {"attitude_sigma", "0"}, {"uncertainty_threshold", kAuto}};
  return defaults;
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

// The settings the flags give, and whether U_upper is automatic.
struct Settings {
  ActiveSlamSettings active_slam;
  bool auto_threshold = true;
};

StatusOr<Settings> SettingsFromFlags() {
  if (FLAGS_graph.empty()) return FlagError("graph", "is required (a g2o file)");
  if (FLAGS_saliency.empty()) return FlagError("saliency", "is required (a node_id,saliency CSV)");
  if (FLAGS_lookahead.empty()) return FlagError("lookahead", "is required (an x,y,z CSV)");
  OASIS_ASSIGN_OR_RETURN(PluginConfig config, plan::SettingsFlagsGiven());
  for (const auto& [key, default_value] : ProgramDefaults()) {
    if (!ActiveSlamSettings::GivenKey(config, key)) OASIS_RETURN_IF_ERROR(config.Set(key, default_value));
  }
  Settings settings;
  const std::string threshold_key = *ActiveSlamSettings::GivenKey(config, "uncertainty_threshold");
  settings.auto_threshold = config.values().at(threshold_key) == kAuto;
  if (settings.auto_threshold) {
    // The default stands in until the current keyframe's U is known.
    OASIS_RETURN_IF_ERROR(
        config.Set(threshold_key, ExactNumber(RrgPlannerOptions().uncertainty_threshold)));
  }
  StatusOr<ActiveSlamSettings> read = ActiveSlamSettings::FromConfig(config);
  if (!read.ok()) return read.status().WithContext("flags");
  settings.active_slam = *std::move(read);
  return settings;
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
  if (!settings_or.ok()) return FailProgram(kExitBadInput, settings_or.status());
  Settings settings = std::move(settings_or).value();

  // The graph, the current node and the input files.
  auto g2o = ReadG2oFile(FLAGS_graph);
  if (!g2o.ok()) return FailProgram(kExitBadInput, g2o.status());
  if (g2o->vertices.empty()) {
    return FailProgram(kExitBadInput, InvalidArgumentError(FLAGS_graph + ": the graph has no vertex"));
  }
  auto graph_or = PoseGraphFromG2o(*g2o);
  if (!graph_or.ok()) return FailProgram(kExitBadInput, graph_or.status().WithContext(FLAGS_graph));
  PoseGraph graph = std::move(graph_or).value();
  NodeId current = g2o->vertices.back().id;
  if (!FLAGS_current.empty()) {
    const std::optional<NodeId> id = plan::ParseNodeId(FLAGS_current);
    if (!id.has_value()) {
      return FailProgram(kExitBadInput, FlagError("current", "must be a vertex id, got '" +
                                                          FLAGS_current + "'"));
    }
    if (!graph.HasNode(*id)) {
      return FailProgram(kExitBadInput, FlagError("current", ": node " + std::to_string(*id) +
                                                          " is not a vertex of " + FLAGS_graph));
    }
    current = *id;
  }
  std::unordered_set<NodeId> known_nodes(graph.node_ids().begin(), graph.node_ids().end());
  auto saliency = plan::ReadSaliencyFile(FLAGS_saliency, known_nodes);
  if (!saliency.ok()) return FailProgram(kExitBadInput, saliency.status());
  auto lookahead_points = plan::ReadLookaheadFile(FLAGS_lookahead);
  if (!lookahead_points.ok()) return FailProgram(kExitBadInput, lookahead_points.status());

  if (FLAGS_optimize) {
    auto summary = graph.Optimize(SolveOptions{});
    if (!summary.ok()) return FailProgram(ExitCodeOf(summary.status()), summary.status());
    if (!summary->usable) {
      return FailProgram(kExitPlanningFailure,
                  NumericalFailureError("--optimize: the solver failed: " + summary->ToString()));
    }
    std::printf("optimized: %s\n", summary->ToString().c_str());
  }

  // The snapshot, with each keyframe's saliency.
  for (const plan::SaliencyValue& value : *saliency) {
    NodeMetadata metadata = *graph.Metadata(value.node);
    metadata.local_saliency = value.saliency;
    const Status set = graph.SetMetadata(value.node, metadata);
    if (!set.ok()) return FailProgram(kExitPlanningFailure, set);
  }
  auto snapshot = graph.TakeSnapshot();
  if (!snapshot.ok()) return FailProgram(ExitCodeOf(snapshot.status()), snapshot.status());
  const Pose3 current_pose = *graph.Estimate(current);
  auto lookahead = plan::LookaheadPoses(*lookahead_points, current_pose);
  if (!lookahead.ok()) return FailProgram(kExitBadInput, lookahead.status().WithContext(FLAGS_lookahead));

  // U of the current pose (and the automatic threshold).
  if ((*snapshot)->is_fixed(*(*snapshot)->IndexOf(current))) {
    return FailProgram(kExitBadInput,
                FlagError("current", ": node " + std::to_string(current) +
                                         " is fixed (the gauge): its covariance is zero; plan "
                                         "from a node that moves"));
  }
  auto covariance = CovarianceRecovery::Create(*snapshot);
  if (!covariance.ok()) {
    return FailProgram(kExitPlanningFailure, covariance.status().WithContext("the graph's covariance"));
  }
  auto marginal = covariance->Marginal(current);
  if (!marginal.ok()) return FailProgram(kExitPlanningFailure, marginal.status());
  ActiveSlamSettings& active_slam = settings.active_slam;
  const double current_uncertainty = Utility(*marginal, active_slam.planner.utility);
  if (!(current_uncertainty > 0.0 && std::isfinite(current_uncertainty))) {
    return FailProgram(kExitPlanningFailure,
                NumericalFailureError("the current node " + std::to_string(current) +
                                      " has no positive-definite covariance (U " +
                                      ExactNumber(current_uncertainty) +
                                      "): is it the fixed node?"));
  }
  if (settings.auto_threshold) {
    active_slam.planner.uncertainty_threshold = kAutoThresholdFactor * current_uncertainty;
  }

  // The event, planned by the plugin: it trains (and fits) the saliency GP on the snapshot's
  // keyframes with saliency, and plans with the default (prior-only) registration model.
  ActiveSlamPlugin plugin;
  if (Status initialized = plugin.Initialize(active_slam.ToConfig()); !initialized.ok()) {
    return FailProgram(kExitBadInput, initialized.WithContext("flags"));
  }
  if (Status trained = plugin.OnSnapshot(*snapshot); !trained.ok()) {
    return FailProgram(ExitCodeOf(trained), trained.WithContext("training the saliency GP"));
  }
  const SaliencyGpOptions& gp = plugin.saliency()->options();
  std::printf("%s: %d nodes (%zu with saliency), current %lld at (%.2f, %.2f, %.2f), U %.4g, "
              "threshold %.4g%s; GP l %.3g, sigma0 %.3g, noise %.3g%s\n",
              FLAGS_graph.c_str(), (*snapshot)->num_nodes(), saliency->size(),
              static_cast<long long>(current), current_pose.translation.x(),
              current_pose.translation.y(), current_pose.translation.z(), current_uncertainty,
              active_slam.planner.uncertainty_threshold, settings.auto_threshold ? " (auto)" : "",
              gp.length_scale, gp.signal_variance, gp.noise_variance,
              active_slam.fit_gp ? " (fitted)" : "");
  auto result = plugin.Plan(current, *lookahead);
  if (!result.ok()) return FailProgram(ExitCodeOf(result.status()), result.status().WithContext("planning"));

  std::printf("%s\n", result->stats.ToString().c_str());
  std::printf("action %s (%s): predicted U %.4g over %.2f m (revisit %.2f m, %.2f expected "
              "registrations); exploring: U %.4g; threshold %.4g\n",
              ToString(result->action), ToString(result->status), result->predicted_uncertainty,
              result->predicted_length, result->revisit_distance, result->expected_registrations,
              result->explore_uncertainty, active_slam.planner.uncertainty_threshold);
  if (!FLAGS_json.empty()) {
    const Status written = WriteFileAtomically(
        FLAGS_json, PlanJson(*result, current, current_uncertainty,
                             active_slam.planner.uncertainty_threshold));
    if (!written.ok()) return FailProgram(kExitBadInput, written);
  }
  return 0;
}

}  // namespace
}  // namespace oasis

int main(int argc, char** argv) {
  oasis::plan::RegisterSettingsFlags(oasis::ProgramDefaults());
  oasis::InitProgram(&argc, &argv,
      "plan one active-SLAM planning event: oasis_plan --graph=F.g2o --saliency=S.csv "
      "--lookahead=L.csv [--current=ID] [--budget_ms=N] [--iterations=K] [--seed=K] "
      "[--json=OUT]");
  return oasis::Run();
}
