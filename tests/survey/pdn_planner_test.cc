// The PDN baseline's propagation (ChoosePdnTarget's E[U_back]) against a batch reference: the
// dense inverse of the information of the map and of the vehicle's chain of steps to the target
// and back, with the registration there or without it.
#include "oasis/survey/pdn_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "oasis/base/so3.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/planning/path_evaluator.h"
#include "testing/survey_fixture.h"

namespace oasis::survey {
namespace {

// The batch information: the map's Λ, then one 6-block per step of the vehicle.
class ChainInformation {
 public:
  explicit ChainInformation(Eigen::MatrixXd map) : information_(std::move(map)) {}

  // x_next = A x_from + w, w ~ N(0, W) (the tangent's odometry prediction, A = [I −[Δp]×; 0 I]),
  // then the whitened absolute measurements H of the new pose.
  int Step(int from, const Eigen::Vector3d& step, const Matrix6d& W,
           const Eigen::Matrix<double, 3, 6>& H) {
    const int next = static_cast<int>(information_.rows());
    information_.conservativeResize(next + 6, next + 6);
    information_.rightCols(6).setZero();
    information_.bottomRows(6).setZero();
    Matrix6d A = Matrix6d::Identity();
    A.block<3, 3>(0, 3) = -Hat(step);
    const Matrix6d W_inverse = W.inverse();
    information_.block<6, 6>(from, from) += A.transpose() * W_inverse * A;
    information_.block<6, 6>(from, next) -= A.transpose() * W_inverse;
    information_.block<6, 6>(next, from) -= W_inverse * A;
    information_.block<6, 6>(next, next) += W_inverse + H.transpose() * H;
    return next;
  }

  // A whitened measurement H of the poses at a and b.
  void AddPair(int a, int b, const Eigen::Matrix<double, 5, 12>& H) {
    const Eigen::Matrix<double, 12, 12> block = H.transpose() * H;
    information_.block<6, 6>(a, a) += block.topLeftCorner<6, 6>();
    information_.block<6, 6>(a, b) += block.topRightCorner<6, 6>();
    information_.block<6, 6>(b, a) += block.bottomLeftCorner<6, 6>();
    information_.block<6, 6>(b, b) += block.bottomRightCorner<6, 6>();
  }

  Matrix6d Marginal(int at) const { return information_.inverse().block<6, 6>(at, at); }

 private:
  Eigen::MatrixXd information_;
};

// E[U_back] for `target`, as pdn_planner.h defines it, from batch information; NaN when the
// registration cannot be predicted.
double ReferenceExpectedUncertainty(const InformationSnapshot& snapshot, NodeId current,
                                    NodeId target, const PdnInputs& inputs,
                                    const LinkModel& link_model) {
  const int current_index = *snapshot.IndexOf(current), target_index = *snapshot.IndexOf(target);
  const Pose3 T_current = snapshot.mean(current_index);
  const Pose3 T_target = snapshot.mean(target_index);
  const Eigen::Vector3d direction = T_target.translation - T_current.translation;
  const double baseline = std::max(0.5 * inputs.odometry_step_length, inputs.min_baseline);
  const Eigen::Vector3d register_at = T_target.translation + direction.normalized() * baseline;

  Matrix6d B = Matrix6d::Zero();
  B.block<3, 3>(0, 0) = B.block<3, 3>(3, 3) = T_current.rotation.toRotationMatrix();
  Matrix6d Q = Matrix6d::Zero();  // the odometry covariance per step, diag(σ²)
  for (int k = 0; k < 6; ++k) Q(k, k) = std::pow(inputs.sensors.odometry_sigma[k], 2);
  // Depth and tilt rows, whitened; a sensor of σ 0 is absent and its row stays zero.
  Eigen::Matrix<double, 3, 6> H_absolute = Eigen::Matrix<double, 3, 6>::Zero();
  if (inputs.sensors.depth_sigma > 0.0) H_absolute(0, 2) = 1.0 / inputs.sensors.depth_sigma;
  if (inputs.sensors.attitude_sigma > 0.0) {
    H_absolute(1, 3) = H_absolute(2, 4) = 1.0 / inputs.sensors.attitude_sigma;
  }
  const auto travel = [&](ChainInformation* chain, int from, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b) {
    const int steps =
        std::max(1, static_cast<int>(std::ceil((b - a).norm() / inputs.odometry_step_length)));
    const Eigen::Vector3d step = (b - a) / steps;
    const Matrix6d W = B * Q * B.transpose() * (step.norm() / inputs.odometry_step_length);
    for (int k = 0; k < steps; ++k) from = chain->Step(from, step, W, H_absolute);
    return from;
  };

  const Pose3 T_virtual(register_at, T_current.rotation);
  const auto predicted = CameraRegistrationFactor::Predict(T_target, T_virtual, inputs.T_v_c);
  if (!predicted.ok()) return std::nan("");
  const auto factor =
      CameraRegistrationFactor::Create(*predicted, inputs.sensors.RegistrationInformation(), inputs.T_v_c);
  if (!factor.ok()) return std::nan("");
  Eigen::Matrix<double, 5, 6, Eigen::RowMajor> J_target, J_virtual;
  double residual[5];
  double* jacobians[2] = {J_target.data(), J_virtual.data()};
  const Pose3* poses[2] = {&T_target, &T_virtual};
  if (!factor->Evaluate(poses, residual, jacobians)) return std::nan("");
  Eigen::Matrix<double, 5, 12> H_registration;
  H_registration << J_target, J_virtual;

  double u[2];
  for (const bool closed : {false, true}) {
    ChainInformation chain{Eigen::MatrixXd(snapshot.information())};
    const int there =
        travel(&chain, snapshot.tangent_offset(current_index), T_current.translation, register_at);
    if (closed) chain.AddPair(snapshot.tangent_offset(target_index), there, H_registration);
    const int back = travel(&chain, there, register_at, T_current.translation);
    u[closed ? 1 : 0] = Utility(chain.Marginal(back), UtilityCriterion::kDeterminant);
  }
  const double saliency = snapshot.metadata(target_index).local_saliency;
  const double p = *link_model.LinkProbabilityFromMean(saliency, saliency);
  return p * u[1] + (1.0 - p) * u[0];
}

// ChoosePdnTarget's E[U_back] for every target it can choose against the batch reference, with
// the given depth and attitude sensors (σ 0: the vehicle has none).
void ExpectTheBatchReference(double depth_sigma, double attitude_sigma) {
  auto fixture = testing::MakeSurveyFixture();
  const auto& snapshot = fixture->problem.snapshot;
  auto covariance = CovarianceRecovery::Create(snapshot);
  ASSERT_TRUE(covariance.ok()) << covariance.status().ToString();
  const int n = snapshot->num_nodes();
  const NodeId current = n - 1;
  PdnInputs inputs;
  inputs.T_v_c = testing::DownLookingCamera();
  // Odometry far better than the map's (σ / 100), so that the way there and back costs less than
  // the closure gains and PDN chooses the target.
  inputs.sensors = testing::FixtureSensors();
  for (double& sigma : inputs.sensors.odometry_sigma) sigma /= 100.0;
  inputs.sensors.depth_sigma = depth_sigma;
  inputs.sensors.attitude_sigma = attitude_sigma;
  inputs.odometry_step_length = 0.5;
  inputs.min_path_gap = 1.0;
  const LinkModel link_model;
  int compared = 0;
  for (NodeId target = 0; target < current; ++target) {
    // Only this target is far enough back along the path.
    std::vector<double> path_lengths(n, 100.0);
    path_lengths[target] = 0.0;
    const auto choice = ChoosePdnTarget(*covariance, current, path_lengths, link_model, inputs);
    ASSERT_TRUE(choice.ok()) << choice.status().ToString();
    if (!choice->has_value()) continue;  // not salient, or no gain
    SCOPED_TRACE("target " + std::to_string(target));
    EXPECT_EQ((*choice)->target, target);
    const double reference =
        ReferenceExpectedUncertainty(*snapshot, current, target, inputs, link_model);
    EXPECT_NEAR((*choice)->expected_uncertainty, reference, 1e-9 * reference);
    ++compared;
  }
  EXPECT_GE(compared, 3);
}

TEST(PdnPlannerTest, ExpectedUncertaintyEqualsTheBatchReference) { ExpectTheBatchReference(0.01, 0.002); }

TEST(PdnPlannerTest, ExpectedUncertaintyEqualsTheBatchReferenceWithoutDepthOrAttitude) {
  ExpectTheBatchReference(0.0, 0.0);
  ExpectTheBatchReference(0.01, 0.0);
}

TEST(PdnPlannerTest, RefusesInvalidSensorsNamingTheField) {
  auto fixture = testing::MakeSurveyFixture();
  auto covariance = CovarianceRecovery::Create(fixture->problem.snapshot);
  ASSERT_TRUE(covariance.ok()) << covariance.status().ToString();
  const int n = fixture->problem.snapshot->num_nodes();
  PdnInputs inputs;
  inputs.sensors.depth_sigma = -1.0;
  const auto choice = ChoosePdnTarget(*covariance, n - 1, std::vector<double>(n, 0.0), LinkModel(), inputs);
  EXPECT_EQ(choice.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(choice.status().message().find("depth_sigma"), std::string::npos) << choice.status().message();
}

}  // namespace
}  // namespace oasis::survey
