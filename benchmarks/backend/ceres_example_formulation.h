// The peer the backend is measured against: the formulation of Ceres' own pose-graph example
// (examples/slam/pose_graph_3d, Ceres 2.1), re-implemented from its published description —
// autodiff relative-pose error [R_aᵀ(p_b − p_a) − p_ab; 2·vec(q_ab · q_estᵀ⁻¹)], Ceres'
// EigenQuaternionManifold, SPARSE_NORMAL_CHOLESKY, at most 200 iterations, the first pose held
// constant, from the file's initial guess — with the whitening corrected to Lᵀ.
#pragma once

#include <string>

#include "oasis/core/g2o_io.h"

namespace oasis::benchmarks {

struct PeerResult {
  std::string termination;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  double solve_seconds = 0.0;
};

PeerResult SolveWithCeresExampleFormulation(const G2oGraph& graph);

}  // namespace oasis::benchmarks
