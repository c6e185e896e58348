#include "ceres_example_formulation.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <map>
#include <memory>
#include <vector>

namespace oasis::benchmarks {
namespace {

struct PoseParameters {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

// Residual of the peer formulation; see the header.
class PeerRelativePoseError {
 public:
  PeerRelativePoseError(const Pose3& T_a_b, const Matrix6d& sqrt_information)
      : T_a_b_(T_a_b), sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* const p_a_ptr, const T* const q_a_ptr, const T* const p_b_ptr,
                  const T* const q_b_ptr, T* residuals_ptr) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_a(p_a_ptr);
    Eigen::Map<const Eigen::Quaternion<T>> q_a(q_a_ptr);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_b(p_b_ptr);
    Eigen::Map<const Eigen::Quaternion<T>> q_b(q_b_ptr);
    const Eigen::Quaternion<T> q_a_inverse = q_a.conjugate();
    const Eigen::Quaternion<T> q_ab_estimated = q_a_inverse * q_b;
    const Eigen::Matrix<T, 3, 1> p_ab_estimated = q_a_inverse * (p_b - p_a);
    const Eigen::Quaternion<T> delta_q =
        T_a_b_.rotation.template cast<T>() * q_ab_estimated.conjugate();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> residuals(residuals_ptr);
    residuals.template head<3>() = p_ab_estimated - T_a_b_.translation.template cast<T>();
    residuals.template tail<3>() = T(2.0) * delta_q.vec();
    residuals.applyOnTheLeft(sqrt_information_.template cast<T>());
    return true;
  }

 private:
  Pose3 T_a_b_;
  Matrix6d sqrt_information_;
};

}  // namespace

PeerResult SolveWithCeresExampleFormulation(const G2oGraph& graph) {
  std::map<NodeId, PoseParameters> poses;
  for (const G2oVertex& vertex : graph.vertices) {
    poses[vertex.id] = {vertex.pose.translation, vertex.pose.rotation};
  }
  ceres::Problem problem;
  ceres::Manifold* quaternion_manifold = new ceres::EigenQuaternionManifold;
  for (const G2oEdge& edge : graph.edges) {
    const Matrix6d sqrt_information = edge.information.llt().matrixU();  // Lᵀ (corrected)
    auto* cost = new ceres::AutoDiffCostFunction<PeerRelativePoseError, 6, 3, 4, 3, 4>(
        new PeerRelativePoseError(edge.measurement, sqrt_information));
    PoseParameters& a = poses.at(edge.from);
    PoseParameters& b = poses.at(edge.to);
    problem.AddResidualBlock(cost, nullptr, a.p.data(), a.q.coeffs().data(), b.p.data(),
                             b.q.coeffs().data());
    problem.SetManifold(a.q.coeffs().data(), quaternion_manifold);
    problem.SetManifold(b.q.coeffs().data(), quaternion_manifold);
  }
  PoseParameters& first = poses.begin()->second;
  problem.SetParameterBlockConstant(first.p.data());
  problem.SetParameterBlockConstant(first.q.coeffs().data());

  ceres::Solver::Options options;
  options.max_num_iterations = 200;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  PeerResult result;
  result.termination = ceres::TerminationTypeToString(summary.termination_type);
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  result.solve_seconds = summary.total_time_in_seconds;
  return result;
}

}  // namespace oasis::benchmarks
