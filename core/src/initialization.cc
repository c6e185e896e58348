#include "oasis/core/initialization.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SVD>
#include <Eigen/SparseCore>
#include <deque>
#include <sstream>
#include <unordered_map>

#include "oasis/factors/pose_prior_factor.h"
#include "oasis/factors/relative_pose_factor.h"

namespace oasis {
namespace {

// A relative-pose measurement between two node indices.
struct RelativeEdge {
  int a;
  int b;
  const RelativePoseFactor* factor;
};

// The graph's relative-pose edges, node indices, gauge and the nodes connected to it.
struct RelativeGraph {
  std::vector<RelativeEdge> edges;
  std::vector<std::vector<int>> incident;  // edge indices per node
  int gauge = 0;
  std::vector<int> tree_parent_edge;       // BFS tree from the gauge; -1 for the gauge/unreached
  std::vector<int> order;                  // BFS order of the connected nodes (gauge first)
};

int GaugeIndex(const PoseGraph& graph, const std::unordered_map<NodeId, int>& index_of) {
  const auto& ids = graph.node_ids();
  for (size_t i = 0; i < ids.size(); ++i) {
    if (graph.IsFixed(ids[i])) return static_cast<int>(i);
  }
  for (const auto& record : graph.factors()) {
    if (dynamic_cast<const PosePriorFactor*>(record.factor.get()) != nullptr) {
      return index_of.at(record.nodes[0]);
    }
  }
  return 0;
}

RelativeGraph BuildRelativeGraph(const PoseGraph& graph) {
  std::unordered_map<NodeId, int> index_of;
  for (size_t i = 0; i < graph.node_ids().size(); ++i) index_of[graph.node_ids()[i]] = i;
  RelativeGraph relative;
  relative.incident.resize(graph.num_nodes());
  for (const auto& record : graph.factors()) {
    const auto* factor = dynamic_cast<const RelativePoseFactor*>(record.factor.get());
    if (factor == nullptr) continue;
    const int e = static_cast<int>(relative.edges.size());
    relative.edges.push_back({index_of.at(record.nodes[0]), index_of.at(record.nodes[1]), factor});
    relative.incident[relative.edges.back().a].push_back(e);
    relative.incident[relative.edges.back().b].push_back(e);
  }
  relative.gauge = GaugeIndex(graph, index_of);
  relative.tree_parent_edge.assign(graph.num_nodes(), -1);
  std::vector<bool> seen(graph.num_nodes(), false);
  std::deque<int> queue{relative.gauge};
  seen[relative.gauge] = true;
  while (!queue.empty()) {
    const int node = queue.front();
    queue.pop_front();
    relative.order.push_back(node);
    for (int e : relative.incident[node]) {
      const int other = relative.edges[e].a == node ? relative.edges[e].b : relative.edges[e].a;
      if (seen[other]) continue;
      seen[other] = true;
      relative.tree_parent_edge[other] = e;
      queue.push_back(other);
    }
  }
  return relative;
}

std::vector<Pose3> CurrentEstimates(const PoseGraph& graph) {
  std::vector<Pose3> poses;
  for (NodeId id : graph.node_ids()) poses.push_back(*graph.Estimate(id));
  return poses;
}

Status WriteEstimates(const RelativeGraph& relative, const std::vector<Pose3>& poses,
                      PoseGraph* graph) {
  for (int node : relative.order) {
    OASIS_RETURN_IF_ERROR(graph->SetEstimate(graph->node_ids()[node], poses[node]));
  }
  return Status::Ok();
}

std::vector<Pose3> SpanningTreePoses(const RelativeGraph& relative, std::vector<Pose3> poses) {
  for (int node : relative.order) {
    const int e = relative.tree_parent_edge[node];
    if (e < 0) continue;
    const RelativeEdge& edge = relative.edges[e];
    const Pose3& T_a_b = edge.factor->measurement();
    poses[node] = edge.b == node ? poses[edge.a] * T_a_b : poses[edge.b] * T_a_b.Inverse();
  }
  return poses;
}

// Maps each connected node except the gauge to consecutive unknown blocks.
std::vector<int> UnknownIndices(const RelativeGraph& relative, int num_nodes) {
  std::vector<int> unknown(num_nodes, -1);
  int next = 0;
  for (int node : relative.order) {
    if (node != relative.gauge) unknown[node] = next++;
  }
  return unknown;
}

// Solves the normal equations (Σ_rows w aᵀa) X = Σ_rows w aᵀ b, one column of X per right-hand
// side, by sparse Cholesky.
StatusOr<Eigen::MatrixXd> SolveNormalEquations(int size,
                                               const std::vector<Eigen::Triplet<double>>& triplets,
                                               const Eigen::MatrixXd& rhs) {
  Eigen::SparseMatrix<double> normal(size, size);
  normal.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholesky(normal);
  if (cholesky.info() != Eigen::Success) {
    return NumericalFailureError("chordal initialization: the normal equations are singular");
  }
  return Eigen::MatrixXd(cholesky.solve(rhs));
}

// Adds w·(block pattern) for a residual  C_a x_a + C_b x_b − c  to the normal equations,
// where unknown index −1 marks the gauge (its term moves to the right-hand side).
void AccumulateResidual(int ua, const Eigen::MatrixXd& C_a, const Eigen::MatrixXd& x_a_known,
                        int ub, const Eigen::MatrixXd& C_b, const Eigen::MatrixXd& x_b_known,
                        const Eigen::MatrixXd& c, const Eigen::MatrixXd& W, int block,
                        std::vector<Eigen::Triplet<double>>* triplets, Eigen::MatrixXd* rhs) {
  Eigen::MatrixXd known = c;  // what remains after moving the gauge's term right
  if (ua < 0) known -= C_a * x_a_known;
  if (ub < 0) known -= C_b * x_b_known;
  const int unknowns[2] = {ua, ub};
  const Eigen::MatrixXd* C[2] = {&C_a, &C_b};
  for (int k = 0; k < 2; ++k) {
    if (unknowns[k] < 0) continue;
    const Eigen::MatrixXd CtW = C[k]->transpose() * W;
    rhs->middleRows(block * unknowns[k], block) += CtW * known;
    for (int l = 0; l < 2; ++l) {
      if (unknowns[l] < 0) continue;
      const Eigen::MatrixXd H = CtW * *C[l];
      for (int r = 0; r < block; ++r)
        for (int s = 0; s < block; ++s)
          triplets->emplace_back(block * unknowns[k] + r, block * unknowns[l] + s, H(r, s));
    }
  }
}

Eigen::Matrix3d ProjectToRotation(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

StatusOr<std::vector<Pose3>> ChordalPoses(const RelativeGraph& relative, std::vector<Pose3> poses) {
  const int n = static_cast<int>(poses.size());
  const std::vector<int> unknown = UnknownIndices(relative, n);
  const int num_unknown = static_cast<int>(relative.order.size()) - 1;
  if (num_unknown <= 0) return poses;

  // Rotations. Row-vector form of R_b = R_a R_ab: with X_i = R_iᵀ (3×3, columns = rows of R_i),
  // X_b − R_abᵀ X_a = 0 — three right-hand sides (the columns of X) with one shared matrix.
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(3 * num_unknown, 3);
  const Eigen::Matrix3d gauge_X = poses[relative.gauge].rotation_matrix().transpose();
  for (const RelativeEdge& edge : relative.edges) {
    if (unknown[edge.a] < 0 && edge.a != relative.gauge) continue;  // not connected
    const Eigen::Matrix3d R_ab = edge.factor->measurement().rotation_matrix();
    const double weight = edge.factor->information().bottomRightCorner<3, 3>().trace() / 3.0;
    AccumulateResidual(unknown[edge.a], -R_ab.transpose(), gauge_X, unknown[edge.b],
                       Eigen::Matrix3d::Identity(), gauge_X, Eigen::Matrix3d::Zero(),
                       weight * Eigen::Matrix3d::Identity(), 3, &triplets, &rhs);
  }
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd X, SolveNormalEquations(3 * num_unknown, triplets, rhs));
  for (int node : relative.order) {
    if (unknown[node] < 0) continue;
    const Eigen::Matrix3d R = ProjectToRotation(X.middleRows<3>(3 * unknown[node]).transpose());
    poses[node].rotation = Eigen::Quaterniond(R).normalized();
  }

  // Translations: r = R_mᵀ R_aᵀ (p_b − p_a) − R_mᵀ p_m, weighted by the translational information.
  triplets.clear();
  rhs = Eigen::MatrixXd::Zero(3 * num_unknown, 1);
  const Eigen::MatrixXd gauge_p = poses[relative.gauge].translation;
  for (const RelativeEdge& edge : relative.edges) {
    if (unknown[edge.a] < 0 && edge.a != relative.gauge) continue;
    const Pose3& T_m = edge.factor->measurement();
    const Eigen::Matrix3d R_m_w =
        T_m.rotation_matrix().transpose() * poses[edge.a].rotation_matrix().transpose();
    const Eigen::Vector3d c = T_m.rotation_matrix().transpose() * T_m.translation;
    const Eigen::Matrix3d W = edge.factor->information().topLeftCorner<3, 3>();
    AccumulateResidual(unknown[edge.a], -R_m_w, gauge_p, unknown[edge.b], R_m_w, gauge_p, c, W, 3,
                       &triplets, &rhs);
  }
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd p, SolveNormalEquations(3 * num_unknown, triplets, rhs));
  for (int node : relative.order) {
    if (unknown[node] >= 0) poses[node].translation = p.middleRows<3>(3 * unknown[node]);
  }
  return poses;
}

}  // namespace

const char* ToString(InitializationMethod method) {
  switch (method) {
    case InitializationMethod::kAsGiven: return "odometry";
    case InitializationMethod::kSpanningTree: return "spanning-tree";
    case InitializationMethod::kChordal: return "chordal";
  }
  return "unknown";
}

StatusOr<InitializationMethod> ParseInitializationMethod(const std::string& name) {
  if (name == "odometry") return InitializationMethod::kAsGiven;
  if (name == "spanning-tree") return InitializationMethod::kSpanningTree;
  if (name == "chordal") return InitializationMethod::kChordal;
  return InvalidArgumentError("unknown initialization '" + name +
                              "' (expected odometry, spanning-tree, chordal)");
}

StatusOr<InitializationReport> Initialize(InitializationMethod method, PoseGraph* graph) {
  if (graph->num_nodes() == 0) return FailedPreconditionError("cannot initialize an empty graph");
  const RelativeGraph relative = BuildRelativeGraph(*graph);
  InitializationReport report;
  report.gauge_node = graph->node_ids()[relative.gauge];
  report.unconnected_nodes = graph->num_nodes() - static_cast<int>(relative.order.size());
  if (method == InitializationMethod::kAsGiven) return report;

  std::vector<Pose3> poses = CurrentEstimates(*graph);
  if (method == InitializationMethod::kSpanningTree) {
    poses = SpanningTreePoses(relative, std::move(poses));
  } else {
    OASIS_ASSIGN_OR_RETURN(poses, ChordalPoses(relative, std::move(poses)));
  }
  OASIS_RETURN_IF_ERROR(WriteEstimates(relative, poses, graph));
  report.initialized_nodes = static_cast<int>(relative.order.size()) - 1;
  return report;
}

}  // namespace oasis
