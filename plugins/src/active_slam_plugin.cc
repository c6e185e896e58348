#include "oasis/plugins/active_slam_plugin.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <glog/logging.h>

#include "oasis/planning/camera_mount.h"
#include "oasis/planning/saliency_gp_fit.h"

namespace oasis {
namespace {

// "a,b,c" → numbers; InvalidArgument naming the key unless there are `count` finite numbers.
StatusOr<std::vector<double>> ParseNumbers(const std::string& key, const std::string& text,
                                           size_t count) {
  std::vector<double> numbers;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !std::isfinite(value)) {
      return InvalidArgumentError("config key '" + key + "': '" + item + "' is not a number");
    }
    numbers.push_back(value);
  }
  if (numbers.size() != count) {
    return InvalidArgumentError("config key '" + key + "': expected " + std::to_string(count) +
                                " comma-separated numbers, got '" + text + "'");
  }
  return numbers;
}

// Information diag(1/σ²) from standard deviations (each > 0).
StatusOr<Eigen::MatrixXd> InformationFromSigmas(const std::string& key,
                                                const std::vector<double>& sigmas) {
  Eigen::VectorXd diagonal(sigmas.size());
  for (size_t i = 0; i < sigmas.size(); ++i) {
    if (!(sigmas[i] > 0.0)) {
      return InvalidArgumentError("config key '" + key + "': standard deviations must be > 0");
    }
    diagonal(i) = 1.0 / (sigmas[i] * sigmas[i]);
  }
  return Eigen::MatrixXd(diagonal.asDiagonal());
}

}  // namespace

Status ActiveSlamPlugin::Initialize(const PluginConfig& config) {
  // Parsed into a fresh copy from the defaults: a failed Initialize changes nothing.
  Settings settings;
  RrgPlannerOptions& o = settings.planner;
  OASIS_ASSIGN_OR_RETURN(o.alpha, config.GetDouble("alpha", o.alpha));
  OASIS_ASSIGN_OR_RETURN(o.uncertainty_threshold, config.GetDouble("threshold", o.uncertainty_threshold));
  OASIS_ASSIGN_OR_RETURN(o.max_revisit_distance, config.GetDouble("d_upper", o.max_revisit_distance));
  OASIS_ASSIGN_OR_RETURN(o.max_candidates_per_vertex, config.GetInt("beta", o.max_candidates_per_vertex));
  OASIS_ASSIGN_OR_RETURN(o.max_edge_length, config.GetDouble("max_edge", o.max_edge_length));
  OASIS_ASSIGN_OR_RETURN(o.near_radius, config.GetDouble("near_radius", o.near_radius));
  OASIS_ASSIGN_OR_RETURN(o.pose_spacing, config.GetDouble("spacing", o.pose_spacing));
  OASIS_ASSIGN_OR_RETURN(o.max_links_per_pose, config.GetInt("links", o.max_links_per_pose));
  OASIS_ASSIGN_OR_RETURN(o.min_link_probability,
                         config.GetDouble("min_link_probability", o.min_link_probability));
  OASIS_ASSIGN_OR_RETURN(const std::string link_order, config.GetString("link_order", "gain"));
  if (link_order == "gain") {
    o.link_order = LinkOrder::kGainTimesSaliency;
  } else if (link_order == "saliency") {
    o.link_order = LinkOrder::kSaliency;
  } else {
    return InvalidArgumentError("config key 'link_order': expected gain or saliency, got '" +
                                link_order + "'");
  }
  OASIS_ASSIGN_OR_RETURN(o.expected_uncertainty_samples,
                         config.GetInt("expected_uncertainty_samples", o.expected_uncertainty_samples));
  OASIS_ASSIGN_OR_RETURN(o.horizon_length, config.GetDouble("horizon", o.horizon_length));
  OASIS_ASSIGN_OR_RETURN(const int seed, config.GetInt("seed", static_cast<int>(o.seed)));
  o.seed = static_cast<std::uint32_t>(seed);
  OASIS_RETURN_IF_ERROR(o.Validate());

  OASIS_ASSIGN_OR_RETURN(settings.budget_ms, config.GetDouble("budget_ms", settings.budget_ms));
  OASIS_ASSIGN_OR_RETURN(settings.iterations, config.GetInt("iterations", settings.iterations));
  if (settings.budget_ms < 0.0 || settings.iterations < 0 || (settings.budget_ms == 0.0 && settings.iterations == 0)) {
    return InvalidArgumentError(
        "config keys 'budget_ms' and 'iterations': need a positive time or iteration budget");
  }

  OASIS_ASSIGN_OR_RETURN(settings.gp.keyframe_spacing,
                         config.GetDouble("keyframe_spacing", settings.gp.keyframe_spacing));
  OASIS_ASSIGN_OR_RETURN(settings.gp.trackline_spacing,
                         config.GetDouble("trackline_spacing", settings.gp.trackline_spacing));
  OASIS_ASSIGN_OR_RETURN(settings.gp.survey_heading,
                         config.GetDouble("survey_heading", settings.gp.survey_heading));
  OASIS_ASSIGN_OR_RETURN(const std::string plane, config.GetString("survey_plane", "horizontal"));
  if (plane == "horizontal") {
    settings.gp.survey_plane = SurveyPlane::kHorizontal;
  } else if (plane == "vertical") {
    settings.gp.survey_plane = SurveyPlane::kVertical;
  } else if (plane == "vertical_lanes") {
    settings.gp.survey_plane = SurveyPlane::kVerticalLanes;
  } else {
    return InvalidArgumentError(
        "config key 'survey_plane': expected horizontal, vertical or vertical_lanes, got '" + plane + "'");
  }
  OASIS_RETURN_IF_ERROR(settings.gp.Validate());
  OASIS_ASSIGN_OR_RETURN(settings.fit_gp, config.GetBool("fit_gp", settings.fit_gp));
  OASIS_ASSIGN_OR_RETURN(settings.warm_start, config.GetBool("warm_start", settings.warm_start));
  OASIS_ASSIGN_OR_RETURN(settings.fit_gp_every, config.GetInt("fit_gp_every", settings.fit_gp_every));
  OASIS_ASSIGN_OR_RETURN(settings.calibrate_saliency,
                         config.GetBool("calibrate_saliency", settings.calibrate_saliency));
  if (settings.fit_gp_every < 1) {
    return InvalidArgumentError("config key 'fit_gp_every' must be >= 1, got " +
                                std::to_string(settings.fit_gp_every));
  }

  OASIS_ASSIGN_OR_RETURN(settings.footprint, config.GetDouble("footprint", settings.footprint));
  OASIS_ASSIGN_OR_RETURN(settings.min_link_age, config.GetDouble("min_link_age", settings.min_link_age));
  if (!(settings.min_link_age >= 0.0)) {
    return InvalidArgumentError("config key 'min_link_age' must be >= 0 (seconds), got " +
                                std::to_string(settings.min_link_age));
  }
  OASIS_ASSIGN_OR_RETURN(settings.vehicle_speed, config.GetDouble("speed", settings.vehicle_speed));
  if (!(settings.vehicle_speed >= 0.0 && std::isfinite(settings.vehicle_speed))) {
    return InvalidArgumentError("config key 'speed' must be finite and >= 0 (m/s), got " +
                                std::to_string(settings.vehicle_speed));
  }
  OASIS_ASSIGN_OR_RETURN(const std::string odometry,
                         config.GetString("odometry_sigma", "0.05,0.05,0.01,0.002,0.002,0.01"));
  OASIS_ASSIGN_OR_RETURN(const auto odometry_sigmas, ParseNumbers("odometry_sigma", odometry, 6));
  OASIS_ASSIGN_OR_RETURN(settings.odometry_information, InformationFromSigmas("odometry_sigma", odometry_sigmas));
  OASIS_ASSIGN_OR_RETURN(const std::string registration,
                         config.GetString("registration_sigma", "0.02,0.02,0.01"));
  OASIS_ASSIGN_OR_RETURN(const auto registration_sigmas,
                         ParseNumbers("registration_sigma", registration, 3));
  OASIS_ASSIGN_OR_RETURN(
      settings.registration_information,
      InformationFromSigmas("registration_sigma",
                            {registration_sigmas[0], registration_sigmas[1], registration_sigmas[2],
                             registration_sigmas[2], registration_sigmas[2]}));
  OASIS_ASSIGN_OR_RETURN(const double depth_sigma, config.GetDouble("depth_sigma", 0.01));
  OASIS_ASSIGN_OR_RETURN(const double attitude_sigma, config.GetDouble("attitude_sigma", 0.002));
  if (depth_sigma < 0.0 || attitude_sigma < 0.0) {
    return InvalidArgumentError("config keys 'depth_sigma' and 'attitude_sigma' must be >= 0");
  }
  settings.depth_information = depth_sigma > 0.0 ? 1.0 / (depth_sigma * depth_sigma) : 0.0;
  settings.attitude_information = attitude_sigma > 0.0
                              ? Eigen::Matrix2d(Eigen::Matrix2d::Identity() /
                                                (attitude_sigma * attitude_sigma))
                              : Eigen::Matrix2d::Zero();
  OASIS_ASSIGN_OR_RETURN(const std::string camera, config.GetString("camera", "down"));
  const StatusOr<CameraMount> mount = ParseCameraMount(camera);
  if (!mount.ok()) return mount.status().WithContext("config key 'camera'");
  settings.T_v_c = CameraExtrinsic(*mount);
  if (config.Has("region")) {
    OASIS_ASSIGN_OR_RETURN(const std::string region, config.GetString("region"));
    OASIS_ASSIGN_OR_RETURN(settings.region, ParseNumbers("region", region, 4));
  }
  OASIS_ASSIGN_OR_RETURN(settings.region_margin, config.GetDouble("region_margin", settings.region_margin));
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

SurveyRegion ActiveSlamPlugin::RegionFor(const Pose3& current) const {
  // The region lies in the survey plane through the current pose: its axes are the survey
  // frame's along-track and cross-track axes (horizontal: x, y at the heading; vertical: the
  // along-track axis and world z), its offset along the plane's normal the current pose's.
  const SurveyMetric metric(settings_.gp);
  SurveyRegion region;
  region.axis_u = metric.rotation_world_survey().col(0);
  region.axis_v = metric.rotation_world_survey().col(1);
  const Eigen::Vector3d normal = region.axis_u.cross(region.axis_v);
  const auto in_plane = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(region.axis_u.dot(p), region.axis_v.dot(p));
  };
  Eigen::Vector2d low, high;
  if (settings_.region.size() == 4) {
    low = Eigen::Vector2d(settings_.region[0], settings_.region[1]);
    high = low + Eigen::Vector2d(settings_.region[2], settings_.region[3]);
  } else {
    low = high = in_plane(current.translation);
    for (int i = 0; i < snapshot_->num_nodes(); ++i) {
      low = low.cwiseMin(in_plane(snapshot_->position(i)));
      high = high.cwiseMax(in_plane(snapshot_->position(i)));
    }
    low.array() -= settings_.region_margin;
    high.array() += settings_.region_margin;
  }
  region.origin = low.x() * region.axis_u + low.y() * region.axis_v +
                  normal.dot(current.translation) * normal;
  region.length_u = high.x() - low.x();
  region.length_v = high.y() - low.y();
  return region;
}

StatusOr<PlanningProblem> ActiveSlamPlugin::MakeProblem(
    NodeId current_node, const std::vector<Pose3>& lookahead,
    std::optional<std::vector<Pose3>> after_lookahead) const {
  if (snapshot_ == nullptr) {
    return FailedPreconditionError("active_slam: Plan called before the first snapshot");
  }
  OASIS_ASSIGN_OR_RETURN(const int current, snapshot_->IndexOf(current_node));
  PlanningProblem problem;
  problem.snapshot = snapshot_;
  problem.current_node = current_node;
  problem.lookahead = lookahead;
  problem.after_lookahead = std::move(after_lookahead);
  problem.region = RegionFor(snapshot_->mean(current));
  problem.saliency = saliency_;
  problem.link_model = link_model_;
  problem.link_calibration = link_calibration_;
  problem.link_oracle = link_oracle_;
  if (settings_.calibrate_saliency) problem.saliency_calibration = saliency_calibration_;
  problem.T_v_c = settings_.T_v_c;
  problem.footprint_radius = settings_.footprint;
  problem.min_link_age = settings_.min_link_age;
  problem.vehicle_speed = settings_.vehicle_speed;
  problem.odometry_information = settings_.odometry_information;
  problem.odometry_step_length = settings_.gp.keyframe_spacing;
  problem.registration_information = settings_.registration_information;
  problem.depth_information = settings_.depth_information;
  problem.attitude_information = settings_.attitude_information;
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
