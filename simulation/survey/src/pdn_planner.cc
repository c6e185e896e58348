#include "oasis/survey/pdn_planner.h"

#include <algorithm>
#include <cmath>

#include "oasis/core/covariance_recovery.h"
#include "oasis/base/so3.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/planning/path_evaluator.h"

namespace oasis::survey {
namespace {


// Straight travel of the vehicle (tangent block at `offset` of the joint covariance) from its
// position to `to`, attitude kept, in keyframe steps of at most odometry_step_length. Per step:
// the odometry prediction δ' = A δ + B ε (left-perturbation tangent, docs/conventions.md;
// A = [I −[Δp]×; 0 I] for the step Δp, B = diag(R, R), ε ~ N(0, Q·s/Δd) in the vehicle frame),
// then the keyframe's depth and roll/pitch measurements (absolute: world z and the tilt). Returns
// the destination pose.
Pose3 TravelStraight(const Pose3& T_from, const Eigen::Vector3d& to, const PdnInputs& inputs,
                     int offset, Eigen::MatrixXd* joint) {
  const int n = static_cast<int>(joint->rows());
  const Eigen::Vector3d total = to - T_from.translation;
  const int steps = std::max(1, static_cast<int>(std::ceil(total.norm() / inputs.odometry_step_length)));
  const Eigen::Matrix3d R = T_from.rotation.toRotationMatrix();
  const Matrix6d Q = inputs.sensors.OdometryInformation().inverse();
  Matrix6d B = Matrix6d::Zero();
  B.block<3, 3>(0, 0) = R;
  B.block<3, 3>(3, 3) = R;
  // Depth (δp_z) and tilt (δθ_x, δθ_y) rows, whitened (rows of zeros for a sensor the vehicle
  // does not have: they inform nothing).
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, n);
  H(0, offset + 2) = std::sqrt(inputs.sensors.DepthInformation());
  H(1, offset + 3) = H(2, offset + 4) = std::sqrt(inputs.sensors.AttitudeInformation()(0, 0));
  const Eigen::Vector3d step = total / steps;
  for (int k = 0; k < steps; ++k) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
    A.block<3, 3>(offset, offset + 3) = -Hat(step);
    *joint = A * *joint * A.transpose();
    joint->block<6, 6>(offset, offset) += B * Q * B.transpose() * (step.norm() / inputs.odometry_step_length);
    const Eigen::MatrixXd S = H * *joint * H.transpose() + Eigen::Matrix3d::Identity();
    *joint -= *joint * H.transpose() * S.ldlt().solve(H * *joint);
  }
  return Pose3(to, T_from.rotation);
}

}  // namespace

StatusOr<std::optional<PdnChoice>> ChoosePdnTarget(const CovarianceRecovery& covariance,
                                                   NodeId current, const std::vector<double>& path_lengths,
                                                   const LinkModel& link_model, const PdnInputs& inputs) {
  OASIS_RETURN_IF_ERROR(inputs.sensors.Validate());
  const std::shared_ptr<const InformationSnapshot>& snapshot = covariance.snapshot();
  OASIS_ASSIGN_OR_RETURN(const int current_index, snapshot->IndexOf(current));
  for (const NodeId id : snapshot->node_ids()) {
    if (id < 0 || id >= static_cast<NodeId>(path_lengths.size())) {
      return InvalidArgumentError("ChoosePdnTarget: node " + std::to_string(id) + " has no path length (" +
                                  std::to_string(path_lengths.size()) + " given)");
    }
  }
  const Pose3 T_current = snapshot->mean(current_index);
  OASIS_ASSIGN_OR_RETURN(const Eigen::MatrixXd column, covariance.BlockColumn(current));  // Σ_{*,c}
  const int c = snapshot->tangent_offset(current_index);
  const Matrix6d sigma_cc = column.block<6, 6>(c, 0);
  const double u_now = Utility(sigma_cc, UtilityCriterion::kDeterminant);

  std::optional<PdnChoice> best;
  for (int i = 0; i < snapshot->num_nodes(); ++i) {
    const NodeId target = snapshot->node_id(i);
    if (target == current || snapshot->is_fixed(i)) continue;
    const double saliency = snapshot->metadata(i).local_saliency;
    if (!(saliency >= inputs.min_target_saliency)) continue;
    if (path_lengths[current] - path_lengths[target] < inputs.min_path_gap) continue;
    const Pose3 T_target = snapshot->mean(i);

    // The vehicle goes to the target's place. The registration is modelled from a pose the
    // baseline a registration needs (half a keyframe spacing, at least min_baseline) beyond it,
    // along the way: the images it takes over the target's place register with the target's
    // neighbourhood, never with a coincident pose.
    const Eigen::Vector3d direction = T_target.translation - T_current.translation;
    const double distance = direction.norm();
    const double baseline = std::max(0.5 * inputs.odometry_step_length, inputs.min_baseline);
    if (distance <= baseline) continue;  // already there: nothing to revisit
    const Eigen::Vector3d register_at = T_target.translation + direction / distance * baseline;

    // Joint covariance of (target, vehicle), then the vehicle travels there.
    OASIS_ASSIGN_OR_RETURN(const Matrix6d sigma_tt, covariance.Marginal(target));
    const int t = snapshot->tangent_offset(i);
    Eigen::MatrixXd joint(12, 12);
    joint.topLeftCorner<6, 6>() = sigma_tt;
    joint.topRightCorner<6, 6>() = column.block<6, 6>(t, 0);
    joint.bottomLeftCorner<6, 6>() = column.block<6, 6>(t, 0).transpose();
    joint.bottomRightCorner<6, 6>() = sigma_cc;
    const Pose3 T_virtual = TravelStraight(T_current, register_at, inputs, 6, &joint);

    // One registration there with the target, at the predicted measurement.
    const StatusOr<CameraRegistrationMeasurement> predicted =
        CameraRegistrationFactor::Predict(T_target, T_virtual, inputs.T_v_c);
    if (!predicted.ok()) continue;
    OASIS_ASSIGN_OR_RETURN(const CameraRegistrationFactor factor,
                           CameraRegistrationFactor::Create(*predicted, inputs.sensors.RegistrationInformation(),
                                                            inputs.T_v_c));
    Eigen::Matrix<double, 5, 6, Eigen::RowMajor> J_target, J_virtual;
    double residual[5];
    double* jacobians[2] = {J_target.data(), J_virtual.data()};
    const Pose3* poses[2] = {&T_target, &T_virtual};
    if (!factor.Evaluate(poses, residual, jacobians)) continue;
    Eigen::Matrix<double, 5, 12> H;
    H << J_target, J_virtual;  // whitened: the measurement noise is the identity
    const Eigen::Matrix<double, 5, 5> S = H * joint * H.transpose() + Eigen::Matrix<double, 5, 5>::Identity();
    const Eigen::MatrixXd posterior = joint - joint * H.transpose() * S.ldlt().solve(H * joint);

    // Back to where exploration stopped, with and without the closure.
    Eigen::MatrixXd closed = posterior.bottomRightCorner<6, 6>();
    Eigen::MatrixXd open = joint.bottomRightCorner<6, 6>();
    TravelStraight(T_virtual, T_current.translation, inputs, 0, &closed);
    TravelStraight(T_virtual, T_current.translation, inputs, 0, &open);
    const double u_closure = Utility(Matrix6d(closed), UtilityCriterion::kDeterminant);
    const double u_open = Utility(Matrix6d(open), UtilityCriterion::kDeterminant);
    const StatusOr<double> p_link = link_model.LinkProbabilityFromMean(saliency, saliency);
    if (!p_link.ok() || !std::isfinite(u_closure) || !std::isfinite(u_open)) continue;
    const double expected = *p_link * u_closure + (1.0 - *p_link) * u_open;
    const double ratio = (u_now - expected) / (2.0 * distance);
    if (ratio > 0.0 && (!best || ratio > best->ratio)) {
      best = PdnChoice{target, T_target.translation, ratio, expected};
    }
  }
  return best;
}

}  // namespace oasis::survey
