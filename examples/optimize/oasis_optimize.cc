// oasis_optimize: optimizes a 3-D g2o pose graph and writes the result.
//
//   oasis_optimize --input=F.g2o [--output=O.g2o] [--tum=T.txt] [--json=S.json]
//                  [--init=odometry|spanning-tree|chordal] [--information=strict|repair]
//
// Prints a one-line summary. A bad file is refused with the line number and nothing is written;
// the exit code is 1 for bad input, 2 when the solver fails, 0 otherwise.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "oasis/base/atomic_file.h"
#include "oasis/core/g2o_io.h"
#include "oasis/core/g2o_pose_graph.h"
#include "oasis/core/initialization.h"
#include "oasis/core/pose_graph.h"
#include "oasis/core/tum_io.h"
#include "oasis/support/json_writer.h"
#include "oasis/support/program.h"

DEFINE_string(input, "", "g2o file to optimize (VERTEX_SE3:QUAT, EDGE_SE3:QUAT, FIX)");
DEFINE_string(output, "", "write the optimized graph here (g2o)");
DEFINE_string(tum, "", "write the optimized trajectory here (TUM: time x y z qx qy qz qw)");
DEFINE_string(json, "", "write the summary here (JSON)");
DEFINE_string(init, "chordal",
              "initial estimate: odometry (the file's vertices), spanning-tree (chained "
              "measurements) or chordal (rotations, then translations)");
DEFINE_string(information, "strict",
              "strict: refuse non-positive-definite information; repair: replace it by the "
              "nearest positive-definite matrix");
DEFINE_int32(max_iterations, 100, "solver iteration limit");
DEFINE_int32(threads, 1, "solver threads");
DEFINE_string(trust_region, "lm", "trust-region strategy: lm (Levenberg-Marquardt) or dogleg");
DEFINE_double(initial_trust_region_radius, 1e8, "initial trust-region radius of the solver");
DEFINE_string(ground_truth, "",
              "TUM trajectory of the true poses, one per vertex in file order: prints the "
              "position RMSE of the initial and the optimized estimate");
DEFINE_bool(report, false, "print the solver's full report to stderr");

namespace oasis {
namespace {

constexpr int kExitBadInput = 1;
constexpr int kExitSolverFailure = 2;


std::string SummaryJson(const SolveSummary& summary, InitializationMethod init,
                        double init_seconds, double total_seconds, double initial_rmse,
                        double final_rmse) {
  JsonWriter json;
  json.BeginObject()
      .Key("num_nodes").Int(summary.num_nodes)
      .Key("num_edges").Int(summary.num_factors)
      .Key("initialization").String(ToString(init))
      .Key("initial_cost").Double(summary.initial_cost)
      .Key("final_cost").Double(summary.final_cost)
      .Key("iterations").Int(summary.iterations)
      .Key("termination").String(summary.termination)
      .Key("init_seconds").Double(init_seconds)
      .Key("solve_seconds").Double(summary.solve_seconds)
      .Key("total_seconds").Double(total_seconds);
  if (std::isfinite(final_rmse)) {
    json.Key("initial_position_rmse").Double(initial_rmse).Key("final_position_rmse").Double(final_rmse);
  }
  json.EndObject();
  return json.str() + "\n";
}

// Root-mean-square position error of the graph's estimate against `truth` (same order).
double PositionRmse(const PoseGraph& graph, const std::vector<std::pair<double, Pose3>>& truth) {
  double sum = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    sum += (graph.Estimate(graph.node_ids()[i])->translation - truth[i].second.translation)
               .squaredNorm();
  }
  return std::sqrt(sum / truth.size());
}

std::vector<std::pair<double, Pose3>> Trajectory(const PoseGraph& graph) {
  std::vector<std::pair<double, Pose3>> stamped;
  for (size_t i = 0; i < graph.node_ids().size(); ++i) {
    const NodeId id = graph.node_ids()[i];
    const double time = graph.Metadata(id)->time;
    stamped.emplace_back(std::isfinite(time) ? time : static_cast<double>(i), *graph.Estimate(id));
  }
  return stamped;
}

int Run() {
  const auto start = std::chrono::steady_clock::now();
  if (FLAGS_input.empty()) return FailProgram(kExitBadInput, InvalidArgumentError("--input is required"));
  auto policy = ParseInformationPolicy(FLAGS_information);
  if (!policy.ok()) return FailProgram(kExitBadInput, policy.status().WithContext("--information"));
  auto init = ParseInitializationMethod(FLAGS_init);
  if (!init.ok()) return FailProgram(kExitBadInput, init.status().WithContext("--init"));
  SolveOptions options;
  options.max_iterations = FLAGS_max_iterations;
  options.num_threads = FLAGS_threads;
  options.initial_trust_region_radius = FLAGS_initial_trust_region_radius;
  if (FLAGS_trust_region == "dogleg") {
    options.trust_region = SolveOptions::TrustRegion::kDogleg;
  } else if (FLAGS_trust_region != "lm") {
    return FailProgram(kExitBadInput, InvalidArgumentError("--trust_region must be lm or dogleg, got '" +
                                                    FLAGS_trust_region + "'"));
  }
  if (Status valid = options.Validate(); !valid.ok()) return FailProgram(kExitBadInput, valid);

  G2oReadOptions read_options;
  read_options.information = *policy;
  G2oReadReport report;
  auto g2o = ReadG2oFile(FLAGS_input, read_options, &report);
  if (!g2o.ok()) return FailProgram(kExitBadInput, g2o.status());
  if (report.repaired_information > 0) {
    std::fprintf(stderr, "oasis_optimize: repaired %d information matrices (first at line %d)\n",
                 report.repaired_information, report.repaired_lines.front());
  }
  auto graph = PoseGraphFromG2o(*g2o);
  if (!graph.ok()) return FailProgram(kExitBadInput, graph.status().WithContext(FLAGS_input));

  std::vector<std::pair<double, Pose3>> truth;
  if (!FLAGS_ground_truth.empty()) {
    auto read = ReadTumTrajectoryFile(FLAGS_ground_truth);
    if (!read.ok()) return FailProgram(kExitBadInput, read.status());
    if (static_cast<int>(read->size()) != graph->num_nodes()) {
      return FailProgram(kExitBadInput, InvalidArgumentError(
                                     "--ground_truth has " + std::to_string(read->size()) +
                                     " poses for " + std::to_string(graph->num_nodes()) + " vertices"));
    }
    truth = std::move(read).value();
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double initial_rmse = truth.empty() ? nan : PositionRmse(*graph, truth);

  const auto init_start = std::chrono::steady_clock::now();
  auto initialized = Initialize(*init, &graph.value());
  if (!initialized.ok()) return FailProgram(kExitSolverFailure, initialized.status());
  const double init_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - init_start).count();

  auto summary = graph->Optimize(options);
  if (!summary.ok()) return FailProgram(kExitBadInput, summary.status());
  if (!summary->usable) {
    return FailProgram(kExitSolverFailure,
                NumericalFailureError("solver failed: " + summary->solver_report));
  }
  if (FLAGS_report) std::fprintf(stderr, "%s\n", summary->solver_report.c_str());
  if (!FLAGS_output.empty()) {
    const Status written = WriteG2oFile(FLAGS_output, PoseGraphToG2o(*graph));
    if (!written.ok()) return FailProgram(kExitBadInput, written);
  }
  if (!FLAGS_tum.empty()) {
    const Status written = WriteTumTrajectoryFile(FLAGS_tum, Trajectory(*graph));
    if (!written.ok()) return FailProgram(kExitBadInput, written);
  }
  const double total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %d nodes, %d edges, init %s, cost %.8g -> %.8g, %d iterations, %s, "
              "solve %.3f s, total %.3f s\n",
              FLAGS_input.c_str(), summary->num_nodes, summary->num_factors, ToString(*init),
              summary->initial_cost, summary->final_cost, summary->iterations,
              summary->termination.c_str(), summary->solve_seconds, total_seconds);
  const double final_rmse = truth.empty() ? nan : PositionRmse(*graph, truth);
  if (!truth.empty()) {
    std::printf("position RMSE against the ground truth: initial %.4f m, optimized %.4f m\n",
                initial_rmse, final_rmse);
  }
  if (!FLAGS_json.empty()) {
    const Status written = WriteFileAtomically(
        FLAGS_json,
        SummaryJson(*summary, *init, init_seconds, total_seconds, initial_rmse, final_rmse));
    if (!written.ok()) return FailProgram(kExitBadInput, written);
  }
  return 0;
}

}  // namespace
}  // namespace oasis

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv,
      "optimize a 3-D g2o pose graph: oasis_optimize --input=F.g2o [--output=O.g2o] "
      "[--tum=T.txt] [--json=S.json]");
  return oasis::Run();
}
