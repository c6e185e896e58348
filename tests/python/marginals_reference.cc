// The C++ side of the Python bindings' marginals test: reads a g2o graph, optimizes it when asked,
// and prints each node's id and its 6 × 6 marginal covariance (CovarianceRecovery), row by row,
// as the shortest text that reads back exactly.
//
//   oasis_marginals_reference GRAPH.g2o [--optimize]
#include <cstdio>
#include <string>

#include "oasis/base/number_text.h"
#include "oasis/core/covariance_recovery.h"
#include "oasis/core/g2o_io.h"
#include "oasis/core/g2o_pose_graph.h"

int main(int argc, char** argv) {
  using namespace oasis;
  if (argc < 2) {
    std::fprintf(stderr, "usage: oasis_marginals_reference GRAPH.g2o [--optimize]\n");
    return 1;
  }
  const auto fail = [](const Status& status) {
    std::fprintf(stderr, "oasis_marginals_reference: %s\n", status.ToString().c_str());
    return 1;
  };
  StatusOr<G2oGraph> g2o = ReadG2oFile(argv[1]);
  if (!g2o.ok()) return fail(g2o.status());
  StatusOr<PoseGraph> graph = PoseGraphFromG2o(*g2o);
  if (!graph.ok()) return fail(graph.status());
  if (argc > 2 && std::string(argv[2]) == "--optimize") {
    StatusOr<SolveSummary> summary = graph->Optimize();
    if (!summary.ok()) return fail(summary.status());
  }
  StatusOr<std::shared_ptr<const InformationSnapshot>> snapshot = graph->TakeSnapshot();
  if (!snapshot.ok()) return fail(snapshot.status());
  StatusOr<CovarianceRecovery> covariance = CovarianceRecovery::Create(*snapshot);
  if (!covariance.ok()) return fail(covariance.status());
  for (const NodeId id : graph->node_ids()) {
    StatusOr<Matrix6d> marginal = covariance->Marginal(id);
    if (!marginal.ok()) return fail(marginal.status());
    std::printf("%lld", static_cast<long long>(id));
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) std::printf(" %s", ExactNumber((*marginal)(r, c)).c_str());
    }
    std::printf("\n");
  }
  return 0;
}
