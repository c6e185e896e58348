#include "oasis/survey/slam_session.h"

#include <algorithm>
#include <cmath>

#include "oasis/factors/attitude_factor.h"
#include "oasis/factors/depth_factor.h"
#include "oasis/planning/path_evaluator.h"

namespace oasis::survey {
namespace {

// The prior anchoring the first keyframe: 1 mm and 1 mrad.
constexpr double kStartSigma = 1e-3;
// Screening registrations: the 99.9 % quantile of χ² with 5 degrees of freedom, and the Cauchy
// loss's scale (whitened units) for the registrations that pass.
constexpr double kChiSquare5Dof999 = 20.515;
constexpr double kRegistrationLossScale = 3.0;

}  // namespace

SlamSession::SlamSession(const World& world, const Pose3& start)
    : world_(world), scenario_(world.scenario()), T_v_c_(world.CameraExtrinsic()), start_(start) {
  odometry_information_ = scenario_.sensors.OdometryInformation();
  registration_information_ = scenario_.sensors.RegistrationInformation();
}

Status SlamSession::AddKeyframe(NodeId id, const KeyframeMeasurement& measurement) {
  if (id != latest_ + 1) {
    return InvalidArgumentError("keyframe ids must go 0, 1, 2, ...: expected " + std::to_string(latest_ + 1) +
                                ", got " + std::to_string(id));
  }
  NodeMetadata metadata;
  metadata.time = measurement.time;
  metadata.local_saliency = std::clamp(measurement.saliency, 0.0, 1.0);
  if (latest_ < 0) {
    OASIS_RETURN_IF_ERROR(graph_.AddNode(id, start_, metadata));
    OASIS_RETURN_IF_ERROR(
        graph_.AddPrior(id, start_, Matrix6d::Identity() / (kStartSigma * kStartSigma)).status());
  } else {
    OASIS_ASSIGN_OR_RETURN(const Pose3 previous, Estimate(latest_));
    const Pose3 guess = previous * measurement.odometry;
    OASIS_RETURN_IF_ERROR(graph_.AddNode(id, guess, metadata));
    // Variance grows with distance: a step of s metres has Δd/s times the per-step information.
    const double scale = scenario_.keyframe_spacing / std::max(measurement.step_length, 1e-3);
    OASIS_RETURN_IF_ERROR(
        graph_.AddRelativePose(latest_, id, measurement.odometry, scale * odometry_information_).status());
  }
  OASIS_ASSIGN_OR_RETURN(DepthFactor depth,
                         DepthFactor::Create(measurement.depth, scenario_.sensors.DepthInformation()));
  OASIS_RETURN_IF_ERROR(graph_.AddFactor(std::make_shared<DepthFactor>(depth), {id}).status());
  OASIS_ASSIGN_OR_RETURN(
      AttitudeFactor attitude,
      AttitudeFactor::Create(measurement.roll, measurement.pitch,
                             scenario_.sensors.AttitudeInformation()));
  OASIS_RETURN_IF_ERROR(graph_.AddFactor(std::make_shared<AttitudeFactor>(attitude), {id}).status());
  latest_ = id;
  return Status::Ok();
}

StatusOr<std::vector<NodeId>> SlamSession::ProposeLinks(NodeId current,
                                                        const std::vector<double>& path_lengths) const {
  if (current < 0 || current > latest_ || static_cast<NodeId>(path_lengths.size()) <= current) {
    return InvalidArgumentError("ProposeLinks: keyframe " + std::to_string(current) + " with " +
                                std::to_string(path_lengths.size()) + " path lengths and " +
                                std::to_string(latest_ + 1) + " keyframes");
  }
  OASIS_ASSIGN_OR_RETURN(const Pose3 T_current, Estimate(current));
  // Footprints overlap by distance in the survey plane (the picture plane: World::MapOf).
  const Eigen::Vector2d here = world_.MapOf(T_current.translation);
  std::vector<std::pair<double, NodeId>> overlapping;
  for (NodeId id = 0; id < current; ++id) {
    if (path_lengths[current] - path_lengths[id] < 2.0 * scenario_.footprint) continue;
    OASIS_ASSIGN_OR_RETURN(const Pose3 T_id, Estimate(id));
    const double distance = (world_.MapOf(T_id.translation) - here).norm();
    if (distance < scenario_.footprint && distance >= kMinimumRegistrationBaseline) {
      overlapping.emplace_back(distance, id);
    }
  }
  // The most textured overlapping images first (nearest first among equals): the ones worth the
  // effort of a registration, as the planner's link proposals assume.
  std::sort(overlapping.begin(), overlapping.end(), [&](const auto& a, const auto& b) {
    const double sa = graph_.Metadata(a.second)->local_saliency, sb = graph_.Metadata(b.second)->local_saliency;
    return sa != sb ? sa > sb : a.first < b.first;
  });
  std::vector<NodeId> links;
  for (const auto& [distance, id] : overlapping) {
    if (static_cast<int>(links.size()) >= scenario_.links_per_keyframe) break;
    links.push_back(id);
  }
  return links;
}

StatusOr<bool> SlamSession::AddRegistration(NodeId target, NodeId current,
                                            const CameraRegistrationMeasurement& measurement) {
  OASIS_ASSIGN_OR_RETURN(CameraRegistrationFactor factor,
                         CameraRegistrationFactor::Create(measurement, registration_information_, T_v_c_));
  const bool screen = scenario_.screen_registrations != 0;
  if (screen) {
    OASIS_ASSIGN_OR_RETURN(const bool consistent, Consistent(factor, target, current));
    if (!consistent) return false;
  }
  const RobustLoss loss = screen ? RobustLoss::Cauchy(kRegistrationLossScale) : RobustLoss::None();
  OASIS_RETURN_IF_ERROR(
      graph_.AddFactor(std::make_shared<CameraRegistrationFactor>(factor), {target, current}, loss)
          .status());
  return true;
}

StatusOr<bool> SlamSession::Consistent(const CameraRegistrationFactor& factor, NodeId target,
                                       NodeId current) {
  OASIS_ASSIGN_OR_RETURN(const Pose3 a, Estimate(target));
  OASIS_ASSIGN_OR_RETURN(const Pose3 b, Estimate(current));
  const Pose3* poses[2] = {&a, &b};
  constexpr int kRows = 5;  // CameraRegistrationFactor::residual_dimension()
  Eigen::Matrix<double, kRows, 1> residual;
  Eigen::Matrix<double, kRows, kPoseTangentSize, Eigen::RowMajor> J_a, J_b;
  double* jacobians[2] = {J_a.data(), J_b.data()};
  if (!factor.Evaluate(poses, residual.data(), jacobians)) {
    return NumericalFailureError("registration of keyframes " + std::to_string(target) + " and " +
                                 std::to_string(current) + " cannot be evaluated at the estimate");
  }
  OASIS_ASSIGN_OR_RETURN(const CovarianceRecovery* covariance, Covariance());
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd joint, covariance->JointMarginal({target, current}));
  Eigen::Matrix<double, kRows, 2 * kPoseTangentSize> J;
  J << J_a, J_b;
  const Eigen::Matrix<double, kRows, kRows> innovation =
      Eigen::Matrix<double, kRows, kRows>::Identity() + J * joint * J.transpose();
  const double squared_distance = residual.dot(innovation.ldlt().solve(residual));
  return squared_distance <= kChiSquare5Dof999;
}

Status SlamSession::Optimize() {
  SolveOptions options;
  options.max_iterations = 20;
  OASIS_ASSIGN_OR_RETURN(const SolveSummary summary, graph_.Optimize(options));
  if (!summary.usable) return InternalError("SLAM optimization failed: " + summary.termination);
  return Status::Ok();
}

StatusOr<std::shared_ptr<const InformationSnapshot>> SlamSession::Snapshot() {
  if (snapshot_ == nullptr || snapshot_revision_ != graph_.revision()) {
    OASIS_ASSIGN_OR_RETURN(snapshot_, graph_.TakeSnapshot());
    snapshot_revision_ = graph_.revision();
    covariance_.reset();
  }
  return snapshot_;
}

StatusOr<const CovarianceRecovery*> SlamSession::Covariance() {
  OASIS_ASSIGN_OR_RETURN(std::shared_ptr<const InformationSnapshot> snapshot, Snapshot());
  if (covariance_ == nullptr) {
    OASIS_ASSIGN_OR_RETURN(CovarianceRecovery covariance, CovarianceRecovery::Create(snapshot));
    covariance_ = std::make_unique<CovarianceRecovery>(std::move(covariance));
  }
  return covariance_.get();
}

StatusOr<double> SlamSession::Uncertainty(NodeId id) {
  OASIS_ASSIGN_OR_RETURN(const CovarianceRecovery* covariance, Covariance());
  OASIS_ASSIGN_OR_RETURN(const Matrix6d marginal, covariance->Marginal(id));
  return Utility(marginal, UtilityCriterion::kDeterminant);
}

StatusOr<Pose3> SlamSession::Estimate(NodeId id) const { return graph_.Estimate(id); }

}  // namespace oasis::survey
