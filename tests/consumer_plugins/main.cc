// Another SLAM system's state, handed to oasis' active SLAM plugin: a three-trackline lawnmower
// whose first trackline is salient, made into a snapshot by SnapshotBuilder from the factors'
// information (no pose graph, no Ceres), then one planning event.
#include <cstdio>
#include <memory>
#include <vector>

#include "oasis/core/snapshot_builder.h"
#include "oasis/factors/factor_information.h"
#include "oasis/factors/pose_prior_factor.h"
#include "oasis/factors/relative_pose_factor.h"
#include "oasis/plugins/active_slam_plugin.h"

namespace {

constexpr int kPerTrackline = 9;
constexpr int kTracklines = 3;

// Adds one factor's information blocks between `ids`.
bool AddFactor(const oasis::PoseFactor& factor, const std::vector<oasis::NodeId>& ids,
               const std::vector<oasis::Pose3>& poses, oasis::SnapshotBuilder* builder) {
  const oasis::Pose3* at[2] = {&poses[ids[0]], ids.size() > 1 ? &poses[ids[1]] : nullptr};
  oasis::FactorInformation information;
  if (!oasis::ComputeFactorInformation(factor, at, 1.0, &information)) return false;
  for (int k = 0; k < information.num_poses; ++k) {
    for (int l = k; l < information.num_poses; ++l) {
      if (!builder->AddInformationBlock(ids[k], ids[l], information.blocks[k][l]).ok()) return false;
    }
  }
  return true;
}

}  // namespace

int main() {
  std::vector<oasis::Pose3> poses;
  oasis::SnapshotBuilder builder;
  builder.set_has_gauge(true);
  for (int line = 0; line < kTracklines; ++line) {
    for (int k = 0; k < kPerTrackline; ++k) {
      const int along = line % 2 == 0 ? k : kPerTrackline - 1 - k;
      poses.emplace_back(Eigen::Vector3d(0.5 * along, 2.0 * line, -5.0), Eigen::Quaterniond::Identity());
      oasis::NodeMetadata metadata;
      metadata.time = static_cast<double>(poses.size());
      metadata.local_saliency = line == 0 ? 0.9 : 0.1;
      if (!builder.AddNode(static_cast<oasis::NodeId>(poses.size() - 1), poses.back(), metadata).ok()) return 1;
    }
  }
  auto prior = oasis::PosePriorFactor::Create(poses[0], oasis::Matrix6d::Identity() * 1e6);
  if (!prior.ok() || !AddFactor(*prior, {0}, poses, &builder)) return 1;
  const oasis::Matrix6d odometry = oasis::Matrix6d::Identity() * 400.0;
  for (int i = 1; i < static_cast<int>(poses.size()); ++i) {
    auto step = oasis::RelativePoseFactor::Create(poses[i - 1].Inverse() * poses[i], odometry);
    if (!step.ok() || !AddFactor(*step, {i - 1, i}, poses, &builder)) return 1;
  }
  auto snapshot = builder.Build();
  if (!snapshot.ok()) {
    std::printf("plugins_consumer: %s\n", snapshot.status().ToString().c_str());
    return 1;
  }

  oasis::ActiveSlamSettings settings;
  settings.iterations = 10;
  settings.budget_ms = 0.0;
  settings.planner.uncertainty_threshold = 1e-3;
  settings.gp.trackline_spacing = 2.0;
  oasis::ActiveSlamPlugin plugin;
  if (!plugin.Initialize(settings.ToConfig()).ok() || !plugin.OnSnapshot(*snapshot).ok()) return 1;
  const oasis::Pose3& current = poses.back();
  std::vector<oasis::Pose3> lookahead;
  for (int k = 1; k <= 4; ++k) {
    lookahead.emplace_back(current.translation + Eigen::Vector3d(0.0, 0.5 * k, 0.0), current.rotation);
  }
  auto plan = plugin.Plan(static_cast<oasis::NodeId>(poses.size() - 1), lookahead);
  if (!plan.ok()) {
    std::printf("plugins_consumer: %s\n", plan.status().ToString().c_str());
    return 1;
  }
  std::printf("plugins_consumer: %s, predicted U %.3g after %d iterations\n",
              oasis::ToString(plan->action), plan->predicted_uncertainty, plan->stats.iterations);
  return 0;
}
