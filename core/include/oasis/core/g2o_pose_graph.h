// The glue between g2o data (g2o_io.h) and a PoseGraph: vertices become nodes, EDGE_SE3:QUAT
// lines relative-pose factors, FIX lines fixed nodes.
#pragma once

#include "oasis/core/g2o_io.h"
#include "oasis/core/pose_graph.h"
#include "oasis/base/status.h"

namespace oasis {

struct G2oToGraphOptions {
  // When the file has no FIX line and no other gauge, fix its first vertex (as Ceres' pose-graph
  // example does). Default true.
  bool fix_first_vertex_without_gauge = true;
};

// Errors name the line of the offending vertex or edge.
StatusOr<PoseGraph> PoseGraphFromG2o(const G2oGraph& g2o, const G2oToGraphOptions& options = {});

// The graph's nodes (current estimates), fixed nodes and relative-pose factors. g2o's SE3 format
// has no camera, depth, attitude or prior edges: those are left out and counted in
// `skipped_factors` (if non-null).
G2oGraph PoseGraphToG2o(const PoseGraph& graph, int* skipped_factors = nullptr);

}  // namespace oasis
