#include "oasis/core/pose_factor_cost_function.h"

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "oasis/base/so3.h"
#include "oasis/factors/attitude_factor.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/factors/depth_factor.h"
#include "oasis/core/pose3_manifold.h"
#include "oasis/factors/pose_prior_factor.h"
#include "oasis/factors/relative_pose_factor.h"
#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::RandomInformation;
using testing::RandomPose;
using testing::ValueOrDie;
constexpr double kPi = 3.14159265358979323846;
using Block = std::array<double, kPoseAmbientSize>;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Block ToBlock(const Pose3& pose) {
  Block block;
  pose.ToParameters(block.data());
  return block;
}

// One factor of each type, with the poses it is evaluated at.
struct Case {
  std::shared_ptr<const PoseFactor> factor;
  std::vector<Pose3> poses;
};

std::vector<Case> Cases(unsigned seed) {
  const Pose3 a = RandomPose(seed), b = RandomPose(seed + 100);
  const Pose3 T_v_c = RandomPose(seed + 300, 0.3);
  const CameraRegistrationMeasurement registration =
      ValueOrDie(CameraRegistrationFactor::Predict(a, RandomPose(seed + 400), T_v_c));
  std::vector<Case> cases;
  cases.push_back({std::make_shared<RelativePoseFactor>(ValueOrDie(RelativePoseFactor::Create(
                       RandomPose(seed + 200, 0.5), RandomInformation(seed, 6)))),
                   {a, b}});
  cases.push_back(
      {std::make_shared<CameraRegistrationFactor>(ValueOrDie(
           CameraRegistrationFactor::Create(registration, RandomInformation(seed, 5), T_v_c))),
       {a, b}});
  cases.push_back(
      {std::make_shared<DepthFactor>(ValueOrDie(DepthFactor::Create(-3.0, 25.0))), {a}});
  cases.push_back({std::make_shared<AttitudeFactor>(
                       ValueOrDie(AttitudeFactor::Create(0.1, -0.2, RandomInformation(seed, 2)))),
                   {a}});
  cases.push_back({std::make_shared<PosePriorFactor>(ValueOrDie(PosePriorFactor::Create(
                       RandomPose(seed + 500), RandomInformation(seed, 6)))),
                   {a}});
  return cases;
}

TEST(PoseFactorCostFunctionTest, SizesFollowTheFactor) {
  for (const Case& c : Cases(0)) {
    const PoseFactorCostFunction cost(c.factor);
    EXPECT_EQ(cost.num_residuals(), c.factor->residual_dimension()) << c.factor->type_name();
    ASSERT_EQ(cost.parameter_block_sizes().size(), static_cast<size_t>(c.factor->num_poses()));
    for (int size : cost.parameter_block_sizes()) EXPECT_EQ(size, kPoseAmbientSize);
    EXPECT_EQ(&cost.factor(), c.factor.get());
  }
}

TEST(PoseFactorCostFunctionTest, AmbientJacobianTimesPlusJacobianIsTheTangentJacobian) {
  const Pose3Manifold manifold;
  for (unsigned seed = 0; seed < 10; ++seed) {
    for (const Case& c : Cases(seed)) {
      SCOPED_TRACE(::testing::Message() << c.factor->type_name() << " seed " << seed);
      const PoseFactorCostFunction cost(c.factor);
      const int rows = c.factor->residual_dimension();
      std::vector<Block> blocks;
      for (const Pose3& pose : c.poses) blocks.push_back(ToBlock(pose));
      std::vector<const double*> parameters;
      for (const Block& block : blocks) parameters.push_back(block.data());
      std::vector<RowMajor> ambient(c.poses.size(), RowMajor(rows, kPoseAmbientSize));
      std::vector<double*> jacobians;
      for (RowMajor& J : ambient) jacobians.push_back(J.data());
      Eigen::VectorXd residual(rows);
      ASSERT_TRUE(cost.Evaluate(parameters.data(), residual.data(), jacobians.data()));

      EXPECT_LT((residual - testing::Residual(*c.factor, c.poses)).norm(), 1e-15);
      const auto tangent = testing::AnalyticJacobians(*c.factor, c.poses);
      for (size_t k = 0; k < c.poses.size(); ++k) {
        RowMajor plus(kPoseAmbientSize, kPoseTangentSize);
        ASSERT_TRUE(manifold.PlusJacobian(blocks[k].data(), plus.data()));
        EXPECT_LT((ambient[k] * plus - tangent[k]).norm(), 1e-12 * (1.0 + tangent[k].norm()));
      }
    }
  }
}

TEST(PoseFactorCostFunctionTest, SkipsNullJacobianBlocks) {
  for (const Case& c : Cases(3)) {
    if (c.factor->num_poses() != 2) continue;
    const PoseFactorCostFunction cost(c.factor);
    const int rows = c.factor->residual_dimension();
    const Block a = ToBlock(c.poses[0]), b = ToBlock(c.poses[1]);
    const double* parameters[] = {a.data(), b.data()};
    RowMajor both_b(rows, kPoseAmbientSize), only_b(rows, kPoseAmbientSize);
    RowMajor both_a(rows, kPoseAmbientSize);
    only_b.setConstant(-7.0);
    double* all[] = {both_a.data(), both_b.data()};
    double* second[] = {nullptr, only_b.data()};
    Eigen::VectorXd r1(rows), r2(rows), r3(rows);
    ASSERT_TRUE(cost.Evaluate(parameters, r1.data(), all));
    ASSERT_TRUE(cost.Evaluate(parameters, r2.data(), second));
    ASSERT_TRUE(cost.Evaluate(parameters, r3.data(), nullptr));
    EXPECT_EQ(only_b, both_b) << c.factor->type_name();
    EXPECT_EQ(r1, r2);
    EXPECT_EQ(r1, r3);
  }
}

TEST(PoseFactorCostFunctionTest, ReportsAnUndefinedResidual) {
  auto factor =
      CameraRegistrationFactor::Create({}, CameraRegistrationFactor::Matrix5d::Identity(), Pose3());
  ASSERT_TRUE(factor.ok());
  const PoseFactorCostFunction cost(std::make_shared<CameraRegistrationFactor>(*factor));
  const Block a = ToBlock(RandomPose(1));
  const double* parameters[] = {a.data(), a.data()};  // zero baseline
  double residual[5];
  RowMajor J(5, kPoseAmbientSize);
  double* jacobians[] = {J.data(), J.data()};
  EXPECT_FALSE(cost.Evaluate(parameters, residual, nullptr));
  EXPECT_FALSE(cost.Evaluate(parameters, residual, jacobians));
}

TEST(PoseFactorCostFunctionTest, RelativePoseFactorPassesCeresGradientChecker) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    const Case c = Cases(seed)[0];
    EXPECT_TRUE(testing::PassesGradientChecker(c.factor, c.poses)) << "seed " << seed;
  }
}

TEST(PoseFactorCostFunctionTest, MakeCeresLossMatchesTheKernel) {
  EXPECT_EQ(MakeCeresLoss(RobustLoss::None()), nullptr);
  for (const RobustLoss& loss : {RobustLoss::Huber(0.7), RobustLoss::Cauchy(1.5)}) {
    std::unique_ptr<ceres::LossFunction> ceres_loss(MakeCeresLoss(loss));
    ASSERT_NE(ceres_loss, nullptr);
    for (double s : {0.1, 0.49, 2.0, 30.0}) {
      double rho[3];
      ceres_loss->Evaluate(s, rho);
      EXPECT_NEAR(rho[0], loss.Cost(s), 1e-12) << ToString(loss.type) << " s " << s;
      EXPECT_NEAR(rho[1], loss.Weight(s), 1e-12) << ToString(loss.type) << " s " << s;
    }
  }
}

TEST(PoseFactorCostFunctionTest, CeresCostIsHalfTheRobustSquaredWhitenedResidual) {
  const Case c = Cases(5)[0];
  for (const RobustLoss& loss : {RobustLoss::None(), RobustLoss::Huber(1.0)}) {
    ceres::Problem problem;
    std::vector<Block> blocks;
    for (const Pose3& pose : c.poses) blocks.push_back(ToBlock(pose));
    problem.AddResidualBlock(new PoseFactorCostFunction(c.factor), MakeCeresLoss(loss),
                             blocks[0].data(), blocks[1].data());
    double cost = 0.0;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
    const double s = testing::Residual(*c.factor, c.poses).squaredNorm();
    EXPECT_NEAR(cost, 0.5 * loss.Cost(s), 1e-9 * cost) << ToString(loss.type);
  }
}

TEST(PoseFactorCostFunctionTest, CeresRecoversConsistentPosesThroughTheManifold) {
  // Exact measurements of true poses a and b; the solve starts away from them.
  const Pose3 a(Eigen::Vector3d(1.0, 2.0, -10.0), ExpQuaternion(Eigen::Vector3d(0.05, -0.03, 1.0)));
  const Pose3 b =
      a * Pose3(Eigen::Vector3d(1.0, 0.5, 0.1), ExpQuaternion(Eigen::Vector3d(0.02, 0.01, 0.3)));
  const Pose3 T_v_c(Eigen::Vector3d(0.3, 0.0, -0.2),
                    Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX())));
  const Eigen::Vector3d yaw_pitch_roll = b.rotation_matrix().eulerAngles(2, 1, 0);
  Vector6d start_error;
  start_error << 0.3, -0.2, 0.1, 0.05, -0.04, 0.1;
  Block block_a = ToBlock(a.Plus(start_error)), block_b = ToBlock(b.Plus(-start_error));
  ceres::Problem problem;
  auto add = [&problem](std::shared_ptr<const PoseFactor> factor, std::vector<double*> blocks) {
    problem.AddResidualBlock(new PoseFactorCostFunction(std::move(factor)), nullptr, blocks);
  };
  add(std::make_shared<PosePriorFactor>(
          ValueOrDie(PosePriorFactor::Create(a, RandomInformation(1, 6, 10.0, 1e3)))),
      {block_a.data()});
  add(std::make_shared<DepthFactor>(ValueOrDie(DepthFactor::Create(b.translation.z(), 100.0))),
      {block_b.data()});
  add(std::make_shared<AttitudeFactor>(ValueOrDie(AttitudeFactor::Create(
          yaw_pitch_roll(2), yaw_pitch_roll(1), RandomInformation(2, 2, 100.0, 1e3)))),
      {block_b.data()});
  add(std::make_shared<RelativePoseFactor>(ValueOrDie(
          RelativePoseFactor::Create(a.Inverse() * b, RandomInformation(3, 6, 1.0, 10.0)))),
      {block_a.data(), block_b.data()});
  add(std::make_shared<CameraRegistrationFactor>(ValueOrDie(CameraRegistrationFactor::Create(
          ValueOrDie(CameraRegistrationFactor::Predict(a, b, T_v_c)),
          RandomInformation(4, 5, 10.0, 1e3), T_v_c))),
      {block_a.data(), block_b.data()});
  problem.SetManifold(block_a.data(), new Pose3Manifold);
  problem.SetManifold(block_b.data(), new Pose3Manifold);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  EXPECT_LT(summary.final_cost, 1e-16);
  EXPECT_LT(Pose3::FromParameters(block_a.data()).Minus(a).norm(), 1e-8);
  EXPECT_LT(Pose3::FromParameters(block_b.data()).Minus(b).norm(), 1e-8);
}

}  // namespace
}  // namespace oasis
