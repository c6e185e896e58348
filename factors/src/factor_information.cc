#include "oasis/factors/factor_information.h"

#include <cmath>

namespace oasis {
namespace internal {

bool EvaluateWhitened(const PoseFactor& factor, const Pose3* const* poses,
                      Eigen::Matrix<double, PoseFactor::kMaxResidualDimension, 12>* jacobian,
                      double* squared_residual) {
  constexpr int kMaxRows = PoseFactor::kMaxResidualDimension;
  using RowMajor = Eigen::Matrix<double, kMaxRows, kPoseTangentSize, Eigen::RowMajor>;
  std::array<RowMajor, 2> buffers;
  std::array<double*, 2> pointers{buffers[0].data(), buffers[1].data()};
  std::array<double, kMaxRows> residual;
  if (!factor.Evaluate(poses, residual.data(), pointers.data())) return false;
  const int rows = factor.residual_dimension();
  *squared_residual = Eigen::Map<const Eigen::VectorXd>(residual.data(), rows).squaredNorm();
  for (int k = 0; k < factor.num_poses(); ++k) {
    // The factor wrote `rows` rows of 6 contiguously at the start of each buffer.
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>> J_k(
        buffers[k].data(), rows, 6);
    jacobian->block(0, 6 * k, rows, 6) = J_k;
  }
  return true;
}

void FillBlocks(const Eigen::Matrix<double, PoseFactor::kMaxResidualDimension, 12>& jacobian,
                int rows, int num_poses, double weight, FactorInformation* information) {
  information->num_poses = num_poses;
  information->rows = rows;
  information->root.setZero();  // the rows and the poses the factor does not have stay zero
  information->root.topLeftCorner(rows, 6 * num_poses) =
      std::sqrt(weight) * jacobian.topLeftCorner(rows, 6 * num_poses);
  for (int k = 0; k < num_poses; ++k) {
    for (int l = 0; l < num_poses; ++l) {
      information->blocks[k][l] = weight * jacobian.block(0, 6 * k, rows, 6).transpose() *
                                  jacobian.block(0, 6 * l, rows, 6);
    }
  }
}

}  // namespace internal

bool ComputeFactorInformation(const PoseFactor& factor, const Pose3* const* poses, double weight,
                              FactorInformation* information) {
  return ComputeFactorInformation(
      factor, poses, [weight](double) { return weight; }, information);
}

}  // namespace oasis
