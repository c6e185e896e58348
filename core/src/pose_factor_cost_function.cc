#include "oasis/core/pose_factor_cost_function.h"

#include <array>

#include "oasis/core/pose3_manifold.h"

namespace oasis {

PoseFactorCostFunction::PoseFactorCostFunction(std::shared_ptr<const PoseFactor> factor)
    : factor_(std::move(factor)) {
  set_num_residuals(factor_->residual_dimension());
  for (int k = 0; k < factor_->num_poses(); ++k) {
    mutable_parameter_block_sizes()->push_back(kPoseAmbientSize);
  }
}

bool PoseFactorCostFunction::Evaluate(double const* const* parameters, double* residuals,
                                      double** jacobians) const {
  constexpr int kMaxPoses = 2;
  constexpr int kMaxRows = PoseFactor::kMaxResidualDimension;
  const int num_poses = factor_->num_poses();
  const int rows = factor_->residual_dimension();

  std::array<Pose3, kMaxPoses> poses;
  std::array<const Pose3*, kMaxPoses> pose_pointers{};
  for (int k = 0; k < num_poses; ++k) {
    poses[k] = Pose3::FromParameters(parameters[k]);
    pose_pointers[k] = &poses[k];
  }
  if (jacobians == nullptr) return factor_->Evaluate(pose_pointers.data(), residuals, nullptr);

  using TangentJacobian = Eigen::Matrix<double, kMaxRows, kPoseTangentSize, Eigen::RowMajor>;
  std::array<TangentJacobian, kMaxPoses> tangent;
  std::array<double*, kMaxPoses> tangent_pointers{};
  for (int k = 0; k < num_poses; ++k) {
    tangent_pointers[k] = jacobians[k] != nullptr ? tangent[k].data() : nullptr;
  }
  if (!factor_->Evaluate(pose_pointers.data(), residuals, tangent_pointers.data())) return false;

  using AmbientJacobian =
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, kPoseAmbientSize, Eigen::RowMajor>>;
  using TangentRows = Eigen::Map<
      const Eigen::Matrix<double, Eigen::Dynamic, kPoseTangentSize, Eigen::RowMajor>>;
  for (int k = 0; k < num_poses; ++k) {
    if (jacobians[k] == nullptr) continue;
    // The factor wrote `rows` rows contiguously (row-major, 6 columns) at the start of tangent[k].
    const TangentRows J(tangent[k].data(), rows, kPoseTangentSize);
    AmbientJacobian ambient(jacobians[k], rows, kPoseAmbientSize);
    ambient.leftCols<3>() = J.leftCols<3>();
    ambient.rightCols<4>() =
        J.rightCols<3>() * SO3QuaternionManifold::TangentFromAmbient(parameters[k] + 3);
  }
  return true;
}

ceres::LossFunction* MakeCeresLoss(const RobustLoss& loss) {
  switch (loss.type) {
    case RobustLoss::Type::kNone: return nullptr;
    case RobustLoss::Type::kHuber: return new ceres::HuberLoss(loss.scale);
    case RobustLoss::Type::kCauchy: return new ceres::CauchyLoss(loss.scale);
  }
  return nullptr;
}

}  // namespace oasis
