// bench_backend: the pose-graph backend against the peer formulation (Ceres' pose-graph example,
// whitening corrected) on the public 3-D datasets in ../shared/data/posegraphs.
//
// For each dataset: the peer from the file's initial guess, then oasis from the file's guess
// (--init=odometry) and from the chordal initialization; final cost ½Σ‖r‖², iterations, seconds.
// Pin OPENBLAS_NUM_THREADS=1 (CHOLMOD calls OpenBLAS); scripts/bench_backend does.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "ceres_example_formulation.h"
#include "oasis/core/g2o_io.h"
#include "oasis/core/g2o_pose_graph.h"
#include "oasis/core/initialization.h"
#include "oasis/support/flag_lists.h"
#include "oasis/support/json_writer.h"
#include "oasis/support/program.h"

DEFINE_string(data_dir, OASIS_SHARED_DATA_DIR "/posegraphs", "folder with the g2o datasets");
DEFINE_string(datasets,
              "tinyGrid3D,smallGrid3D,parking-garage,sphere2500,torus3D,sphere_bignoise_vertex3,"
              "cubicle",
              "comma-separated dataset names (cubicle is read with --information=repair)");
DEFINE_bool(peer, true, "also run the peer formulation");
DEFINE_string(json, "", "write the table here (JSON)");

namespace oasis::benchmarks {
namespace {

struct Row {
  std::string dataset;
  std::string solver;  // "peer", "oasis odometry", "oasis chordal"
  std::string termination;
  double final_cost = 0.0;
  int iterations = 0;
  double seconds = 0.0;
};

StatusOr<Row> RunOasis(const std::string& dataset, const G2oGraph& g2o,
                       InitializationMethod method) {
  const auto start = std::chrono::steady_clock::now();
  OASIS_ASSIGN_OR_RETURN(PoseGraph graph, PoseGraphFromG2o(g2o));
  OASIS_RETURN_IF_ERROR(Initialize(method, &graph).status());
  OASIS_ASSIGN_OR_RETURN(const SolveSummary summary, graph.Optimize());
  Row row;
  row.dataset = dataset;
  row.solver = std::string("oasis ") + ToString(method);
  row.termination = summary.termination;
  row.final_cost = summary.final_cost;
  row.iterations = summary.iterations;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

void Print(const Row& row) {
  std::printf("%-24s %-16s %14.6f %6d %9.3f  %s\n", row.dataset.c_str(), row.solver.c_str(),
              row.final_cost, row.iterations, row.seconds, row.termination.c_str());
  std::fflush(stdout);
}

int Run() {
  std::vector<Row> rows;
  std::printf("%-24s %-16s %14s %6s %9s  %s\n", "dataset", "solver", "final_cost", "iters",
              "seconds", "termination");
  for (const std::string& dataset : SplitCommaList(FLAGS_datasets)) {
    G2oReadOptions options;
    if (dataset == "cubicle") options.information = InformationPolicy::kRepair;
    const std::string path = FLAGS_data_dir + "/" + dataset + ".g2o";
    auto g2o = ReadG2oFile(path, options);
    if (!g2o.ok()) {
      std::printf("%-24s skipped: %s\n", dataset.c_str(), g2o.status().message().c_str());
      continue;
    }
    if (FLAGS_peer) {
      const PeerResult peer = SolveWithCeresExampleFormulation(*g2o);
      rows.push_back({dataset, "peer", peer.termination, peer.final_cost, peer.iterations,
                      peer.solve_seconds});
      Print(rows.back());
    }
    for (InitializationMethod method :
         {InitializationMethod::kAsGiven, InitializationMethod::kChordal}) {
      auto row = RunOasis(dataset, *g2o, method);
      if (!row.ok()) {
        std::printf("%-24s oasis %s failed: %s\n", dataset.c_str(), ToString(method),
                    row.status().message().c_str());
        continue;
      }
      rows.push_back(*row);
      Print(rows.back());
    }
  }
  if (!FLAGS_json.empty()) {
    JsonWriter json;
    json.BeginObject().Key("rows").BeginArray();
    for (const Row& row : rows) {
      json.BeginObject()
          .Key("dataset").String(row.dataset)
          .Key("solver").String(row.solver)
          .Key("termination").String(row.termination)
          .Key("final_cost").Double(row.final_cost)
          .Key("iterations").Int(row.iterations)
          .Key("seconds").Double(row.seconds)
          .EndObject();
    }
    json.EndArray().EndObject();
    const Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) {
      std::fprintf(stderr, "bench_backend: %s\n", written.message().c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace oasis::benchmarks

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv,
                     "the backend on the public pose graphs against a plain Ceres formulation: "
                     "bench_backend [--datasets=A,B] [--peer] [--json=OUT]");
  return oasis::benchmarks::Run();
}
