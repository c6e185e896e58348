// Initial estimates for a pose graph before nonlinear optimization.
//
// - kAsGiven: keep the current estimate (for a g2o file, its vertices: usually dead reckoning).
// - kSpanningTree: compose relative-pose measurements along a breadth-first spanning tree from
//   the gauge node (odometry chaining).
// - kChordal: the chordal relaxation (Martinec & Pajdla 2007; Carlone et al., ICRA 2015).
//   Rotations first: minimize Σ w_ab ‖R_b − R_a R_ab‖²_F over unconstrained 3×3 matrices (linear,
//   three independent right-hand sides sharing one sparse system), project each onto SO(3) by SVD;
//   then translations: with rotations fixed, the relative-pose translation residual
//   R_mᵀ(R_aᵀ(p_b − p_a) − p_m) is linear in the positions, solved by weighted least squares
//   with each edge's translational information. Escapes the local minima that odometry
//   initialization falls into (torus3D).
//
// Only relative-pose factors take part; the gauge node (the first fixed node, else the first
// node with a pose prior, else the first node) keeps its pose, and nodes not connected to it
// through relative poses keep theirs.
#pragma once

#include <string>

#include "oasis/core/pose_graph.h"
#include "oasis/base/status.h"

namespace oasis {

enum class InitializationMethod { kAsGiven, kSpanningTree, kChordal };

const char* ToString(InitializationMethod method);
// "odometry" (the given estimate, as in a g2o file's vertices), "spanning-tree", "chordal".
StatusOr<InitializationMethod> ParseInitializationMethod(const std::string& name);

struct InitializationReport {
  NodeId gauge_node = 0;
  int initialized_nodes = 0;   // nodes whose estimate was replaced
  int unconnected_nodes = 0;   // nodes not reachable from the gauge through relative poses
};

// Replaces the estimates of `graph` per `method`. FailedPrecondition for an empty graph;
// NumericalFailure if the chordal system cannot be factorized.
StatusOr<InitializationReport> Initialize(InitializationMethod method, PoseGraph* graph);

}  // namespace oasis
