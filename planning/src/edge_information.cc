#include "oasis/planning/edge_information.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <map>
#include <sstream>

#include "oasis/base/so3.h"
#include "oasis/factors/attitude_factor.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/factors/depth_factor.h"
#include "oasis/factors/factor_information.h"
#include "oasis/factors/relative_pose_factor.h"

namespace oasis {
namespace {

// A factor's w·JᵀJ at `poses`.
StatusOr<FactorInformation> InformationOf(const PoseFactor& factor,
                                          const std::vector<const Pose3*>& poses, double weight) {
  FactorInformation information;
  if (!ComputeFactorInformation(factor, poses.data(), weight, &information)) {
    return NumericalFailureError(std::string(factor.type_name()) +
                                 " factor cannot be evaluated on a planned edge");
  }
  return information;
}

// Sums information blocks by pose pair, (a, b) with a ≤ b.
class BlockAccumulator {
 public:
  // Adds a factor's information on `references` (one per factor pose).
  void Add(const FactorInformation& information, const std::vector<PoseReference>& references) {
    for (int k = 0; k < information.num_poses; ++k) {
      for (int l = 0; l < information.num_poses; ++l) {
        if (references[l] < references[k]) continue;
        if (k != l && references[k] == references[l]) continue;  // not on one pose twice
        Matrix6d& sum = Block(references[k], references[l]);
        sum += information.blocks[k][l];
      }
    }
  }

  std::vector<InformationBlock> Blocks() const {
    std::vector<InformationBlock> blocks;
    for (const auto& [key, block] : blocks_) blocks.push_back({key.first, key.second, block});
    return blocks;
  }

 private:
  Matrix6d& Block(const PoseReference& a, const PoseReference& b) {
    auto [it, inserted] = blocks_.try_emplace({a, b}, Matrix6d::Zero());
    return it->second;
  }

  std::map<std::pair<PoseReference, PoseReference>, Matrix6d> blocks_;
};

// The odometry factor's information on (x_{k−1}, x_k) as a prediction (EdgeStep).
Status SetPrediction(const FactorInformation& odometry, EdgeStep* step) {
  const Eigen::LLT<Matrix6d> head(odometry.blocks[1][1]);
  if (head.info() != Eigen::Success) {
    return NumericalFailureError("an odometry step's information is not positive definite");
  }
  step->process_covariance = head.solve(Matrix6d::Identity());
  step->transition = -head.solve(odometry.blocks[0][1].transpose());
  return Status::Ok();
}

// V of Ω on [x_k, targets…] (EdgeStep) from the measurements on x_k alone and the
// registrations, each on (target, x_k): the factors' own roots √w J side by side, so V Vᵀ =
// Σ w JᵀJ = Ω with one column per residual row and no decomposition.
Eigen::MatrixXd MeasurementRoot(const std::vector<FactorInformation>& on_pose,
                                const std::vector<FactorInformation>& registrations) {
  const int size = kPoseTangentSize * (1 + static_cast<int>(registrations.size()));
  int columns = 0;
  for (const FactorInformation& information : on_pose) columns += information.rows;
  for (const FactorInformation& information : registrations) columns += information.rows;
  Eigen::MatrixXd root = Eigen::MatrixXd::Zero(size, columns);
  int column = 0;
  for (const FactorInformation& information : on_pose) {
    root.block(0, column, 6, information.rows) =
        information.root.topLeftCorner(information.rows, 6).transpose();
    column += information.rows;
  }
  for (size_t j = 0; j < registrations.size(); ++j) {  // poses (target, x_k)
    const FactorInformation& information = registrations[j];
    const int at = kPoseTangentSize * (1 + static_cast<int>(j));
    root.block(at, column, 6, information.rows) =
        information.root.block(0, 0, information.rows, 6).transpose();
    root.block(0, column, 6, information.rows) =
        information.root.block(0, 6, information.rows, 6).transpose();
    column += information.rows;
  }
  return root;
}

}  // namespace

double EdgeInformation::expected_registrations() const {
  double sum = faint_registrations;
  for (const ExpectedLink& link : links) sum += link.link.probability;
  return sum;
}

std::vector<Pose3> InterpolatePoses(const Pose3& tail, const Pose3& head, double spacing) {
  const double length = (head.translation - tail.translation).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
  std::vector<Pose3> poses;
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    poses.emplace_back(tail.translation + s * (head.translation - tail.translation),
                       tail.rotation.slerp(s, head.rotation).normalized());
  }
  poses.back() = head;
  return poses;
}

namespace {

// The edge from `tail` through `poses` (x_1 … x_m) with the registrations links[k − 1] at x_k,
// each weighted by its probability.
StatusOr<EdgeInformation> AssembleEdge(const Pose3& tail, std::vector<Pose3> poses, double length,
                                       const std::vector<std::vector<ProposedLink>>& links,
                                       const PlanningProblem& problem) {
  EdgeInformation edge;
  edge.tail = tail;
  edge.poses = std::move(poses);
  edge.length = length;
  BlockAccumulator blocks;
  for (int k = 1; k <= edge.num_poses(); ++k) {
    const Pose3& previous = k == 1 ? tail : edge.poses[k - 2];
    const Pose3& pose = edge.poses[k - 1];
    const PoseReference here = PoseReference::EdgePose(k);
    EdgeStep step;

    const double step_length = (pose.translation - previous.translation).norm();
    OASIS_ASSIGN_OR_RETURN(
        const RelativePoseFactor odometry,
        RelativePoseFactor::Create(previous.Inverse() * pose,
                                   problem.odometry_information *
                                       (problem.odometry_step_length / std::max(step_length, 1e-9))));
    OASIS_ASSIGN_OR_RETURN(const FactorInformation odometry_information,
                           InformationOf(odometry, {&previous, &pose}, 1.0));
    blocks.Add(odometry_information, {PoseReference::EdgePose(k - 1), here});
    OASIS_RETURN_IF_ERROR(SetPrediction(odometry_information, &step));

    // The measurements at x_k, on [x_k, targets…] (Ω of EdgeStep).
    std::vector<FactorInformation> measurements;  // on x_k
    std::vector<FactorInformation> registrations;  // on (target, x_k)
    if (problem.depth_information > 0.0) {
      OASIS_ASSIGN_OR_RETURN(const DepthFactor depth,
                             DepthFactor::Create(pose.translation.z(), problem.depth_information));
      OASIS_ASSIGN_OR_RETURN(FactorInformation information, InformationOf(depth, {&pose}, 1.0));
      measurements.push_back(std::move(information));
    }
    if (!problem.attitude_information.isZero(0.0)) {
      const Eigen::Vector2d roll_pitch = RollPitchYaw(pose.rotation.toRotationMatrix()).head<2>();
      OASIS_ASSIGN_OR_RETURN(
          const AttitudeFactor attitude,
          AttitudeFactor::Create(roll_pitch.x(), roll_pitch.y(), problem.attitude_information));
      OASIS_ASSIGN_OR_RETURN(FactorInformation information, InformationOf(attitude, {&pose}, 1.0));
      measurements.push_back(std::move(information));
    }
    for (const ProposedLink& link : links[k - 1]) {
      const Pose3& target = problem.snapshot->mean(link.target_index);
      OASIS_ASSIGN_OR_RETURN(const CameraRegistrationMeasurement measurement,
                             CameraRegistrationFactor::Predict(target, pose, problem.T_v_c));
      OASIS_ASSIGN_OR_RETURN(
          const CameraRegistrationFactor registration,
          CameraRegistrationFactor::Create(measurement, problem.registration_information,
                                           problem.T_v_c));
      OASIS_ASSIGN_OR_RETURN(FactorInformation information,
                             InformationOf(registration, {&target, &pose}, link.probability));
      blocks.Add(information, {PoseReference::Keyframe(link.target_index), here});
      registrations.push_back(std::move(information));
      step.registration_targets.push_back(link.target_index);
      edge.links.push_back({k, link});
    }
    for (const FactorInformation& information : measurements) blocks.Add(information, {here});

    step.measurement_root = MeasurementRoot(measurements, registrations);
    edge.steps.push_back(std::move(step));
  }
  edge.blocks = blocks.Blocks();
  return edge;
}

Status CheckEdgeEnds(double length, double spacing) {
  if (spacing > 0.0 && length > 1e-9) return Status::Ok();
  std::ostringstream message;
  message << "edge needs distinct end poses and a positive spacing (length " << length
          << ", spacing " << spacing << ")";
  return InvalidArgumentError(message.str());
}

}  // namespace

StatusOr<EdgeInformation> ComputeEdgeInformation(const Pose3& tail, const Pose3& head,
                                                 double spacing, const PlanningProblem& problem,
                                                 const LinkProposer& proposer,
                                                 double tail_path_distance) {
  const double length = (head.translation - tail.translation).norm();
  OASIS_RETURN_IF_ERROR(CheckEdgeEnds(length, spacing));
  std::vector<Pose3> poses = InterpolatePoses(tail, head, spacing);
  // The poses are evenly spaced; each stands for this share of a keyframe (the header).
  const double keyframe_share =
      std::min(1.0, length / static_cast<double>(poses.size()) / problem.odometry_step_length);
  std::vector<std::vector<ProposedLink>> links(poses.size());
  double faint_registrations = 0.0;
  for (size_t k = 0; k < poses.size(); ++k) {
    double faint = 0.0;
    const double path_distance =
        tail_path_distance + (poses[k].translation - tail.translation).norm();
    OASIS_ASSIGN_OR_RETURN(links[k], proposer.Propose(poses[k], &faint, path_distance));
    for (ProposedLink& link : links[k]) link.probability *= keyframe_share;
    faint_registrations += keyframe_share * faint;
  }
  OASIS_ASSIGN_OR_RETURN(EdgeInformation edge,
                         AssembleEdge(tail, std::move(poses), length, links, problem));
  edge.faint_registrations = faint_registrations;
  return edge;
}

StatusOr<EdgeInformation> ComputeEdgeWithoutRegistrations(const Pose3& tail, const Pose3& head,
                                                          double spacing,
                                                          const PlanningProblem& problem) {
  const double length = (head.translation - tail.translation).norm();
  OASIS_RETURN_IF_ERROR(CheckEdgeEnds(length, spacing));
  std::vector<Pose3> poses = InterpolatePoses(tail, head, spacing);
  const std::vector<std::vector<ProposedLink>> no_links(poses.size());
  return AssembleEdge(tail, std::move(poses), length, no_links, problem);
}

StatusOr<EdgeInformation> EdgeWithOutcomes(const EdgeInformation& edge,
                                           const std::vector<bool>& succeeded,
                                           const PlanningProblem& problem) {
  if (succeeded.size() != edge.links.size()) {
    return InvalidArgumentError("EdgeWithOutcomes: " + std::to_string(succeeded.size()) +
                                " outcomes for an edge with " + std::to_string(edge.links.size()) +
                                " links");
  }
  std::vector<std::vector<ProposedLink>> links(edge.poses.size());
  for (size_t j = 0; j < edge.links.size(); ++j) {
    if (!succeeded[j]) continue;
    ProposedLink link = edge.links[j].link;
    link.probability = 1.0;
    links[edge.links[j].edge_pose - 1].push_back(link);
  }
  OASIS_ASSIGN_OR_RETURN(EdgeInformation decided,
                         AssembleEdge(edge.tail, edge.poses, edge.length, links, problem));
  decided.faint_registrations = edge.faint_registrations;  // not modelled, so not decided
  return decided;
}

}  // namespace oasis
