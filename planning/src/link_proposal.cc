#include "oasis/planning/link_proposal.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "oasis/base/enum_text.h"
#include "oasis/base/number_text.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/factors/factor_information.h"
#include "oasis/planning/link_calibration.h"
#include "oasis/planning/link_model.h"
#include "oasis/planning/saliency_calibration.h"
#include "oasis/planning/saliency_gp.h"

namespace oasis {

namespace {
constexpr EnumName<LinkOrder> kLinkOrderNames[] = {{LinkOrder::kGainTimesSaliency, "gain"},
                                                  {LinkOrder::kSaliency, "saliency"}};
}  // namespace

const char* ToString(LinkOrder order) { return NameOf(kLinkOrderNames, order); }
StatusOr<LinkOrder> ParseLinkOrder(std::string_view text) {
  return ParseEnum(kLinkOrderNames, text, "link order");
}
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
                                            double min_probability, LinkOrder order) {
  OASIS_ASSIGN_OR_RETURN(const Matrix6d current, covariance->Marginal(problem->current_node));
  return LinkProposer(problem, covariance, max_links, min_probability, order, current);
}

LinkProposer::LinkProposer(const PlanningProblem* problem, const CovarianceRecovery* covariance,
                           int max_links, double min_probability, LinkOrder order,
                           Matrix6d current_marginal)
    : problem_(problem),
      covariance_(covariance),
      max_links_(max_links),
      min_probability_(min_probability),
      order_(order),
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

StatusOr<std::optional<double>> LinkProposer::InformationGain(int target,
                                                              const Pose3& virtual_pose) const {
  const Pose3& target_pose = problem_->snapshot->mean(target);
  auto measurement = CameraRegistrationFactor::Predict(target_pose, virtual_pose, problem_->T_v_c);
  if (!measurement.ok()) return std::optional<double>();
  auto factor = CameraRegistrationFactor::Create(*measurement, problem_->registration_information,
                                                 problem_->T_v_c);
  if (!factor.ok()) return factor.status();
  const Pose3* poses[2] = {&target_pose, &virtual_pose};
  FactorInformation information;
  if (!ComputeFactorInformation(*factor, poses, 1.0, &information)) return std::optional<double>();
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
  return std::optional<double>(0.5 * std::log(std::max(M.determinant(), 1.0)));
}

StatusOr<double> LinkProposer::OracleProbability(const Pose3& virtual_pose, NodeId target) const {
  const double probability = problem_->link_oracle(virtual_pose.translation, target);
  if (!(probability >= 0.0 && probability <= 1.0)) {
    const Eigen::Vector3d& at = virtual_pose.translation;
    return InvalidArgumentError(
        "PlanningProblem.link_oracle must give a probability in [0, 1], got " +
        ExactNumber(probability) + " for keyframe " + std::to_string(target) +
        " from a virtual pose at (" + ExactNumber(at.x()) + ", " + ExactNumber(at.y()) + ", " +
        ExactNumber(at.z()) + ")");
  }
  return probability;
}

StatusOr<std::vector<ProposedLink>> LinkProposer::Propose(const Pose3& virtual_pose,
                                                          double* faint_probability,
                                                          double path_distance) const {
  const InformationSnapshot& snapshot = *problem_->snapshot;
  // The virtual image's saliency, as the learned P_L needs it (an oracle needs none).
  SaliencyPrediction predicted;
  double relative_variance = 1.0;
  if (!problem_->link_oracle) {
    OASIS_ASSIGN_OR_RETURN(predicted, problem_->saliency->Predict(virtual_pose.translation));
    relative_variance = problem_->saliency->RelativeVariance(predicted);
    if (problem_->saliency_calibration != nullptr) {
      predicted = problem_->saliency_calibration->Calibrate(predicted, relative_variance);
    }
  }
  // When the robot is at the virtual pose: it travels its path, and at least the straight line.
  const double straight_line = (virtual_pose.translation - current_position_).norm();
  const double travelled =
      std::isnan(path_distance) ? straight_line : std::max(path_distance, straight_line);
  const double travel_time =
      problem_->vehicle_speed > 0.0 ? travelled / problem_->vehicle_speed : 0.0;
  const double latest_target_time = latest_target_time_ + travel_time;
  // Every target the robot could try from here, with its P_L.
  struct Target {
    int index;
    double saliency;
    double distance;
    double probability;
  };
  std::vector<Target> targets;
  for (int target : keyframes_->WithinRadius(virtual_pose.translation, problem_->footprint_radius)) {
    if (snapshot.metadata(target).time > latest_target_time) continue;  // too recent (NaN passes)
    const double target_saliency = TargetSaliency(snapshot, target);
    double probability;
    if (problem_->link_oracle) {
      OASIS_ASSIGN_OR_RETURN(probability,
                             OracleProbability(virtual_pose, snapshot.node_id(target)));
    } else {
      OASIS_ASSIGN_OR_RETURN(probability,
                             problem_->link_model->LinkProbability(target_saliency, predicted.mean,
                                                                   predicted.variance));
      if (problem_->link_calibration != nullptr) {
        probability = problem_->link_calibration->Calibrate(probability, relative_variance);
      }
    }
    if (probability == 0.0) continue;
    const double distance = (snapshot.position(target) - virtual_pose.translation).norm();
    targets.push_back(Target{target, target_saliency, distance, probability});
  }
  const auto most_salient = [](const Target& a, const Target& b) {
    return a.saliency != b.saliency ? a.saliency > b.saliency : a.distance < b.distance;
  };
  // With kSaliency the robot tries its most salient targets whatever their gain: only those
  // `max_links` are candidates (faint or modelled).
  if (order_ == LinkOrder::kSaliency && static_cast<int>(targets.size()) > max_links_) {
    std::partial_sort(targets.begin(), targets.begin() + max_links_, targets.end(), most_salient);
    targets.resize(max_links_);
  }
  std::vector<ProposedLink> links;
  std::vector<Target> faint;  // the targets below the floor
  for (const Target& target : targets) {
    if (target.probability < min_probability_) {
      if (faint_probability != nullptr) faint.push_back(target);
      continue;
    }
    OASIS_ASSIGN_OR_RETURN(const std::optional<double> gain, InformationGain(target.index, virtual_pose));
    if (!gain.has_value()) continue;  // no baseline: nothing a registration could measure
    links.push_back(ProposedLink{target.index, target.saliency * *gain, target.probability});
  }
  std::stable_sort(links.begin(), links.end(), [](const ProposedLink& a, const ProposedLink& b) {
    return a.score > b.score;
  });
  if (static_cast<int>(links.size()) > max_links_) links.resize(max_links_);
  // The attempts left after the modelled links are faint ones, the most salient targets first.
  if (faint_probability != nullptr) {
    const size_t slots = std::min(faint.size(), static_cast<size_t>(max_links_) - links.size());
    std::partial_sort(faint.begin(), faint.begin() + slots, faint.end(), most_salient);
    *faint_probability = 0.0;
    for (size_t k = 0; k < slots; ++k) *faint_probability += faint[k].probability;
  }
  return links;
}

}  // namespace oasis
