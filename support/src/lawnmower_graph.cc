#include "oasis/support/lawnmower_graph.h"

#include <cmath>
#include <random>
#include <sstream>

#include "oasis/base/so3.h"

namespace oasis {
namespace {

Pose3 TruePose(const LawnmowerGraphOptions& options, int index) {
  const int line = index / options.poses_per_trackline;
  const int along = index % options.poses_per_trackline;
  const bool forward = line % 2 == 0;
  const double x = (forward ? along : options.poses_per_trackline - 1 - along) *
                   options.keyframe_spacing;
  const double yaw = forward ? 0.0 : M_PI;
  return Pose3(Eigen::Vector3d(x, line * options.trackline_spacing, options.depth),
               Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
}

Matrix6d DiagonalInformation(double sigma_translation, double sigma_rotation) {
  Vector6d diagonal;
  diagonal << Eigen::Vector3d::Constant(1.0 / (sigma_translation * sigma_translation)),
      Eigen::Vector3d::Constant(1.0 / (sigma_rotation * sigma_rotation));
  return diagonal.asDiagonal();
}

Pose3 Perturb(const Pose3& pose, double sigma_translation, double sigma_rotation,
              std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector6d noise;
  for (int i = 0; i < 6; ++i) noise(i) = normal(*rng) * (i < 3 ? sigma_translation : sigma_rotation);
  // Noise in the measurement's own frame: T · Exp(noise).
  return pose * Pose3(noise.head<3>(), ExpQuaternion(noise.tail<3>()));
}

}  // namespace

Status LawnmowerGraphOptions::Validate() const {
  std::ostringstream message;
  if (num_poses < 2) {
    message << "num_poses must be >= 2, got " << num_poses;
  } else if (poses_per_trackline < 2) {
    message << "poses_per_trackline must be >= 2, got " << poses_per_trackline;
  } else if (!(keyframe_spacing > 0.0) || !(trackline_spacing > 0.0)) {
    message << "keyframe_spacing and trackline_spacing must be > 0, got " << keyframe_spacing
            << " and " << trackline_spacing;
  } else if (!(odometry_sigma_translation > 0.0) || !(odometry_sigma_rotation > 0.0) ||
             !(closure_sigma_translation > 0.0) || !(closure_sigma_rotation > 0.0)) {
    message << "noise standard deviations must be > 0";
  } else if (!(closure_radius >= 0.0) || closure_stride < 1) {
    message << "closure_radius must be >= 0 and closure_stride >= 1, got " << closure_radius
            << " and " << closure_stride;
  } else {
    return Status::Ok();
  }
  return InvalidArgumentError("LawnmowerGraphOptions." + message.str());
}

StatusOr<LawnmowerGraph> GenerateLawnmowerGraph(const LawnmowerGraphOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  std::mt19937 rng(options.seed);
  LawnmowerGraph result;
  for (int i = 0; i < options.num_poses; ++i) result.ground_truth.push_back(TruePose(options, i));

  const Matrix6d odometry_information =
      DiagonalInformation(options.odometry_sigma_translation, options.odometry_sigma_rotation);
  Pose3 dead_reckoning = result.ground_truth.front();
  result.graph.vertices.push_back({0, dead_reckoning, 0});
  for (int i = 1; i < options.num_poses; ++i) {
    const Pose3 truth = result.ground_truth[i - 1].Inverse() * result.ground_truth[i];
    const Pose3 measured = Perturb(truth, options.odometry_sigma_translation,
                                   options.odometry_sigma_rotation, &rng);
    dead_reckoning = dead_reckoning * measured;
    result.graph.vertices.push_back({i, dead_reckoning, 0});
    result.graph.edges.push_back({i - 1, i, measured, odometry_information, 0});
  }

  // Loop closures between keyframes of adjacent tracklines within the radius.
  const Matrix6d closure_information =
      DiagonalInformation(options.closure_sigma_translation, options.closure_sigma_rotation);
  int candidate = 0;
  for (int i = 0; i < options.num_poses; ++i) {
    const int line_i = i / options.poses_per_trackline;
    for (int j = (line_i + 1) * options.poses_per_trackline;
         j < std::min(options.num_poses, (line_i + 2) * options.poses_per_trackline); ++j) {
      const double distance =
          (result.ground_truth[i].translation - result.ground_truth[j].translation).norm();
      if (distance > options.closure_radius || candidate++ % options.closure_stride != 0) continue;
      const Pose3 truth = result.ground_truth[i].Inverse() * result.ground_truth[j];
      result.graph.edges.push_back({i, j,
                                    Perturb(truth, options.closure_sigma_translation,
                                            options.closure_sigma_rotation, &rng),
                                    closure_information, 0});
    }
  }
  result.graph.fixed.push_back(0);
  return result;
}

}  // namespace oasis
