#include "oasis/planning/link_proposal.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "oasis/factors/camera_registration_factor.h"
#include "oasis/factors/factor_information.h"
#include "oasis/planning/link_calibration.h"
#include "oasis/planning/link_model.h"
#include "oasis/planning/saliency_gp.h"

namespace oasis {
namespace {

std::vector<Eigen::Vector3d> Positions(const InformationSnapshot& snapshot) {
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(snapshot.num_nodes());
  for (int i = 0; i < snapshot.num_nodes(); ++i) positions.push_back(snapshot.position(i));
  return positions;
}

// S_Lt of a keyframe; an unknown saliency (NaN) counts as 0: no texture known, no link expected.
double TargetSaliency(const InformationSnapshot& snapshot, int index) {
  const double saliency = snapshot.metadata(index).local_saliency;
  return std::isnan(saliency) ? 0.0 : saliency;
}

}  // namespace

StatusOr<LinkProposer> LinkProposer::Create(const PlanningProblem* problem,
                                            const CovarianceRecovery* covariance, int max_links,
                                            double min_probability) {
  OASIS_ASSIGN_OR_RETURN(const Matrix6d current, covariance->Marginal(problem->current_node));
  return LinkProposer(problem, covariance, max_links, min_probability, current);
}

LinkProposer::LinkProposer(const PlanningProblem* problem, const CovarianceRecovery* covariance,
                           int max_links, double min_probability, Matrix6d current_marginal)
    : problem_(problem),
      covariance_(covariance),
      max_links_(max_links),
      min_probability_(min_probability),
      current_marginal_(current_marginal),
      latest_target_time_(std::numeric_limits<double>::infinity()),
      current_position_(Eigen::Vector3d::Zero()),
      keyframes_(std::make_shared<SpatialIndex>(problem->region, Positions(*problem->snapshot),
                                                problem->footprint_radius)) {
  const StatusOr<int> current = problem->snapshot->IndexOf(problem->current_node);
  if (current.ok()) current_position_ = problem->snapshot->position(*current);
  const double now = current.ok() ? problem->snapshot->metadata(*current).time : std::nan("");
  if (problem->min_link_age > 0.0 && std::isfinite(now)) latest_target_time_ = now - problem->min_link_age;
}

StatusOr<Matrix6d> LinkProposer::TargetMarginal(int target_index) const {
  auto cached = marginal_cache_.find(target_index);
  if (cached != marginal_cache_.end()) return cached->second;
  OASIS_ASSIGN_OR_RETURN(const Matrix6d marginal,
                         covariance_->Marginal(problem_->snapshot->node_id(target_index)));
  marginal_cache_.emplace(target_index, marginal);
  return marginal;
}

StatusOr<std::vector<ProposedLink>> LinkProposer::Propose(const Pose3& virtual_pose,
                                                          double* faint_probability) const {
  const InformationSnapshot& snapshot = *problem_->snapshot;
  OASIS_ASSIGN_OR_RETURN(const SaliencyPrediction predicted,
                         problem_->saliency->Predict(virtual_pose.translation));
  // The earliest the robot can be at the virtual pose: it travels at least the straight line.
  const double travel_time =
      problem_->vehicle_speed > 0.0
          ? (virtual_pose.translation - current_position_).norm() / problem_->vehicle_speed
          : 0.0;
  const double latest_target_time = latest_target_time_ + travel_time;
  std::vector<ProposedLink> links;
  std::vector<std::pair<double, double>> faint;  // (S_Lt, P_L) of the targets below the floor
  for (int target : keyframes_->WithinRadius(virtual_pose.translation, problem_->footprint_radius)) {
    if (snapshot.metadata(target).time > latest_target_time) continue;  // too recent (NaN passes)
    const double target_saliency = TargetSaliency(snapshot, target);
    OASIS_ASSIGN_OR_RETURN(double probability,
                           problem_->link_model->LinkProbability(target_saliency, predicted.mean,
                                                                 predicted.variance));
    if (problem_->link_calibration != nullptr) {
      probability = problem_->link_calibration->Calibrate(probability);
    }
    if (probability == 0.0) continue;
    if (probability < min_probability_) {
      if (faint_probability != nullptr) faint.emplace_back(target_saliency, probability);
      continue;
    }
    const Pose3& target_pose = snapshot.mean(target);
    auto measurement = CameraRegistrationFactor::Predict(target_pose, virtual_pose, problem_->T_v_c);
    if (!measurement.ok()) continue;  // no baseline: nothing a registration could measure
    auto factor = CameraRegistrationFactor::Create(*measurement, problem_->registration_information,
                                                   problem_->T_v_c);
    if (!factor.ok()) return factor.status();
    const Pose3* poses[2] = {&target_pose, &virtual_pose};
    FactorInformation information;
    if (!ComputeFactorInformation(*factor, poses, 1.0, &information)) continue;
    OASIS_ASSIGN_OR_RETURN(const Matrix6d target_marginal, TargetMarginal(target));
    // ½ log|I + J Σ Jᵀ| = ½ log|I + Σ^½ JᵀJ Σ^½|, computed on the 12×12 information JᵀJ.
    Eigen::Matrix<double, 12, 12> JtJ;
    JtJ << information.blocks[0][0], information.blocks[0][1], information.blocks[1][0],
        information.blocks[1][1];
    Eigen::Matrix<double, 12, 12> sigma = Eigen::Matrix<double, 12, 12>::Zero();
    sigma.topLeftCorner<6, 6>() = target_marginal;
    sigma.bottomRightCorner<6, 6>() = current_marginal_;
    const Eigen::Matrix<double, 12, 12> M =
        Eigen::Matrix<double, 12, 12>::Identity() + sigma * JtJ;  // det(I + ΣJᵀJ) = det(I + JΣJᵀ)
    const double gain = 0.5 * std::log(std::max(M.determinant(), 1.0));
    links.push_back(ProposedLink{target, target_saliency * gain, probability});
  }
  std::stable_sort(links.begin(), links.end(), [](const ProposedLink& a, const ProposedLink& b) {
    return a.score > b.score;
  });
  if (static_cast<int>(links.size()) > max_links_) links.resize(max_links_);
  // The attempts left after the modelled links are faint ones, the most salient targets first.
  if (faint_probability != nullptr) {
    const size_t slots = std::min(faint.size(), static_cast<size_t>(max_links_) - links.size());
    std::partial_sort(faint.begin(), faint.begin() + slots, faint.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    *faint_probability = 0.0;
    for (size_t k = 0; k < slots; ++k) *faint_probability += faint[k].second;
  }
  return links;
}

}  // namespace oasis
