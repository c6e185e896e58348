// bench_stale_linearization: how far a factor carried between planning events would be from the
// current linearization (issue "Whole planning events that do not slow down as the map grows").
//
// An up- or down-dated Cholesky factor (cholmod_updown, cholmod_rowadd) keeps the old factors'
// information at the linearization point of the event that factorized them and adds the new
// factors' rows. That is exact only if SLAM's estimates of the old poses did not move. This
// program measures the error such a factor would carry, without building it: it grows a pose
// graph event by event (the first `--first` vertices, then `--step` more per event), optimizes
// it as SLAM does, and compares, at every event,
//   exact:  Λ with every factor linearized at the current estimates;
//   stale:  Λ with the old vertices at the previous event's estimates (the new ones at theirs),
//           which is what the updated factor represents;
// by the newest vertex's marginal covariance (U = det(Σ)^(1/6), the planner's criterion) and by
// the marginals of ten vertices spread over the map (relative Frobenius error). The updated
// factor's own roundoff is left out: this is the error of the linearization it keeps.
//
//   bench_stale_linearization [--graph=F.g2o] [--poses=2000] [--first=200] [--step=20] [--json=OUT]
//
// Without --graph, a synthetic lawnmower survey (oasis_generate_graph's) of --poses keyframes.
// The vertices are taken in the file's order.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "oasis/core/covariance_recovery.h"
#include "oasis/core/g2o_pose_graph.h"
#include "oasis/support/json_writer.h"
#include "oasis/support/lawnmower_graph.h"
#include "oasis/survey/survey_output.h"
#include "oasis/support/program.h"

DEFINE_string(graph, "", "a g2o file (default: a synthetic lawnmower survey)");
DEFINE_int32(poses, 2000, "keyframes of the synthetic survey");
DEFINE_int32(first, 200, "vertices of the first event");
DEFINE_int32(step, 20, "vertices added per event");
DEFINE_string(json, "", "write the events and the medians here (JSON)");

namespace oasis::benchmarks {
namespace {

using survey::Median;


struct EventError {
  int vertices = 0;
  double largest_shift_m = 0.0;       // how far the old vertices' estimates moved since last event
  double current_u_error = 0.0;       // |U_stale / U_exact − 1| at the newest vertex
  double largest_marginal_error = 0.0;  // max over the sampled vertices of ‖Σ_s − Σ‖_F / ‖Σ‖_F
};

double Utility(const Matrix6d& covariance) { return std::pow(covariance.determinant(), 1.0 / 6.0); }

// The first `count` vertices of `full` and the edges among them. New vertices start from the
// file's guess carried by the last old vertex's move: guess(v) = e(last) · file(last)⁻¹ · file(v).
G2oGraph Prefix(const G2oGraph& full, int count, const std::vector<Pose3>& estimates) {
  G2oGraph prefix;
  std::unordered_map<NodeId, int> index;
  const int known = static_cast<int>(estimates.size());
  for (int i = 0; i < count; ++i) {
    G2oVertex vertex = full.vertices[i];
    if (i < known) {
      vertex.pose = estimates[i];
    } else if (known > 0) {
      vertex.pose = estimates[known - 1] * full.vertices[known - 1].pose.Inverse() * vertex.pose;
    }
    index[vertex.id] = i;
    prefix.vertices.push_back(vertex);
  }
  for (const G2oEdge& edge : full.edges) {
    if (index.count(edge.from) > 0 && index.count(edge.to) > 0) prefix.edges.push_back(edge);
  }
  for (NodeId id : full.fixed) {
    if (index.count(id) > 0) prefix.fixed.push_back(id);
  }
  return prefix;
}

StatusOr<std::vector<Matrix6d>> Marginals(const PoseGraph& graph, const std::vector<NodeId>& ids) {
  OASIS_ASSIGN_OR_RETURN(const auto snapshot, graph.TakeSnapshot());
  OASIS_ASSIGN_OR_RETURN(const CovarianceRecovery covariance, CovarianceRecovery::Create(snapshot));
  std::vector<Matrix6d> marginals;
  for (NodeId id : ids) {
    OASIS_ASSIGN_OR_RETURN(const Matrix6d marginal, covariance.Marginal(id));
    marginals.push_back(marginal);
  }
  return marginals;
}

// One event of `count` vertices, the previous event's estimates in `estimates` (updated).
StatusOr<EventError> Event(const G2oGraph& full, int count, std::vector<Pose3>* estimates) {
  OASIS_ASSIGN_OR_RETURN(PoseGraph graph, PoseGraphFromG2o(Prefix(full, count, *estimates)));
  OASIS_RETURN_IF_ERROR(graph.Optimize().status());
  const std::vector<Pose3> previous = *estimates;
  estimates->clear();
  for (int i = 0; i < count; ++i) {
    OASIS_ASSIGN_OR_RETURN(const Pose3 estimate, graph.Estimate(full.vertices[i].id));
    estimates->push_back(estimate);
  }
  std::vector<NodeId> sampled;
  for (int k = 0; k < 10; ++k) sampled.push_back(full.vertices[(count - 1) * k / 10].id);
  sampled.push_back(full.vertices[count - 1].id);  // the newest: the planner's current keyframe
  OASIS_ASSIGN_OR_RETURN(const std::vector<Matrix6d> exact, Marginals(graph, sampled));
  EventError error;
  error.vertices = count;
  for (size_t i = 0; i < previous.size(); ++i) {
    error.largest_shift_m = std::max(
        error.largest_shift_m, (previous[i].translation - (*estimates)[i].translation).norm());
    OASIS_RETURN_IF_ERROR(graph.SetEstimate(full.vertices[i].id, previous[i]));
  }
  OASIS_ASSIGN_OR_RETURN(const std::vector<Matrix6d> stale, Marginals(graph, sampled));
  error.current_u_error = std::abs(Utility(stale.back()) / Utility(exact.back()) - 1.0);
  for (size_t k = 0; k < sampled.size(); ++k) {
    error.largest_marginal_error = std::max(error.largest_marginal_error,
                                            (stale[k] - exact[k]).norm() / exact[k].norm());
  }
  return error;
}

int Main() {
  G2oGraph full;
  std::string source = FLAGS_graph;
  if (FLAGS_graph.empty()) {
    LawnmowerGraphOptions options;
    options.num_poses = FLAGS_poses;
    auto generated = GenerateLawnmowerGraph(options);
    if (!generated.ok()) return FailProgram(generated.status());
    full = std::move(generated->graph);
    source = "lawnmower survey, " + std::to_string(FLAGS_poses) + " keyframes";
  } else {
    auto read = ReadG2oFile(FLAGS_graph);
    if (!read.ok()) return FailProgram(read.status());
    full = std::move(*read);
  }
  const int total = static_cast<int>(full.vertices.size());
  if (FLAGS_first < 2 || FLAGS_first > total || FLAGS_step < 1) {
    return FailProgram(InvalidArgumentError("--first must be in [2, " + std::to_string(total) +
                                     "] and --step >= 1, got " + std::to_string(FLAGS_first) +
                                     " and " + std::to_string(FLAGS_step)));
  }
  std::fprintf(stderr, "%s: %d vertices, %zu edges; events of %d, then +%d\n", source.c_str(),
               total, full.edges.size(), FLAGS_first, FLAGS_step);
  std::vector<Pose3> estimates;
  std::vector<EventError> events;
  for (int count = FLAGS_first; count <= total; count += FLAGS_step) {
    auto event = Event(full, count, &estimates);
    if (!event.ok()) return FailProgram(event.status().WithContext(std::to_string(count) + " vertices"));
    if (count > FLAGS_first) events.push_back(*event);  // the first event has nothing carried
    if (events.size() % 10 == 1 && count > FLAGS_first) {
      std::fprintf(stderr, "  %d of %d vertices\n", count, total);
    }
  }
  std::printf("%10s %14s %16s %20s\n", "vertices", "largest_shift_m", "current_U_error",
              "largest_marginal_err");
  std::vector<double> shifts, u_errors, marginal_errors;
  for (const EventError& e : events) {
    std::printf("%10d %14.4f %16.2e %20.2e\n", e.vertices, e.largest_shift_m, e.current_u_error,
                e.largest_marginal_error);
    shifts.push_back(e.largest_shift_m);
    u_errors.push_back(e.current_u_error);
    marginal_errors.push_back(e.largest_marginal_error);
  }
  const auto largest = [](const std::vector<double>& v) {
    return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
  };
  std::printf("%zu events: median / largest shift %.4f / %.4f m, current-U error %.2e / %.2e, "
              "marginal error %.2e / %.2e\n",
              events.size(), Median(shifts), largest(shifts), Median(u_errors), largest(u_errors),
              Median(marginal_errors), largest(marginal_errors));
  if (!FLAGS_json.empty()) {
    JsonWriter json;
    json.BeginObject().Key("source").String(source).Key("events").BeginArray();
    for (const EventError& e : events) {
      json.BeginObject()
          .Key("vertices").Int(e.vertices)
          .Key("event_largest_shift_m").Double(e.largest_shift_m)
          .Key("current_uncertainty_relative_error").Double(e.current_u_error)
          .Key("event_largest_marginal_relative_error").Double(e.largest_marginal_error)
          .EndObject();
    }
    json.EndArray()
        .Key("median_largest_shift_m").Double(Median(shifts))
        .Key("largest_shift_m").Double(largest(shifts))
        .Key("median_current_uncertainty_relative_error").Double(Median(u_errors))
        .Key("largest_current_uncertainty_relative_error").Double(largest(u_errors))
        .Key("median_largest_marginal_relative_error").Double(Median(marginal_errors))
        .Key("largest_marginal_relative_error").Double(largest(marginal_errors))
        .EndObject();
    const Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) return FailProgram(written);
  }
  return 0;
}

}  // namespace
}  // namespace oasis::benchmarks

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv,
      "the error a factor carried between planning events would have: bench_stale_linearization "
      "[--graph=F.g2o] [--poses=2000] [--first=200] [--step=20] [--json=OUT]");
  return oasis::benchmarks::Main();
}
