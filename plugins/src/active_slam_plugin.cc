#include "oasis/plugins/active_slam_plugin.h"

#include <cmath>
#include <limits>

#include <glog/logging.h>

#include "oasis/planning/saliency_gp_fit.h"

namespace oasis {

Status ActiveSlamPlugin::Initialize(const PluginConfig& config) {
  // Parsed into a fresh copy from the defaults: a failed Initialize changes nothing.
  OASIS_ASSIGN_OR_RETURN(ActiveSlamSettings settings, ActiveSlamSettings::FromConfig(config));
  settings_ = std::move(settings);
  fitted_gp_options_ = settings_.gp;
  snapshots_seen_ = 0;
  link_model_ = std::make_shared<LinkModel>();
  link_calibration_ = std::make_shared<LinkCalibration>();
  saliency_calibration_ = std::make_shared<SaliencyCalibration>();
  link_reliability_ = ProbabilityBins();
  previous_best_revisit_.clear();
  return Status::Ok();
}

Status ActiveSlamPlugin::Start() { return Status::Ok(); }
Status ActiveSlamPlugin::Stop() { return Status::Ok(); }

Status ActiveSlamPlugin::OnSnapshot(std::shared_ptr<const InformationSnapshot> snapshot) {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> saliency;
  for (int i = 0; i < snapshot->num_nodes(); ++i) {
    const double s = snapshot->metadata(i).local_saliency;
    if (std::isnan(s)) continue;
    positions.push_back(snapshot->position(i));
    saliency.push_back(s);
  }
  OASIS_RETURN_IF_ERROR(ScoreSaliencyPredictions(*snapshot));
  // Hyperparameters are refitted on every fit_gp_every-th snapshot (from the configured start)
  // and kept in between; the GP is retrained on every snapshot.
  // A failed fit keeps the hyperparameters it had (and says so): the GP still trains.
  if (settings_.fit_gp && positions.size() >= 2 && snapshots_seen_ % settings_.fit_gp_every == 0) {
    StatusOr<SaliencyGpOptions> fitted =
        FitSaliencyGpHyperparameters(settings_.gp, positions, saliency, SaliencyGpFitOptions{});
    if (fitted.ok()) {
      fitted_gp_options_ = *std::move(fitted);
      VLOG(1) << "active_slam: snapshot " << snapshot->revision() << ": GP fitted to "
              << positions.size() << " keyframes: length_scale " << fitted_gp_options_.length_scale
              << " cross_track_length_ratio " << fitted_gp_options_.cross_track_length_ratio
              << " signal_variance " << fitted_gp_options_.signal_variance
              << " noise_variance " << fitted_gp_options_.noise_variance;
    } else {
      LOG(WARNING) << "active_slam: snapshot " << snapshot->revision()
                   << ": the saliency GP keeps its hyperparameters: " << fitted.status().ToString();
    }
  }
  ++snapshots_seen_;
  OASIS_ASSIGN_OR_RETURN(SaliencyGp gp, SaliencyGp::Create(fitted_gp_options_));
  OASIS_RETURN_IF_ERROR(gp.Train(positions, saliency));
  saliency_ = std::make_shared<SaliencyGp>(std::move(gp));
  snapshot_ = std::move(snapshot);
  return Status::Ok();
}

Status ActiveSlamPlugin::ScoreSaliencyPredictions(const InformationSnapshot& snapshot) {
  if (saliency_ == nullptr || snapshot_ == nullptr) return Status::Ok();
  for (int i = 0; i < snapshot.num_nodes(); ++i) {
    const double measured = snapshot.metadata(i).local_saliency;
    if (std::isnan(measured) || snapshot_->IndexOf(snapshot.node_id(i)).ok()) continue;
    OASIS_ASSIGN_OR_RETURN(const SaliencyPrediction predicted,
                           saliency_->Predict(snapshot.position(i)));
    const Status recorded = saliency_calibration_->Record(
        predicted, saliency_->RelativeVariance(predicted), measured);
    if (!recorded.ok()) {
      return recorded.WithContext("snapshot " + std::to_string(snapshot.revision()) + ", node " +
                                  std::to_string(snapshot.node_id(i)));
    }
  }
  return Status::Ok();
}

StatusOr<SaliencyPrediction> ActiveSlamPlugin::PredictSaliency(const Eigen::Vector3d& position,
                                                               double* relative_variance) const {
  if (saliency_ == nullptr) {
    return FailedPreconditionError("PredictSaliency before the first snapshot");
  }
  OASIS_ASSIGN_OR_RETURN(SaliencyPrediction predicted, saliency_->Predict(position));
  *relative_variance = saliency_->RelativeVariance(predicted);
  if (settings_.calibrate_saliency) {
    predicted = saliency_calibration_->Calibrate(predicted, *relative_variance);
  }
  return predicted;
}

Status ActiveSlamPlugin::RecordRegistrationAttempt(double target_saliency,
                                                   double virtual_saliency, bool success) {
  RegistrationAttempt attempt;
  attempt.target_saliency = target_saliency;
  attempt.virtual_saliency = virtual_saliency;
  attempt.success = success;
  return RecordRegistrationAttempt(attempt);
}

Status ActiveSlamPlugin::RecordRegistrationAttempt(const RegistrationAttempt& attempt) {
  // The prediction first, from the models as they stand before this outcome.
  double predicted = std::nan("");
  double relative_variance = std::nan("");
  SaliencyPrediction at_virtual{std::nan(""), std::nan("")};
  // (A saliency out of range is refused by RecordAttempt below, before anything is recorded.)
  if (saliency_ != nullptr && attempt.position.allFinite()) {
    OASIS_ASSIGN_OR_RETURN(at_virtual, PredictSaliency(attempt.position, &relative_variance));
    OASIS_ASSIGN_OR_RETURN(predicted, link_model_->LinkProbability(
                                          attempt.target_saliency, at_virtual.mean,
                                          at_virtual.variance));
  }
  OASIS_RETURN_IF_ERROR(
      link_model_->RecordAttempt(attempt.target_saliency, attempt.virtual_saliency, attempt.success));
  if (std::isnan(predicted)) return Status::Ok();
  const double calibrated = link_calibration_->Calibrate(predicted, relative_variance);
  VLOG(2) << "active_slam: attempt S_t " << attempt.target_saliency << " S_v "
          << attempt.virtual_saliency << " at " << attempt.position.transpose()
          << " predicted saliency mean " << at_virtual.mean << " variance " << at_virtual.variance
          << " relative variance " << relative_variance << " P_L " << predicted << " calibrated "
          << calibrated << " success " << attempt.success;
  OASIS_RETURN_IF_ERROR(link_reliability_.Add(calibrated, attempt.success));
  return link_calibration_->Record(predicted, attempt.success, relative_variance);
}

StatusOr<PlanningProblem> ActiveSlamPlugin::MakeProblem(
    NodeId current_node, const std::vector<Pose3>& lookahead,
    std::optional<std::vector<Pose3>> after_lookahead) const {
  if (snapshot_ == nullptr) {
    return FailedPreconditionError("active_slam: Plan called before the first snapshot");
  }
  PlanningInputs inputs;
  inputs.snapshot = snapshot_;
  inputs.current_node = current_node;
  inputs.lookahead = lookahead;
  inputs.after_lookahead = std::move(after_lookahead);
  inputs.saliency = saliency_;
  inputs.link_model = link_model_;
  inputs.link_calibration = link_calibration_;
  if (settings_.calibrate_saliency) inputs.saliency_calibration = saliency_calibration_;
  OASIS_ASSIGN_OR_RETURN(PlanningProblem problem, MakePlanningProblem(settings_, std::move(inputs)));
  problem.link_oracle = link_oracle_;
  return problem;
}

StatusOr<PlanResult> ActiveSlamPlugin::Plan(NodeId current_node,
                                            const std::vector<Pose3>& lookahead,
                                            std::optional<std::vector<Pose3>> after_lookahead) {
  OASIS_ASSIGN_OR_RETURN(PlanningProblem problem,
                         MakeProblem(current_node, lookahead, std::move(after_lookahead)));
  if (settings_.warm_start) problem.first_samples = previous_best_revisit_;
  RrgPlanner planner(settings_.planner);
  OASIS_RETURN_IF_ERROR(planner.Setup(std::move(problem)));
  std::vector<TerminationCondition> budget;
  if (settings_.budget_ms > 0.0) budget.push_back(TerminationCondition::TimeBudgetMilliseconds(settings_.budget_ms));
  if (settings_.iterations > 0) budget.push_back(TerminationCondition::Iterations(settings_.iterations));
  StatusOr<PlanResult> result = planner.Solve(TerminationCondition::AnyOf(budget));
  if (result.ok()) previous_best_revisit_ = result->best_revisit_waypoints;
  return result;
}

}  // namespace oasis
