#include "oasis/core/g2o_pose_graph.h"

#include <string>

#include "oasis/factors/relative_pose_factor.h"

namespace oasis {

StatusOr<PoseGraph> PoseGraphFromG2o(const G2oGraph& g2o, const G2oToGraphOptions& options) {
  PoseGraph graph;
  for (const G2oVertex& vertex : g2o.vertices) {
    const Status status = graph.AddNode(vertex.id, vertex.pose);
    if (!status.ok()) return status.WithContext("line " + std::to_string(vertex.line));
  }
  for (const G2oEdge& edge : g2o.edges) {
    const auto factor = graph.AddRelativePose(edge.from, edge.to, edge.measurement, edge.information);
    if (!factor.ok()) return factor.status().WithContext("line " + std::to_string(edge.line));
  }
  for (NodeId id : g2o.fixed) OASIS_RETURN_IF_ERROR(graph.SetFixed(id));
  if (!graph.has_gauge() && options.fix_first_vertex_without_gauge && graph.num_nodes() > 0) {
    OASIS_RETURN_IF_ERROR(graph.SetFixed(graph.node_ids().front()));
  }
  return graph;
}

G2oGraph PoseGraphToG2o(const PoseGraph& graph, int* skipped_factors) {
  G2oGraph g2o;
  for (NodeId id : graph.node_ids()) {
    g2o.vertices.push_back(G2oVertex{id, *graph.Estimate(id), 0});
    if (graph.IsFixed(id)) g2o.fixed.push_back(id);
  }
  int skipped = 0;
  for (const auto& record : graph.factors()) {
    const auto* relative = dynamic_cast<const RelativePoseFactor*>(record.factor.get());
    if (relative == nullptr) {
      ++skipped;
      continue;
    }
    g2o.edges.push_back(G2oEdge{record.nodes[0], record.nodes[1], relative->measurement(),
                                relative->information(), 0});
  }
  if (skipped_factors != nullptr) *skipped_factors = skipped;
  return g2o;
}

}  // namespace oasis
