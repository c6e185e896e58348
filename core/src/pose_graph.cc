#include "oasis/core/pose_graph.h"

#include <ceres/ceres.h>

#include <array>
#include <chrono>
#include <cmath>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "oasis/core/snapshot_builder.h"
#include "oasis/factors/factor_information.h"
#include "oasis/core/pose3_manifold.h"
#include "oasis/core/pose_factor_cost_function.h"
#include "oasis/factors/pose_prior_factor.h"
#include "oasis/factors/relative_pose_factor.h"

namespace oasis {
namespace {

struct Node {
  std::array<double, kPoseAmbientSize> parameters;  // [x y z qx qy qz qw], Ceres' block
  NodeMetadata metadata;
  bool fixed = false;
};

Status ValidatePose(NodeId id, const Pose3& pose) {
  return CheckPose(pose, "node " + std::to_string(id) + ": pose");
}

std::string NodeNotFound(NodeId id) {
  std::ostringstream message;
  message << "node " << id << " is not in the graph";
  return message.str();
}

}  // namespace

class PoseGraph::Impl {
 public:
  Impl() {
    ceres::Problem::Options options;
    options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem = std::make_unique<ceres::Problem>(options);
  }

  // The poses a factor connects, at the current estimate.
  std::array<Pose3, 2> FactorPoses(int factor_index) const {
    std::array<Pose3, 2> poses;
    const auto& indices = factor_node_indices[factor_index];
    for (int k = 0; k < factors[factor_index].factor->num_poses(); ++k) {
      poses[k] = Pose3::FromParameters(nodes[indices[k]]->parameters.data());
    }
    return poses;
  }

  Status FactorError(int factor_index) const {
    std::ostringstream message;
    message << "factor " << factor_index << " (" << factors[factor_index].factor->type_name()
            << " on node";
    for (NodeId id : factors[factor_index].nodes) message << " " << id;
    message << ") cannot be evaluated at the current estimate";
    return NumericalFailureError(message.str());
  }

  std::vector<NodeId> ids;
  std::vector<std::unique_ptr<Node>> nodes;  // stable addresses: Ceres holds the parameter pointers
  std::unordered_map<NodeId, int> index_of;
  std::vector<FactorRecord> factors;
  std::vector<std::array<int, 2>> factor_node_indices;
  Pose3Manifold manifold;
  std::unique_ptr<ceres::Problem> problem;
  int num_priors = 0;
  int num_fixed = 0;
  std::uint64_t revision = 0;
};

PoseGraph::PoseGraph() : impl_(std::make_unique<Impl>()) {}
PoseGraph::~PoseGraph() = default;
PoseGraph::PoseGraph(PoseGraph&&) noexcept = default;
PoseGraph& PoseGraph::operator=(PoseGraph&&) noexcept = default;

Status PoseGraph::AddNode(NodeId id, const Pose3& initial_estimate, const NodeMetadata& metadata) {
  if (impl_->index_of.count(id) != 0) {
    std::ostringstream message;
    message << "node " << id << " is already in the graph";
    return AlreadyExistsError(message.str());
  }
  OASIS_RETURN_IF_ERROR(ValidatePose(id, initial_estimate));
  auto node = std::make_unique<Node>();
  Pose3(initial_estimate.translation, initial_estimate.rotation.normalized())
      .ToParameters(node->parameters.data());
  node->metadata = metadata;
  impl_->problem->AddParameterBlock(node->parameters.data(), kPoseAmbientSize, &impl_->manifold);
  impl_->index_of.emplace(id, static_cast<int>(impl_->nodes.size()));
  impl_->ids.push_back(id);
  impl_->nodes.push_back(std::move(node));
  ++impl_->revision;
  return Status::Ok();
}

StatusOr<int> PoseGraph::AddFactor(std::shared_ptr<const PoseFactor> factor,
                                   const std::vector<NodeId>& nodes, const RobustLoss& loss) {
  if (factor == nullptr) return InvalidArgumentError("factor is null");
  const int num_poses = factor->num_poses();
  if (static_cast<int>(nodes.size()) != num_poses || num_poses < 1 || num_poses > 2) {
    std::ostringstream message;
    message << factor->type_name() << " factor connects " << num_poses << " node(s), got "
            << nodes.size();
    return InvalidArgumentError(message.str());
  }
  if (num_poses == 2 && nodes[0] == nodes[1]) {
    std::ostringstream message;
    message << factor->type_name() << " factor connects node " << nodes[0] << " to itself";
    return InvalidArgumentError(message.str());
  }
  OASIS_RETURN_IF_ERROR(loss.Validate());
  std::array<int, 2> indices{-1, -1};
  std::vector<double*> blocks;
  for (int k = 0; k < num_poses; ++k) {
    auto it = impl_->index_of.find(nodes[k]);
    if (it == impl_->index_of.end()) return NotFoundError(NodeNotFound(nodes[k]));
    indices[k] = it->second;
    blocks.push_back(impl_->nodes[it->second]->parameters.data());
  }
  impl_->problem->AddResidualBlock(new PoseFactorCostFunction(factor), MakeCeresLoss(loss), blocks);
  if (dynamic_cast<const PosePriorFactor*>(factor.get()) != nullptr) ++impl_->num_priors;
  impl_->factors.push_back(FactorRecord{std::move(factor), nodes, loss});
  impl_->factor_node_indices.push_back(indices);
  ++impl_->revision;
  return static_cast<int>(impl_->factors.size()) - 1;
}

StatusOr<int> PoseGraph::AddRelativePose(NodeId a, NodeId b, const Pose3& T_a_b,
                                         const Matrix6d& information, const RobustLoss& loss) {
  auto factor = RelativePoseFactor::Create(T_a_b, information);
  if (!factor.ok()) {
    std::ostringstream context;
    context << "relative pose " << a << " -> " << b;
    return factor.status().WithContext(context.str());
  }
  return AddFactor(std::make_shared<RelativePoseFactor>(std::move(factor).value()), {a, b}, loss);
}

StatusOr<int> PoseGraph::AddPrior(NodeId id, const Pose3& pose, const Matrix6d& information) {
  auto factor = PosePriorFactor::Create(pose, information);
  if (!factor.ok()) {
    std::ostringstream context;
    context << "prior on node " << id;
    return factor.status().WithContext(context.str());
  }
  return AddFactor(std::make_shared<PosePriorFactor>(std::move(factor).value()), {id});
}

Status PoseGraph::SetFixed(NodeId id, bool fixed) {
  auto it = impl_->index_of.find(id);
  if (it == impl_->index_of.end()) return NotFoundError(NodeNotFound(id));
  Node& node = *impl_->nodes[it->second];
  if (node.fixed == fixed) return Status::Ok();
  node.fixed = fixed;
  impl_->num_fixed += fixed ? 1 : -1;
  if (fixed) {
    impl_->problem->SetParameterBlockConstant(node.parameters.data());
  } else {
    impl_->problem->SetParameterBlockVariable(node.parameters.data());
  }
  ++impl_->revision;
  return Status::Ok();
}

Status PoseGraph::SetEstimate(NodeId id, const Pose3& pose) {
  auto it = impl_->index_of.find(id);
  if (it == impl_->index_of.end()) return NotFoundError(NodeNotFound(id));
  OASIS_RETURN_IF_ERROR(ValidatePose(id, pose));
  Pose3(pose.translation, pose.rotation.normalized())
      .ToParameters(impl_->nodes[it->second]->parameters.data());
  ++impl_->revision;
  return Status::Ok();
}

Status PoseGraph::SetMetadata(NodeId id, const NodeMetadata& metadata) {
  auto it = impl_->index_of.find(id);
  if (it == impl_->index_of.end()) return NotFoundError(NodeNotFound(id));
  impl_->nodes[it->second]->metadata = metadata;
  ++impl_->revision;
  return Status::Ok();
}

bool PoseGraph::HasNode(NodeId id) const { return impl_->index_of.count(id) != 0; }

StatusOr<Pose3> PoseGraph::Estimate(NodeId id) const {
  auto it = impl_->index_of.find(id);
  if (it == impl_->index_of.end()) return NotFoundError(NodeNotFound(id));
  return Pose3::FromParameters(impl_->nodes[it->second]->parameters.data());
}

StatusOr<NodeMetadata> PoseGraph::Metadata(NodeId id) const {
  auto it = impl_->index_of.find(id);
  if (it == impl_->index_of.end()) return NotFoundError(NodeNotFound(id));
  return impl_->nodes[it->second]->metadata;
}

bool PoseGraph::IsFixed(NodeId id) const {
  auto it = impl_->index_of.find(id);
  return it != impl_->index_of.end() && impl_->nodes[it->second]->fixed;
}

const std::vector<NodeId>& PoseGraph::node_ids() const { return impl_->ids; }
const std::vector<PoseGraph::FactorRecord>& PoseGraph::factors() const { return impl_->factors; }
int PoseGraph::num_nodes() const { return static_cast<int>(impl_->nodes.size()); }
int PoseGraph::num_factors() const { return static_cast<int>(impl_->factors.size()); }
bool PoseGraph::has_gauge() const { return impl_->num_priors > 0 || impl_->num_fixed > 0; }
std::uint64_t PoseGraph::revision() const { return impl_->revision; }

StatusOr<double> PoseGraph::Cost() const {
  double cost = 0.0;
  std::array<double, PoseFactor::kMaxResidualDimension> residual;
  for (int f = 0; f < num_factors(); ++f) {
    const std::array<Pose3, 2> poses = impl_->FactorPoses(f);
    const std::array<const Pose3*, 2> pointers{&poses[0], &poses[1]};
    const FactorRecord& record = impl_->factors[f];
    if (!record.factor->Evaluate(pointers.data(), residual.data(), nullptr)) {
      return impl_->FactorError(f);
    }
    const double s = Eigen::Map<const Eigen::VectorXd>(residual.data(),
                                                       record.factor->residual_dimension())
                         .squaredNorm();
    cost += 0.5 * record.loss.Cost(s);
  }
  return cost;
}

StatusOr<SolveSummary> PoseGraph::Optimize(const SolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  OASIS_RETURN_IF_ERROR(options.Validate());
  if (num_nodes() == 0) return FailedPreconditionError("cannot optimize an empty graph");
  if (!has_gauge()) {
    return FailedPreconditionError(
        "no gauge: add a pose prior or fix a node (SetFixed) before optimizing");
  }

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  solver_options.trust_region_strategy_type =
      options.trust_region == SolveOptions::TrustRegion::kDogleg ? ceres::DOGLEG
                                                                 : ceres::LEVENBERG_MARQUARDT;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.initial_trust_region_radius = options.initial_trust_region_radius;
  solver_options.num_threads = options.num_threads;
  solver_options.logging_type =
      options.log_progress ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;

  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options, impl_->problem.get(), &ceres_summary);
  ++impl_->revision;

  SolveSummary summary;
  switch (ceres_summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS: summary.termination = "CONVERGENCE"; break;
    case ceres::NO_CONVERGENCE: summary.termination = "NO_CONVERGENCE"; break;
    default: summary.termination = "FAILURE"; break;
  }
  summary.usable = ceres_summary.IsSolutionUsable();
  summary.num_nodes = num_nodes();
  summary.num_factors = num_factors();
  summary.initial_cost = ceres_summary.initial_cost;
  summary.final_cost = ceres_summary.final_cost;
  summary.iterations = ceres_summary.num_successful_steps + ceres_summary.num_unsuccessful_steps;
  summary.solve_seconds = ceres_summary.total_time_in_seconds;
  summary.solver_report = ceres_summary.FullReport();
  summary.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

StatusOr<std::shared_ptr<const InformationSnapshot>> PoseGraph::TakeSnapshot() const {
  if (num_nodes() == 0) return FailedPreconditionError("cannot snapshot an empty graph");
  SnapshotBuilder builder;
  builder.Reserve(num_nodes(), 3 * num_factors());
  builder.set_revision(impl_->revision);
  for (int i = 0; i < num_nodes(); ++i) {
    const Node& node = *impl_->nodes[i];
    OASIS_RETURN_IF_ERROR(builder.AddNode(impl_->ids[i],
                                          Pose3::FromParameters(node.parameters.data()),
                                          node.metadata));
    if (node.fixed) OASIS_RETURN_IF_ERROR(builder.MarkFixed(impl_->ids[i]));
  }
  builder.set_has_gauge(has_gauge());

  FactorInformation information;
  for (int f = 0; f < num_factors(); ++f) {
    const FactorRecord& record = impl_->factors[f];
    const std::array<Pose3, 2> poses = impl_->FactorPoses(f);
    const std::array<const Pose3*, 2> pointers{&poses[0], &poses[1]};
    const RobustLoss& loss = record.loss;
    if (!ComputeFactorInformation(
            *record.factor, pointers.data(), [&loss](double s) { return loss.Weight(s); },
            &information)) {
      return impl_->FactorError(f);
    }
    for (int k = 0; k < information.num_poses; ++k) {
      for (int l = k; l < information.num_poses; ++l) {
        OASIS_RETURN_IF_ERROR(builder.AddInformationBlock(record.nodes[k], record.nodes[l],
                                                          information.blocks[k][l]));
      }
    }
  }
  return builder.Build();
}

}  // namespace oasis
